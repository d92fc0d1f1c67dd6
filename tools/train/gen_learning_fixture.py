#!/usr/bin/env python3
"""Fixture for the learning-space consistency test (tests/learning_space.rs): the training's
own transform (`transmomo_ref.learning.to_learning_batch`, PyTorch, what tools/train/train.py
feeds the network) applied to the held-out evaluation arrays with the bundled model's
statistics, so a Rust test can check that the inference pipeline feeds the network what
training fed it (same normalisation, mean/std pose, frame-height scale).

    python tools/train/gen_learning_fixture.py [--out fixtures/learning_space_cases.safetensors]
"""
import argparse
import os
import sys

import numpy as np
import torch
from safetensors import safe_open
from safetensors.numpy import save_file

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))  # tools/: see transmomo_ref/__init__.py
from transmomo_ref.learning import to_learning_batch  # noqa: E402

ROOT = os.path.join(HERE, "..", "..")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default=os.path.join(ROOT, "fixtures", "learning_space_cases.safetensors"))
    a = p.parse_args()
    with safe_open(os.path.join(ROOT, "models", "demo_f16.safetensors"), "np") as f:
        mean3, std3 = f.get_tensor("meanpose").astype(np.float64), f.get_tensor("stdpose").astype(np.float64)
    mean2, std2 = torch.from_numpy(mean3[:, [0, 2]]), torch.from_numpy(std3[:, [0, 2]])
    clean = np.load(os.path.join(ROOT, "fixtures", "eval", "clean.npy"))
    x = torch.from_numpy(clean[:3, :2].reshape(-1, 15, 2, clean.shape[-1]).astype(np.float64))
    heights = torch.tensor([1080.0, 720.0, 1440.0, 512.0, 1000.0, 2000.0], dtype=torch.float64)
    learn = to_learning_batch(x, heights, mean2, std2).float().numpy()
    save_file({"raw": x.float().numpy(), "heights": heights.float().numpy(), "learn": learn}, a.out)
    print(f"wrote {a.out}: {tuple(learn.shape)}")


if __name__ == "__main__":
    main()
