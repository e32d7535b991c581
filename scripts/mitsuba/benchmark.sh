#!/usr/bin/env bash
# The Mitsuba figures of docs/mitsuba.md in one run (examples/mitsuba/benchmark.py): each
# contender renders the bundled scene in its own process, then one table is printed.
#   benchmark.sh CODE.codeBTF OUT_DIR [--spp 64] [--resolution 256] [--only NAME...]
set -euo pipefail
source "$(dirname "$0")/env.sh"
exec "$venv/bin/python" "$root/examples/mitsuba/benchmark.py" "$@"
