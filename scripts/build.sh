#!/usr/bin/env bash
# Configures and builds btfcut in build/ (Release, Ninja); executables land in build/bin.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BTFCUT_BUILD_DIR:-$root/build}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${BTFCUT_BUILD_TYPE:-Release}"
cmake --build "$build" -j "$(nproc)"
