#!/usr/bin/env bash
# Regenerates include/transmomo.h with the pinned cbindgen; `--check` fails if it differs.
set -euo pipefail
cd "$(dirname "$0")/.."
CBINDGEN_VERSION=0.29.4
if ! cbindgen --version 2>/dev/null | grep -q "$CBINDGEN_VERSION"; then
  cargo install cbindgen --version "$CBINDGEN_VERSION" --locked
fi
out=include/transmomo.h
if [ "${1:-}" = "--check" ]; then
  out=$(mktemp)
fi
cbindgen --quiet --config ffi/cbindgen.toml --crate transmomo-ffi --output "$out"
if [ "${1:-}" = "--check" ]; then
  if ! diff -u include/transmomo.h "$out"; then
    echo "include/transmomo.h is stale: run tools/gen_header.sh and commit it" >&2
    exit 1
  fi
  echo "include/transmomo.h is what cbindgen $CBINDGEN_VERSION generates"
fi
