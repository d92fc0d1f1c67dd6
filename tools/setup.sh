#!/usr/bin/env bash
# Installs what tools/test.sh's stages need on a Debian machine with Rust, as root (run by
# tools/test.sh itself and by .ci/run): nothing that is already there, and nothing it cannot
# get (one line each, naming what to install; the stage that needs it is then skipped).
#
#   tools/setup.sh [--full]
#
# Default stages: a C compiler and make, valgrind, pkg-config, Mono (mcs, mono) and Python's
# venv. --full adds the aarch64 toolchain under qemu (Debian's rustc with an arm64 standard
# library, a cross linker, qemu-user), Blender and assimp (the BVH import check), Godot 3's
# headless server and assimp's headers (the engine plug-in and the C++ tool) and cargo-afl
# (fuzzing).
set -uo pipefail
full=0
[ "${1:-}" = "--full" ] && full=1

have() { command -v "$1" >/dev/null 2>&1; }
say() { echo "setup: $*" >&2; }

apt_ok=0
if [ "$(id -u)" = 0 ] && have apt-get; then
  apt_ok=1
fi
updated=0
apt_install() {
  # apt_install WHAT PKG...: installs the packages, or says what to install.
  local what=$1
  shift
  if [ $apt_ok = 0 ]; then
    say "$what missing and not root with apt-get: install $* (its stage is skipped)"
    return 1
  fi
  if [ $updated = 0 ]; then
    apt-get update -qq >/dev/null 2>&1 || true
    updated=1
  fi
  if ! DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$@" >/dev/null 2>&1; then
    say "$what could not be installed: apt-get install $* (its stage is skipped)"
    return 1
  fi
}

missing=()
for t in cc c++ make pkg-config valgrind; do have "$t" || missing+=("$t"); done
[ ${#missing[@]} -gt 0 ] && apt_install "${missing[*]}" gcc g++ make pkg-config valgrind
{ have mcs && have mono; } || apt_install "Mono (C# tests)" mono-mcs mono-runtime
{ have python3 && python3 -m venv --help >/dev/null 2>&1; } || apt_install "Python venv" python3 python3-venv

if [ $full = 1 ]; then
  if ! { [ -d /usr/lib/rustlib/aarch64-unknown-linux-gnu ] && have qemu-aarch64 && [ -x /usr/bin/rustc ]; }; then
    if [ $apt_ok = 1 ]; then
      dpkg --add-architecture arm64 && updated=0
    fi
    apt_install "the aarch64 toolchain" rustc-web cargo-web libstd-rust-web-dev:arm64 gcc-aarch64-linux-gnu \
      libc6-dev-arm64-cross qemu-user
  fi
  { have blender && have assimp; } || apt_install "Blender and assimp (BVH import check)" blender assimp-utils
  have godot3-server || apt_install "Godot 3 headless (the plug-in's scene)" godot3-server
  { [ -f /usr/include/assimp/Importer.hpp ] && [ -f /usr/share/assimp/models/BVH/01_01.bvh ]; } ||
    apt_install "assimp's C++ headers and test models (tools/cpp)" libassimp-dev assimp-testmodels
  if ! have cargo-afl; then
    cargo install cargo-afl --locked --version 0.18.2 >/dev/null 2>&1 ||
      say "cargo-afl could not be installed: cargo install cargo-afl --version 0.18.2 (fuzzing is skipped)"
  fi
  # AFL++'s runtime for this rustc (built once per compiler; already built is not an error).
  if have cargo-afl; then
    cargo afl config --build >/dev/null 2>&1 || true
  fi
fi
exit 0
