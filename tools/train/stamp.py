#!/usr/bin/env python3
"""Add or replace `__metadata__` entries of a safetensors file, keeping its tensors as they are.

    python tools/train/stamp.py models/demo_f16.safetensors eval="clean MAE 20.1 px, ..."

Used to record a trained model's scores (from `transmomo eval`) in the file itself.
"""
import sys

from safetensors import safe_open
from safetensors.torch import save_file


def main():
    if len(sys.argv) < 3:
        raise SystemExit(__doc__)
    path = sys.argv[1]
    with safe_open(path, "pt") as f:
        meta = dict(f.metadata() or {})
        tensors = {k: f.get_tensor(k) for k in f.keys()}
    for kv in sys.argv[2:]:
        k, sep, v = kv.partition("=")
        if not sep:
            raise SystemExit(f"expected KEY=VALUE, got {kv!r}")
        meta[k] = v
    save_file(tensors, path, metadata=meta)
    print(f"{path}: {len(meta)} metadata entries", file=sys.stderr)


if __name__ == "__main__":
    main()
