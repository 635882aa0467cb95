#!/usr/bin/env bash
# The libraries built shared (BUILD_SHARED_LIBS=ON), installed into a fresh
# prefix and used from there: each shared library's soname carries the
# version, the installed command finds them beside it (its RPATH), and the
# installed-package consumer (tests/consumer) builds, links them and runs,
# its plugin too; and each library exports its public namespace only. Usage: tools/shared-library-check.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-shared}
start=$(date +%s)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=ON \
  -DPOLYBLEND_BUILD_TESTS=OFF -DPOLYBLEND_BUILD_EXAMPLES=OFF > /dev/null
cmake --build "$build" -j2 --target polyblend_cli
prefix=$(realpath "$build")/prefix
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" > /dev/null
version=$(env -u LD_LIBRARY_PATH "$prefix/bin/polyblend" --version | sed 's/^polyblend //')
abi=${version%.*}
libdir=$(dirname "$(find "$prefix" -name libpolyblend.so | head -1)")
for name in polyblend polyblend_numeric polyblend_pictures; do
  soname=$(readelf -d "$libdir/lib$name.so" | sed -n 's/.*(SONAME).*\[\(.*\)\]/\1/p')
  if [ "$soname" != "lib$name.so.$abi" ]; then
    echo "shared-library check: lib$name.so has the soname '$soname', not lib$name.so.$abi" >&2
    exit 1
  fi
done
# Each exports namespace polyblend only (cmake/exports.map): no CGAL, Boost,
# pugixml or standard library instantiation leaks into its users' links.
for name in polyblend polyblend_numeric polyblend_pictures; do
  leaked=$(nm -DC --defined-only "$libdir/lib$name.so" | cut -d' ' -f3- | grep -v -e '^polyblend::' -e ' for polyblend::' || true)
  if [ -n "$leaked" ]; then
    echo "shared-library check: lib$name.so exports symbols outside namespace polyblend:" >&2
    echo "$leaked" | head -5 >&2
    exit 1
  fi
done
# The installed command resolves its libraries in the prefix, with no help.
loaded=$(env -u LD_LIBRARY_PATH ldd "$prefix/bin/polyblend" | sed -n "s/.*libpolyblend.so.$abi => \([^ ]*\).*/\1/p")
if [ -z "$loaded" ] || [ "$(realpath "$loaded")" != "$(realpath "$libdir/libpolyblend.so.$abi")" ]; then
  echo "shared-library check: the installed polyblend loads '$loaded', not $libdir/libpolyblend.so.$abi" >&2
  exit 1
fi
env -u LD_LIBRARY_PATH "$prefix/bin/polyblend" blend tests/data/sets/paper-bird-donkey-n200/*.poly \
  -o "$build/blend.poly" > /dev/null
cmake -S tests/consumer -B "$build/consumer" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build/consumer" > /dev/null
"$build/consumer/consumer"
"$build/consumer/plugin_user"
echo "shared-library check: sonames lib*.so.$abi, exports, installed command and consumer ok, $(( $(date +%s) - start )) s"
