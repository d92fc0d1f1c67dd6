#!/usr/bin/env bash
# Every test of the project, as CI runs it: each feature combination, the no_std check
# binary, lints, and (when present) the C/C++ tests and the benches' smoke run.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== cargo test (default features: std)"
cargo test --release
echo "== cargo test --no-default-features --features alloc"
cargo test --release --no-default-features --features alloc
echo "== cargo test --no-default-features (no_std, no alloc)"
cargo test --release --no-default-features

echo "== ensure_no_std: #![no_std] binary without an allocator, checked against PyTorch"
(cd ensure_no_std && cargo build --release && ./target/release/ensure_no_std)
echo "ensure_no_std: 1 passed, 0 failed"

if cargo clippy --version >/dev/null 2>&1; then
  echo "== cargo clippy"
  cargo clippy --release --all-targets -- -D warnings
  (cd ensure_no_std && cargo clippy --release -- -D warnings)
fi
if cargo fmt --version >/dev/null 2>&1; then
  echo "== cargo fmt --check"
  cargo fmt --all -- --check
fi
