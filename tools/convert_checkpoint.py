#!/usr/bin/env python3
"""Command line of `transmomo_ref.convert` (tools/transmomo_ref/convert.py): an official
TransMoMo checkpoint to the safetensors file libtransmomo reads; `--help` for the usage."""
from transmomo_ref.convert import main

if __name__ == "__main__":
    main()
