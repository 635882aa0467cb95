#!/usr/bin/env bash
# Installs the dependencies, builds polyblend and runs the demo: compatible
# hierarchies of a bird and a donkey, checked exactly, and a blend of the two.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
mkdir -p out
set -x
./build/polyblend hierarchy tests/data/sets/paper-bird-donkey-n200/*.poly -o out/bird-donkey.json --svg out/bird-donkey-levels.svg
./build/polyblend verify out/bird-donkey.json tests/data/sets/paper-bird-donkey-n200/*.poly
./build/polyblend blend --hierarchy out/bird-donkey.json --weights 0.5,0.5 -o out/bird-donkey-blend.svg
