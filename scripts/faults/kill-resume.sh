#!/usr/bin/env bash
# kill -9 a real compression at random moments across its stages, resume it each time, and check
# that every round ends at the uninterrupted run's bytes (issue 15.5; a benchmark, not a CI test).
#   bash scripts/faults/kill-resume.sh [BUILD] [OUT] [--material stone_rough] [--side 32] [--kills 20]
# Prints each kill's moment and phase; figures in OUT/kill-resume.json. Exit 1 when a round differs.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
out=${2:-$root/out/kill-resume}
shift $(( $# < 2 ? $# : 2 ))
exec python3 "$root/scripts/faults/kill_resume.py" "$build" "$out" "$@"
