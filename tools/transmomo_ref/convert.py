"""Convert an official TransMoMo checkpoint to the safetensors file libtransmomo reads
(also what the fixtures and the training write their models with).

    python tools/convert_checkpoint.py autoencoder_00200000.pt \
        --meanpose meanpose_with_view.npy --stdpose stdpose_with_view.npy \
        --out transmomo.safetensors [--dtype f32|f16|bf16] [--meta key=value ...]

The 24 network tensors keep their state-dict names (`motion_encoder.model.1.weight`, ...);
the dataset statistics are added as `meanpose` and `stdpose`, always float32 and of shape
(15, 3): a (15, 2) file is expanded to columns x, x, y as the official `get_meanpose` does.
`--meta` entries go in the header's `__metadata__` (architecture keys such as
`body_encoder.conv_pool=max`, `motion_encoder.stride=2`; absent keys mean the official
configs/transmomo.yaml).
"""
import argparse
import os
import sys

import numpy as np
import torch

NETS = ("motion_encoder.", "body_encoder.", "view_encoder.", "decoder.")
DTYPES = {"f32": torch.float32, "f16": torch.float16, "bf16": torch.bfloat16}


def expand_stats(a):
    a = np.asarray(a, dtype=np.float64)
    if a.shape == (15, 2):
        a = np.stack([a[:, 0], a[:, 0], a[:, 1]], axis=1)
    if a.shape != (15, 3):
        raise SystemExit(f"statistics must be (15, 2) or (15, 3), got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise SystemExit("statistics contain NaN or infinity")
    return torch.from_numpy(a.astype(np.float32))


def load_state_dict(path):
    sd = torch.load(path, map_location="cpu", weights_only=True)
    if isinstance(sd, dict) and "autoencoder" in sd and isinstance(sd["autoencoder"], dict):
        sd = sd["autoencoder"]
    out = {}
    for k, v in sd.items():
        k = k[len("module."):] if k.startswith("module.") else k
        if k.startswith(NETS):
            out[k] = v
    if not out:
        raise SystemExit(f"{path}: no motion/body/view encoder or decoder tensors found")
    return out


def convert(state_dict, meanpose, stdpose, out, dtype="f32", meta=None):
    tensors = {k: v.detach().to(DTYPES[dtype]).contiguous() for k, v in state_dict.items()}
    tensors["meanpose"] = expand_stats(meanpose)
    tensors["stdpose"] = expand_stats(stdpose)
    metadata = {"format": "transmomo", "dtype": dtype}
    metadata.update(meta or {})
    from safetensors.torch import save_file  # here: a GPU machine may train without it

    save_file(tensors, out, metadata=metadata)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("checkpoint")
    p.add_argument("--meanpose", required=True)
    p.add_argument("--stdpose", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--dtype", choices=sorted(DTYPES), default="f32")
    p.add_argument("--meta", action="append", default=[], metavar="KEY=VALUE")
    a = p.parse_args(argv)
    meta = {}
    for kv in a.meta:
        k, sep, v = kv.partition("=")
        if not sep:
            raise SystemExit(f"--meta expects KEY=VALUE, got {kv!r}")
        meta[k] = v
    meta.setdefault("source", os.path.basename(a.checkpoint))
    convert(load_state_dict(a.checkpoint), np.load(a.meanpose), np.load(a.stdpose), a.out, a.dtype, meta)
    print(f"wrote {a.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
