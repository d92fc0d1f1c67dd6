#!/usr/bin/env bash
# Every test of the project, in stages: it installs what the stages need first
# (tools/setup.sh; TRANSMOMO_NO_SETUP=1 to leave the machine alone), skips a stage whose
# tool is missing with one line naming it, and ends with a table of every stage (ran,
# skipped and why, seconds).
#
#   bash tools/test.sh          # every feature set, the no_std binaries, the header and
#                               # symbol checks, the C/C++ suites (static, shared, ASan+UBSan,
#                               # valgrind on the C single-threaded quick subset), install +
#                               # pkg-config, C#, Python, the fuzz corpus replay, clippy, fmt
#   bash tools/test.sh --full   # and: the benches' smoke run, the C ABI bench, valgrind on
#                               # the C suite's threaded and heavy tests and the C++ suite,
#                               # aarch64 (NEON) under qemu, fuzzing, and the Blender/assimp
#                               # BVH import check (what CI runs)
set -euo pipefail
cd "$(dirname "$0")/.."
full=0
[ "${1:-}" = "--full" ] && full=1
if [ "${TRANSMOMO_NO_SETUP:-0}" != 1 ]; then
  if [ $full = 1 ]; then bash tools/setup.sh --full; else bash tools/setup.sh; fi
fi

rows=()
started=$(date +%s)
table() {
  echo
  echo "| stage | result | seconds |"
  echo "|---|---|---:|"
  for r in "${rows[@]}"; do echo "$r"; done
  echo "| all | $1 | $(( $(date +%s) - started )) |"
}
# stage NAME CMD...: runs CMD, records its time; a failure prints the table and stops.
# TRANSMOMO_ONLY=REGEX runs only the stages whose names match (to rerun some of them).
stage() {
  local name=$1 t0
  shift
  if [ -n "${TRANSMOMO_ONLY:-}" ] && ! grep -qE "$TRANSMOMO_ONLY" <<<"$name"; then
    rows+=("| $name | skipped: not in TRANSMOMO_ONLY | 0 |")
    return 0
  fi
  t0=$(date +%s)
  echo "== $name"
  if "$@"; then
    rows+=("| $name | ran | $(( $(date +%s) - t0 )) |")
  else
    rows+=("| $name | **FAILED** | $(( $(date +%s) - t0 )) |")
    table failed
    exit 1
  fi
}
skip() {
  echo "== $1: skipped: $2"
  rows+=("| $1 | skipped: $2 | 0 |")
}
have() { command -v "$1" >/dev/null 2>&1; }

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

stage "cargo test (default features: std)" env TRANSMOMO_REQUIRE_ISA="$req" cargo test --release
stage "cargo test -p transmomo-ffi (the boundary's panic guard, the C-ABI fuzz corpus replayed)" \
  cargo test --release -p transmomo-ffi
# Bounds-checked kernels under every test that drives them (the CLI, input and learning-space
# tests run the same kernels as these, checked or not, in the stage above).
stage "cargo test --features checked-kernels (every microkernel address bounds-checked)" \
  env TRANSMOMO_REQUIRE_ISA="$req" cargo test --release --features checked-kernels --lib --test reference \
  --test stream --test stream_group --test robustness --test properties --test fuzz_corpus --test ensemble \
  --test hold_edges
stage "cargo test --no-default-features --features alloc" cargo test --release --no-default-features --features alloc
stage "cargo test --no-default-features (no_std, no alloc)" cargo test --release --no-default-features

no_std() {
  (cd ensure_no_std && cargo build --release && ./target/release/ensure_no_std) &&
    echo "ensure_no_std: 1 passed, 0 failed" &&
    (cd ensure_no_std && RUSTFLAGS="-C target-cpu=native" CARGO_TARGET_DIR=target/native cargo build --release &&
      ./target/native/release/ensure_no_std) &&
    echo "ensure_no_std (native): 1 passed, 0 failed"
}
stage "ensure_no_std: #![no_std] without an allocator, run-time and compile-time SIMD, on $TRANSMOMO_EXPECT_ISA" no_std

abi() {
  tools/gen_header.sh --check && cargo build --release -p transmomo-ffi || return 1
  local stray
  stray=$(nm -D --defined-only target/release/libtransmomo.so | awk '{print $3}' | grep -v '^tm_' || true)
  if [ -n "$stray" ]; then
    echo "exported without the tm_ prefix: $stray" >&2
    return 1
  fi
  python3 - <<'PY'
import re, sys
readme = open("README.md").read()
blocks = re.findall(r"```c\n(.*?)```", readme, re.S)
if open("ffi-tests/example.c").read() not in blocks:
    sys.exit("README's C example differs from ffi-tests/example.c")
PY
}
stage "C ABI: the header is cbindgen's, every export tm_-prefixed, the README's C example verbatim" abi

if have cc && have c++ && have make && have valgrind; then
  stage "C and C++ tests: static, shared, options compatibility, ASan+UBSan, valgrind (single-threaded quick subset), examples" \
    make -C ffi-tests check
  if [ $full = 1 ]; then
    stage "under valgrind: the C suite's threaded and heavy tests, the C++ quick subset, the boundary suite" make -C ffi-tests check-valgrind-more
    stage "C ABI latency: static and shared library beside the Rust CLI, on $TRANSMOMO_EXPECT_ISA" \
      make -C ffi-tests bench BENCH_ITERS=50
  fi
else
  skip "C and C++ tests" "needs cc, c++, make and valgrind (apt-get install gcc g++ make valgrind)"
fi

install_check() {
  local prefix
  prefix=$(mktemp -d)
  tools/install.sh "$prefix" >/dev/null || return 1
  export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
  cc -std=c99 -Wall -Wextra -Werror -pedantic ffi-tests/example.c $(pkg-config --cflags --libs transmomo) \
    -lm -Wl,-rpath,"$prefix/lib" -o "$prefix/example" && "$prefix/example" &&
    cc -std=c99 -Wall -Wextra -Werror -pedantic ffi-tests/example.c $(pkg-config --cflags transmomo) \
      "$prefix/lib/libtransmomo.a" $(pkg-config --libs-only-l --static transmomo | sed 's/-ltransmomo//') \
      -o "$prefix/example_static" && "$prefix/example_static"
  local rc=$?
  rm -rf "$prefix"
  return $rc
}
if have cc && have pkg-config; then
  stage "install + pkg-config: the README's C example against an installed copy" install_check
else
  skip "install + pkg-config" "needs cc and pkg-config (apt-get install gcc pkg-config)"
fi

csharp() {
  mkdir -p target/csharp &&
    mcs -out:target/csharp/test.exe bindings/csharp/Transmomo.cs bindings/csharp/test/Test.cs &&
    LD_LIBRARY_PATH=target/release mono target/csharp/test.exe fixtures
}
if have mcs && have mono; then
  stage "C# bindings with Mono: the fixtures through P/Invoke" csharp
else
  skip "C# bindings" "needs Mono (apt-get install mono-mcs mono-runtime)"
fi

python_pkg() {
  local venv=target/pyvenv
  rm -rf "$venv" target/wheels
  python3 -m venv "$venv" &&
    "$venv/bin/pip" install -q --upgrade pip &&
    "$venv/bin/pip" install -q "maturin>=1.5,<2" "cffi>=1.15" numpy pytest ray &&
    (cd python && "../$venv/bin/maturin" build --release -o ../target/wheels --interpreter "../$venv/bin/python") &&
    "$venv/bin/pip" install -q --force-reinstall --no-deps target/wheels/transmomo-*.whl &&
    # From outside python/, so the installed package (with its native library) is imported.
    (cd target && "pyvenv/bin/python" -m pytest -q ../python/tests)
}
if have python3 && python3 -m venv --help >/dev/null 2>&1; then
  stage "Python package (maturin, cffi over the C ABI): wheel, fresh venv, pytest" python_pkg
else
  skip "Python package" "needs python3 with venv (apt-get install python3-venv)"
fi

if [ $full = 1 ]; then
  stage "benches: each criterion benchmark run once" cargo test --release --benches
  if [ -x /usr/bin/rustc ] && [ -d /usr/lib/rustlib/aarch64-unknown-linux-gnu ] && have qemu-aarch64; then
    # A subshell: Debian's rustc stays out of the stages after it.
    aarch64() (
      export RUSTC=/usr/bin/rustc
      export CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER=aarch64-linux-gnu-gcc
      export CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_RUNNER=qemu-aarch64
      local arm=(--release --target aarch64-unknown-linux-gnu --target-dir target/aarch64)
      # What checks NEON and the no_std build: the kernels (lib), the PyTorch fixtures on
      # every path (reference), the stream, the learning space and properties, and the CLI
      # end to end on 2D and 3D (spawned through qemu: TRANSMOMO_TEST_RUNNER, no binfmt_misc
      # here). The rest (input cleaning, refusals, the eval table, the fuzz corpus) runs
      # the same arithmetic on every ISA and is left to the native stages.
      TRANSMOMO_REQUIRE_ISA=neon TRANSMOMO_TEST_RUNNER=qemu-aarch64 /usr/bin/cargo test "${arm[@]}" --lib \
        --test reference --test stream --test stream_group --test properties --test learning_space &&
        TRANSMOMO_REQUIRE_ISA=neon TRANSMOMO_TEST_RUNNER=qemu-aarch64 /usr/bin/cargo test "${arm[@]}" --test cli \
          -- retarget_command_matches_pytorch three_d_outputs &&
        /usr/bin/cargo build "${arm[@]}" --no-default-features
    )
    stage "aarch64 (NEON) under qemu: kernels, PyTorch fixtures, stream, CLI 2D and 3D, no_std build" aarch64
  else
    skip "aarch64 under qemu" "needs Debian's rustc with an arm64 std and qemu-user (tools/setup.sh --full)"
  fi
  if have cargo-afl; then
    stage "fuzzing: every target under AFL++ for ${TRANSMOMO_FUZZ_SECONDS:-60} s" tools/fuzz.sh "${TRANSMOMO_FUZZ_SECONDS:-60}"
  else
    skip "fuzzing" "needs cargo-afl (cargo install cargo-afl); the corpus replayed in cargo test"
  fi
  if have blender && have assimp; then
    stage "BVH import: Blender 3.4 and assimp read the tool's BVH" \
      cargo test --release --bin transmomo blender_and_assimp_read_the_files -- --nocapture
  else
    skip "BVH import check" "needs blender and assimp (apt-get install blender assimp-utils)"
  fi
  if have assimp && [ -f /usr/include/assimp/Importer.hpp ] && [ -f /usr/share/assimp/models/BVH/01_01.bvh ]; then
    stage "C++ motion tool (assimp): BVH and glTF onto another rig, the BVH read back and checked" \
      make -C tools/cpp check
  else
    skip "C++ motion tool" "needs assimp's headers and test models (apt-get install libassimp-dev assimp-utils assimp-testmodels)"
  fi
  if have godot3-server; then
    stage "Godot 3 plug-in: the demo scene headless (bones against the stream, latency, errors), then under valgrind" \
      make -C plugins/godot test valgrind
  else
    skip "Godot plug-in" "needs godot3-server (apt-get install godot3-server)"
  fi
fi

lint() {
  cargo clippy --release --workspace --all-targets -- -D warnings &&
    (cd ensure_no_std && cargo clippy --release -- -D warnings) &&
    cargo fmt --all -- --check
}
if cargo clippy --version >/dev/null 2>&1 && cargo fmt --version >/dev/null 2>&1; then
  stage "cargo clippy and cargo fmt --check" lint
else
  skip "clippy and fmt" "needs the clippy and rustfmt components (rustup component add clippy rustfmt)"
fi

table passed
