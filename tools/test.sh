#!/usr/bin/env bash
# Every test of the project, as CI runs it: each feature combination, the no_std check
# binary, lints, and (when present) the C/C++ tests and the benches' smoke run.
set -euo pipefail
cd "$(dirname "$0")/.."

# Every SIMD path this CPU has must be exercised (the tests loop over all available ISAs;
# this makes them fail if detection silently lost one).
req=""
grep -qw avx2 /proc/cpuinfo && grep -qw fma /proc/cpuinfo && grep -qw f16c /proc/cpuinfo && req="avx2"
grep -qw avx512f /proc/cpuinfo && req="$req,avx512"
req="${req#,}"
echo "SIMD paths the std tests must exercise on this machine: ${req:-none}"
# Without std (the C library, ensure_no_std) run-time detection must pick the best of them.
best="${req##*,}"
export TRANSMOMO_EXPECT_ISA="${best:-generic}"

echo "== cargo test (default features: std)"
TRANSMOMO_REQUIRE_ISA="$req" cargo test --release
echo "== cargo test --features checked-kernels: every microkernel address bounds-checked"
TRANSMOMO_REQUIRE_ISA="$req" cargo test --release --features checked-kernels
echo "== benches: each criterion benchmark run once"
cargo test --release --benches
echo "== cargo test --no-default-features --features alloc"
cargo test --release --no-default-features --features alloc
echo "== cargo test --no-default-features (no_std, no alloc)"
cargo test --release --no-default-features

echo "== ensure_no_std: #![no_std] binary without an allocator, checked against PyTorch, on $TRANSMOMO_EXPECT_ISA"
(cd ensure_no_std && cargo build --release && ./target/release/ensure_no_std)
echo "ensure_no_std: 1 passed, 0 failed"
echo "== ensure_no_std again for this CPU (-C target-cpu=native): SIMD chosen at compile time"
(cd ensure_no_std && RUSTFLAGS="-C target-cpu=native" CARGO_TARGET_DIR=target/native cargo build --release \
  && ./target/native/release/ensure_no_std)
echo "ensure_no_std (native): 1 passed, 0 failed"

echo "== C ABI: the committed header is what the pinned cbindgen generates"
tools/gen_header.sh --check
cargo build --release -p transmomo-ffi
echo "== C ABI: every symbol the shared library exports carries the tm_ prefix"
stray=$(nm -D --defined-only target/release/libtransmomo.so | awk '{print $3}' | grep -v '^tm_' || true)
if [ -n "$stray" ]; then
  echo "exported without the tm_ prefix: $stray" >&2
  exit 1
fi
echo "== C and C++ tests: static, shared, ASan+UBSan, valgrind, README example"
make -C ffi-tests check
echo "== C ABI latency: static and shared library beside the Rust CLI, on the best ISA ($TRANSMOMO_EXPECT_ISA)"
make -C ffi-tests bench BENCH_ITERS=50
echo "== the README's C example is ffi-tests/example.c, verbatim"
python3 - <<'PY'
import re, sys
readme = open("README.md").read()
blocks = re.findall(r"```c\n(.*?)```", readme, re.S)
if open("ffi-tests/example.c").read() not in blocks:
    sys.exit("README's C example differs from ffi-tests/example.c")
PY
echo "== install + pkg-config: the README's C example builds against an installed copy"
prefix=$(mktemp -d)
tools/install.sh "$prefix" >/dev/null
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
cc -std=c99 -Wall -Wextra -Werror -pedantic ffi-tests/example.c $(pkg-config --cflags --libs transmomo) \
  -lm -Wl,-rpath,"$prefix/lib" -o "$prefix/example"
"$prefix/example"
cc -std=c99 -Wall -Wextra -Werror -pedantic ffi-tests/example.c $(pkg-config --cflags transmomo) \
  "$prefix/lib/libtransmomo.a" $(pkg-config --libs-only-l --static transmomo | sed 's/-ltransmomo//') -o "$prefix/example_static"
"$prefix/example_static"
rm -rf "$prefix"

echo "== C# bindings (bindings/csharp/Transmomo.cs) with Mono: the fixtures through P/Invoke"
mkdir -p target/csharp
mcs -out:target/csharp/test.exe bindings/csharp/Transmomo.cs bindings/csharp/test/Test.cs
LD_LIBRARY_PATH=target/release mono target/csharp/test.exe fixtures

echo "== Python package (maturin, cffi over the C ABI): wheel built, installed in a fresh venv, pytest"
venv=target/pyvenv
rm -rf "$venv" target/wheels
python3 -m venv "$venv"
"$venv/bin/pip" install -q --upgrade pip
"$venv/bin/pip" install -q "maturin>=1.5,<2" "cffi>=1.15" numpy pytest ray
(cd python && "../$venv/bin/maturin" build --release -o ../target/wheels --interpreter "../$venv/bin/python")
"$venv/bin/pip" install -q --force-reinstall --no-deps target/wheels/transmomo-*.whl
# Run from outside python/ so the installed package (with its native library) is imported.
(cd target && "pyvenv/bin/python" -m pytest -q ../python/tests)

if [ -x /usr/bin/rustc ] && [ -d /usr/lib/rustlib/aarch64-unknown-linux-gnu ] && command -v qemu-aarch64 >/dev/null; then
  echo "== aarch64 (NEON) under qemu: the core's tests with Debian's rustc and an arm64 std"
  (
    export RUSTC=/usr/bin/rustc
    export CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER=aarch64-linux-gnu-gcc
    export CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_RUNNER=qemu-aarch64
    arm=(--release --target aarch64-unknown-linux-gnu --target-dir target/aarch64)
    start=$(date +%s)
    # The CLI tests spawn the tool through qemu (TRANSMOMO_TEST_RUNNER: no binfmt_misc here).
    # The eval table's test is left to the native run: under qemu it took 33 minutes once
    # the CLI's default read each clip eight times (its arithmetic is the same on every
    # ISA; the NEON kernels' numbers are checked here by reference, stream and the other
    # CLI tests against PyTorch).
    TRANSMOMO_REQUIRE_ISA=neon TRANSMOMO_TEST_RUNNER=qemu-aarch64 /usr/bin/cargo test "${arm[@]}" --lib \
      --test reference --test robustness --test stream --test input --test properties --test cli \
      --test learning_space --test fuzz_corpus --bins -- --skip eval_scores_the_model_and_the_baselines
    /usr/bin/cargo build "${arm[@]}" --no-default-features
    echo "aarch64 tests under qemu took $(( $(date +%s) - start )) s"
  )
else
  echo "== aarch64: skipped (no Debian rustc with an arm64 std, or no qemu-aarch64; .ci/run installs them)"
fi

if command -v cargo-afl >/dev/null 2>&1; then
  echo "== fuzzing: every target under AFL++ for ${TRANSMOMO_FUZZ_SECONDS:-60} s (the corpus replays in cargo test above)"
  tools/fuzz.sh "${TRANSMOMO_FUZZ_SECONDS:-60}"
else
  echo "== fuzzing skipped: cargo-afl is not installed (cargo install cargo-afl); the corpus was replayed"
fi

if cargo clippy --version >/dev/null 2>&1; then
  echo "== cargo clippy"
  cargo clippy --release --workspace --all-targets -- -D warnings
  (cd ensure_no_std && cargo clippy --release -- -D warnings)
fi
if cargo fmt --version >/dev/null 2>&1; then
  echo "== cargo fmt --check"
  cargo fmt --all -- --check
fi
