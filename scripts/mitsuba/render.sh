#!/usr/bin/env bash
# Renders the bundled Mitsuba 3 scene (examples/mitsuba: a sphere and a plane under a sky and a
# sun) with a codeBTF through the btfcut plugin, and prints the time and BTF lookups per second.
#   render.sh CODE.codeBTF OUT.exr [--spp N] [--variant llvm_ad_rgb|scalar_rgb] [--report R.json]
#             [--resolution R] [--bsdf btfcut|roughconductor|raw-nn] [--interpolation 4d|6d] ...
# First use creates the venv (pinned Mitsuba, Dr.Jit, NumPy from PyPI, and python/); env.sh says
# which Evaluator library and LLVM it uses.
set -euo pipefail
source "$(dirname "$0")/env.sh"
exec "$venv/bin/python" "$root/examples/mitsuba/render.py" "$@"
