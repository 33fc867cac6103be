#!/usr/bin/env bash
# Builds, from nothing, the libxml2 of this machine (Debian's source package
# of the installed version, with Debian's patches) instrumented for fuzzing:
# clang 14 with -fsanitize=fuzzer-no-link,address,undefined, so that
# libFuzzer sees coverage inside the parser and the XSD validator, and ASan
# and UBSan check them (reliability.md §7 C.7). Installs into PREFIX; the
# fuzz build links it with -DHSFANIM_FUZZ_LIBXML2_PREFIX=PREFIX.
#
#   tests/fuzz/libxml2/build-instrumented.sh [DIR]     (default: build/fuzz-libxml2)
#
# DIR/src holds the source, DIR/prefix the installation. Needs root (or
# sudo) only to add a deb-src entry when none exists and to install the
# build tools (dpkg-dev, autoconf, automake, libtool); safe to run again.
set -euo pipefail
cd "$(dirname "$0")/../../.."
dir=$(realpath -m "${1:-build/fuzz-libxml2}")
prefix=$dir/prefix
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)

version=$(dpkg-query -W -f='${Version}' libxml2)
echo "== libxml2 $version from Debian's source package into $prefix"

# apt-get source needs a deb-src line for the suites the binary packages come from.
if ! grep -rqs '^Types:.*deb-src\|^deb-src ' /etc/apt/sources.list /etc/apt/sources.list.d/; then
  codename=$(. /etc/os-release && echo "$VERSION_CODENAME")
  echo "adding /etc/apt/sources.list.d/hsfanim-deb-src.sources ($codename)"
  "${sudo_cmd[@]}" tee /etc/apt/sources.list.d/hsfanim-deb-src.sources >/dev/null <<EOF
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: $codename $codename-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg

Types: deb-src
URIs: http://deb.debian.org/debian-security
Suites: $codename-security
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
  "${sudo_cmd[@]}" apt-get update -qq
fi
missing=()
for p in dpkg-dev autoconf automake libtool pkg-config clang-14 libclang-rt-14-dev zlib1g-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

mkdir -p "$dir/src"
src=$(find "$dir/src" -maxdepth 1 -type d -name 'libxml2-*' | head -n 1)
if [ -z "$src" ]; then
  # The installed version exactly; dpkg-source applies Debian's patches.
  (cd "$dir/src" && apt-get source -qq "libxml2=$version")
  src=$(find "$dir/src" -maxdepth 1 -type d -name 'libxml2-*' | head -n 1)
fi
echo "== source: $src"

flags="-O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all"
build=$dir/build
mkdir -p "$build"
# As Debian's rules do (dh_autoreconf): the shipped build files come from an
# older automake, and make would try to regenerate them half-way otherwise.
if [ ! -f "$src/.hsfanim-autoreconf" ]; then
  (cd "$src" && autoreconf -fi >/dev/null 2>&1 && touch .hsfanim-autoreconf)
fi
cd "$build"
# As Debian's build, less what is not installed here or not needed for
# parsing from memory: no Python bindings, no ICU, no lzma.
"$src/configure" --quiet --prefix="$prefix" --enable-shared --disable-static \
  --without-python --without-icu --without-lzma --with-zlib \
  CC=clang-14 CFLAGS="$flags" LDFLAGS="-fsanitize=address,undefined"
make -s -j"$(nproc)" libxml2.la
# The library, its headers and its .pc file; not the programs, which would
# need building too.
make -s install-libLTLIBRARIES install-pkgconfigDATA
make -s -C include install
echo "== installed: $(ls "$prefix"/lib/libxml2.so* | head -n 1)"
echo "configure the fuzz build with -DHSFANIM_FUZZ_LIBXML2_PREFIX=$prefix"
