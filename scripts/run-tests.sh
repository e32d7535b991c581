#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the whole test suite (ctest) on PoCL's CPU device.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BTFCUT_BUILD_DIR:-$root/build}
bash "$root/scripts/install-deps.sh"
bash "$root/scripts/build.sh"
# One PoCL kernel cache and temp dir per build tree (set by ctest for each test, see tests/CMakeLists.txt).
cd "$build"
ctest --output-on-failure -j "$(nproc)" --timeout 900
