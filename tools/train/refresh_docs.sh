#!/usr/bin/env bash
# After the bundled model changes (models/demo_f16.safetensors): rebuild the CLI that embeds
# it, regenerate the README's two preview frames from it, and print what the README and
# models/README.md quote: both evaluation tables (`transmomo eval`), the per-clip breakdown
# (tools/train/heldout_clips.py), the training-distribution check when a set is given, and
# the stream's lag table.
#
#     bash tools/train/refresh_docs.sh [TRAIN_CHECK_DIR] > target/refresh.txt
#
# TRAIN_CHECK_DIR comes from `python tools/motion/make_data.py --train-check DIR`. PYTHON
# (default python3) needs torch, numpy and safetensors; rsvg-convert (librsvg2-bin) renders
# the first frame of each animated SVG, which is what docs/*.png show.
set -euo pipefail
cd "$(dirname "$0")/../.."
PYTHON=${PYTHON:-python3}
cargo build --release --quiet
bin=target/release/transmomo
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

"$bin" retarget \
    --source examples/data/source_1280x720.npy --target examples/data/target_1440x1080.npy \
    --source-size 1280x720 --target-size 1440x1080 --units source \
    --out "$tmp/out.npy" --preview "$tmp/preview.svg" >&2
"$bin" retarget \
    --source fixtures/detector/real/mediapipe33.npy --source-format mediapipe33 --range 8:170 \
    --smooth 2 --target examples/data/target_1440x1080.npy \
    --source-size 1768x994 --target-size 1440x1080 --units source \
    --out "$tmp/real.npy" --preview "$tmp/real.svg" >&2
rsvg-convert "$tmp/preview.svg" -o docs/preview.png
rsvg-convert "$tmp/real.svg" -o docs/real.png

echo "## transmomo eval (fixtures/eval)"
"$bin" eval --set fixtures/eval
echo "## transmomo eval (fixtures/eval/cmu)"
"$bin" eval --set fixtures/eval/cmu
if [ $# -ge 1 ]; then
    echo "## transmomo eval (training distribution, $1)"
    "$bin" eval --set "$1"
fi
echo "## per source clip, one run (PyTorch)"
"$PYTHON" tools/train/heldout_clips.py
"$PYTHON" tools/train/heldout_clips.py --set fixtures/eval/cmu
echo "## lag table"
cargo test --release --quiet --test stream provisional -- --nocapture 2>&1 | grep -A12 "^lag (frames)"
