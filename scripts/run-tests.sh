#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the whole test suite (ctest) on PoCL's CPU device;
# then the same suite in a Sanitize tree (clang, ASan + UBSan, scripts/sanitize.sh;
# BTFCUT_SANITIZE=0 skips it); then the fuzz smoke test: the libFuzzer tree (clang, ASan + UBSan),
# the committed corpora replayed in it and each target for BTFCUT_FUZZ_SECONDS (default 20; 0 skips
# it). docs/reliability.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BTFCUT_BUILD_DIR:-$root/build}
bash "$root/scripts/install-deps.sh"
bash "$root/scripts/build.sh"
# One PoCL kernel cache and temp dir per build tree (set by ctest for each test, see tests/CMakeLists.txt).
cd "$build"
ctest --output-on-failure -j "$(nproc)" --timeout 900
if [ "${BTFCUT_SANITIZE:-1}" != 0 ]; then
  bash "$root/scripts/sanitize.sh"
fi
fuzz_seconds=${BTFCUT_FUZZ_SECONDS:-20}
if [ "$fuzz_seconds" != 0 ]; then
  bash "$root/scripts/fuzz.sh" --replay
  bash "$root/scripts/fuzz.sh" --all "$fuzz_seconds"
fi
