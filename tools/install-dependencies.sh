#!/usr/bin/env bash
# Installs the Debian 12 packages polyblend needs to build and test.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
sudo_if_needed() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }
sudo_if_needed apt-get update -qq
sudo_if_needed apt-get install -y -qq --no-install-recommends \
  cmake make g++ ccache \
  libcgal-dev libboost-dev libgmp-dev libmpfr-dev \
  libgtest-dev libbenchmark-dev nlohmann-json3-dev libcli11-dev libcairo2-dev libpugixml-dev libeigen3-dev pkg-config \
  doxygen libcpp-httplib-dev chromium
# clang with its sanitizer and libFuzzer runtimes, for tools/sanitizer-checks.sh;
# clang-format for the layout check of the tests.
sudo_if_needed apt-get install -y -qq --no-install-recommends clang libclang-rt-14-dev clang-format
# The aarch64 compile check of the numeric sources (tools/portable-lanes-check.sh).
sudo_if_needed apt-get install -y -qq --no-install-recommends g++-aarch64-linux-gnu
# The browser test of `polyblend view`: Node.js and Playwright's library
# (no browser download: it drives the Chromium above).
if ! command -v npm >/dev/null; then
  sudo_if_needed apt-get install -y -qq --no-install-recommends nodejs npm
fi
(cd "$(dirname "$0")/../tests/browser" && npm ci --no-audit --no-fund --loglevel=error)
