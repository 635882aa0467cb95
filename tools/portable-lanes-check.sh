#!/usr/bin/env bash
# The blend with the portable lanes of src/blend/Lanes.h, forced where SSE2 is
# there: the blend and repair tests in their own build folder, and the
# blends of every small corpus set equal to those of the SSE2 build in
# MAIN_BUILD to 1e-12 of the diagonal. Then, if the aarch64 cross compiler
# is installed, every source of the numeric target (no CGAL) compiled for aarch64, where
# the portable lanes are the only ones. Usage:
#   tools/portable-lanes-check.sh [MAIN_BUILD [BUILD_DIR]]
set -euo pipefail
cd "$(dirname "$0")/.."
main=${1:-build}
build=${2:-build-portable}
start=$(date +%s)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DPOLYBLEND_PORTABLE_LANES=ON -DPOLYBLEND_BUILD_EXAMPLES=OFF >/dev/null
cmake --build "$build" -j2 --target polyblend_cli test_blender test_blender_corpus test_repair
"$build/tests/test_blender" --gtest_brief=1
"$build/tests/test_blender_corpus" --gtest_brief=1
"$build/tests/test_repair" --gtest_brief=1 --gtest_filter='-*n20000*'
python3 tools/compare_blends.py "$main/polyblend" "$build/polyblend" 1e-12

if command -v aarch64-linux-gnu-g++ >/dev/null; then
  # Boost, nlohmann-json and Eigen are header-only: their headers alone, without
  # the host's others (CGAL among them, which the numeric target must not need).
  headers_only=$(mktemp -d)
  trap 'rm -rf "$headers_only"' EXIT
  ln -s /usr/include/boost "$headers_only/boost"
  ln -s /usr/include/nlohmann "$headers_only/nlohmann"
  ln -s /usr/include/eigen3/Eigen "$headers_only/Eigen"
  ln -s /usr/include/eigen3/unsupported "$headers_only/unsupported"
  for source in src/base/*.cpp src/correspondence/*.cpp src/blend/*.cpp src/io/*.cpp; do
    aarch64-linux-gnu-g++ -std=c++17 -O2 -Wall -Wextra -Werror -DBOOST_ALLOW_DEPRECATED_HEADERS -Iinclude -I"$build/include" -Isrc \
      -isystem "$headers_only" -c "$source" -o /dev/null
  done
  echo "aarch64: the numeric target compiles"
fi
echo "portable lanes checks: $(( $(date +%s) - start )) s"
