#!/usr/bin/env python3
"""Held-out error of a model per source clip (one network run, PyTorch, the protocol of
`transmomo eval` and of train.py's held-out log): which motions the mean hides.

    python tools/train/heldout_clips.py [--model models/demo_f16.safetensors] [--set fixtures/eval]

Rows: the source clip (or window, for fixtures/eval/cmu), its retarget MAE (onto every
other clip on every other skeleton) and self-reconstruction, clean and noisy, in % of the
frame height. The mean of the rows is train.py's `heldout_*` / `self_*` (equal case counts).
"""
import argparse
import json
import os
import sys

import numpy as np
import torch

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import train as tr  # noqa: E402


def load(path):
    """The model at path in eval mode and its statistics (`train.stat_tensors`)."""
    sd, mean2, std2, _ = tr.load_model(path)
    net = tr.Net(tr.OFFICIAL)
    net.load_state_dict(sd)
    net.eval()
    return net, tr.stat_tensors(mean2, std2)


def main():
    root = os.path.join(HERE, "..", "..")
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--model", default=os.path.join(root, "models", "demo_f16.safetensors"))
    p.add_argument("--set", default=os.path.join(root, "fixtures", "eval"))
    p.add_argument("--threads", type=int, default=1)
    a = p.parse_args()
    torch.set_num_threads(a.threads)
    net, st = load(a.model)
    held = tr.HeldOut(root, ev=a.set)
    man = json.load(open(os.path.join(a.set, "manifest.json")))
    names = man.get("clips") or [f"{man['take']}@{f}" for f in man["windows_start_frame_30fps"]]
    print(f"{'source':24s} {'retarget':>8s} {'noisy':>6s} {'self':>6s} {'noisy':>6s}")
    rows = []
    for i, name in enumerate(names):
        cs = [c for c in held.cases if c[0] == i]
        ss = [c for c in held.selfs if c[0] == i]
        r = [held.mae(net, st, st, inp, cases) for cases in (cs, ss) for inp in (held.clean, held.noisy)]
        rows.append(r)
        print(f"{name:24s} {r[0]:8.3f} {r[1]:6.3f} {r[2]:6.3f} {r[3]:6.3f}")
    m = np.mean(rows, 0)
    print(f"{'mean':24s} {m[0]:8.3f} {m[1]:6.3f} {m[2]:6.3f} {m[3]:6.3f}")


if __name__ == "__main__":
    main()
