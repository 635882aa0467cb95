#!/usr/bin/env bash
# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer, and a
# short run of every fuzz target on its seeds, in one clang build folder
# (doc/reliability.md). Usage: tools/sanitizer-checks.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-asan}
start=$(date +%s)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER=clang++ \
  -DPOLYBLEND_SANITIZE=ON -DPOLYBLEND_FUZZ=ON -DPOLYBLEND_BUILD_EXAMPLES=OFF
cmake --build "$build" -j2
# The 20,000-vertex sets take minutes each when instrumented; the plain build runs them.
ctest --test-dir "$build" --output-on-failure -j2 -E 'n20000|greenland'
echo "sanitizer checks: $(( $(date +%s) - start )) s"
