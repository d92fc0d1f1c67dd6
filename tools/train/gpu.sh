#!/usr/bin/env bash
# The prepared training leg for a CUDA machine (PyTorch there, no network, results under
# $OUT): the same tools/train/train.py with --device cuda, on a training pool built here
# beforehand (pybullet and the BVH files are not there), resuming from a checkpoint.
#
# Here, once:   python tools/train/train.py --minutes 0 --pool-cache target/train/pool.npz \
#                   --work /tmp/pool-only --out /tmp/pool-only/m.safetensors   # the pool (about 20 MB)
# There:        bash tools/train/gpu.sh MINUTES CKPT   (e.g. 12 target/train3/ckpt.pt; SEED=n for a
#               seed no earlier leg used; the moving average goes to $OUT/model_ema_f16.safetensors; carry
#               target/train/pool.npz and the checkpoint)
# Back here:    python tools/train/train.py --export $OUT/ckpt.pt --out models/demo_f16.safetensors
#               (when the GPU machine lacked safetensors and wrote only the checkpoint)
set -euo pipefail
cd "$(dirname "$0")/../.."
minutes=${1:-12}
ckpt=${2:-target/train3/ckpt.pt}
out=${OUT:-target/gpu}
mkdir -p "$out"
nvidia-smi -L || true
python3 tools/train/train.py --device cuda --threads 4 --pool-cache target/train/pool.npz \
  --resume "$ckpt" --w adv=0 --beta1 0.9 --lr 5e-4 --minutes "$minutes" --batch 256 \
  --legs 0.4 --bend 0.8 --bend-deg 30 --bend-spine --fresh-bodies 0.5 --turn 0.3 --ema 0.999 --seed "${SEED:-100}" \
  --work "$out" --out "$out/model_f16.safetensors" 2>&1 | tail -40 || true
ls -la "$out"
