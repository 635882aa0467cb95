#!/usr/bin/env bash
# Peak memory of a large construction (doc/reliability.md): the three
# 20,000-vertex outlines of Canada, the USA and Greenland resampled to
# N (default 100,000) corresponding vertices, built and verified, under
# /usr/bin/time -v.  Usage: tools/measure-construction-memory.sh BUILD_DIR [N]
set -euo pipefail
build=${1:?usage: $0 BUILD_DIR [N]}
n=${2:-100000}
root="$(cd "$(dirname "$0")/.." && pwd)"
cmake --build "$build" --target construction_memory
/usr/bin/time -v "$build/bench/construction_memory" "$root/tests/data/sets/geo-canada-usa-greenland-n20000" "$n" 2>&1 |
  grep -E "^(resampled|built|verified|peak)|Maximum resident|Elapsed"
