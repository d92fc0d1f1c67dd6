#!/usr/bin/env bash
# Builds and installs the C library: tools/install.sh [PREFIX] (default /usr/local).
# Installs lib/libtransmomo.{a,so}, include/transmomo.h, include/transmomo.hpp and
# lib/pkgconfig/transmomo.pc.
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=$(realpath -m "${1:-/usr/local}")
cargo build --release -p transmomo-ffi
version=$(sed -n 's/^version = "\(.*\)"/\1/p' ffi/Cargo.toml | head -1)
install -d "$prefix/lib/pkgconfig" "$prefix/include"
install -m 644 target/release/libtransmomo.a "$prefix/lib/"
install -m 755 target/release/libtransmomo.so "$prefix/lib/"
install -m 644 include/transmomo.h include/transmomo.hpp "$prefix/include/"
sed -e "s|@PREFIX@|$prefix|" -e "s|@VERSION@|$version|" ffi/transmomo.pc.in > "$prefix/lib/pkgconfig/transmomo.pc"
echo "installed libtransmomo $version into $prefix"
