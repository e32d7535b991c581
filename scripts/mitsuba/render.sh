#!/usr/bin/env bash
# Renders the bundled Mitsuba 3 scene (examples/mitsuba: a sphere and a plane under a sky and a
# sun) with a codeBTF through the btfcut plugin, and prints the time and BTF lookups per second.
#   render.sh CODE.codeBTF OUT.exr [--spp N] [--variant llvm_ad_rgb|scalar_rgb] [--report R.json]
#             [--resolution R] [--bsdf btfcut|roughconductor|raw-nn] [--interpolation 4d|6d] ...
# First use creates the venv (pinned Mitsuba, Dr.Jit, NumPy from PyPI, and python/):
# BTFCUT_MITSUBA_VENV, default BUILD_DIR/mitsuba-venv. The Evaluator library is the build tree's
# (BTFCUT_BUILD_DIR, default build/) when it has one, else the installed libbtfcut-evaluator0.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${BTFCUT_BUILD_DIR:-$root/build}
venv=${BTFCUT_MITSUBA_VENV:-$build/mitsuba-venv}
"$here/setup-venv.sh" "$venv" >&2
if [ -z "${BTFCUT_EVALUATOR_LIBRARY:-}" ] && [ -e "$build/lib/libbtfcut_evaluator.so" ]; then
  export BTFCUT_EVALUATOR_LIBRARY="$build/lib/libbtfcut_evaluator.so"
fi
# Dr.Jit's llvm variants need LLVM 19 (Debian: libllvm19, scripts/install-deps.sh).
if [ -z "${DRJIT_LIBLLVM_PATH:-}" ]; then
  for candidate in /usr/lib/*/libLLVM.so.19* /usr/lib/llvm-19/lib/libLLVM.so*; do
    if [ -e "$candidate" ]; then export DRJIT_LIBLLVM_PATH="$candidate"; break; fi
  done
fi
exec "$venv/bin/python" "$root/examples/mitsuba/render.py" "$@"
