#!/usr/bin/env bash
# The accuracy-vs-time study (docs/accuracy-vs-time.md): every knob that trades accuracy for time,
# on synthesized materials, into OUT_DIR/study.csv, OUT_DIR/plots/*.png and OUT_DIR/summary.md.
#
#   scripts/study/run-study.sh [--quick|--medium|--full] [--materials NAME...] [--knobs KNOB...]
#                              [--skip modifiers|pca] [--workers N] BUILD_DIR OUT_DIR
#
# --quick (default): 6x6 texels, a coarse 8x4x5x5 grid, every knob on one material, then the checks
# of check.py (the ctest study_quick); --medium: 8x8 texels on the bundled grid, every knob on two
# materials; --full: 16x16 texels, every knob on two materials (two workers). Needs the tools built in BUILD_DIR
# (synthesizer preprocessor resampler compressor previewer bench_evaluator study_truth_rmse; and
# pca_baseline for the PCA rows). matplotlib comes from PyPI into a venv: BTFCUT_STUDY_VENV, default
# BUILD_DIR/study-venv. OUT_DIR is replaced. --skip leaves out an optional knob (e.g. a build older
# than data/configs/compress_modifiers.xml); --knobs keeps only those knobs' points (and the defaults);
# --workers runs N tools at once (default: the mode's, 1 for medium; times are compared in CPU seconds).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
mode=quick
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --quick|--medium|--full) mode=${1#--}; shift ;;
    --workers) extra+=("$1" "$2"); shift 2 ;;
    --materials|--skip|--knobs) extra+=("$1"); shift; while [ $# -gt 2 ] && [ "${1#--}" = "$1" ]; do extra+=("$1"); shift; done ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) break ;;
  esac
done
[ $# -eq 2 ] || { echo "usage: run-study.sh [--quick|--medium|--full] [--materials NAME...] [--knobs KNOB...] [--skip KNOB...] [--workers N] BUILD_DIR OUT_DIR" >&2; exit 2; }
build=$(cd "$1" && pwd)
out=$2
for tool in synthesizer preprocessor resampler compressor previewer bench_evaluator study_truth_rmse; do
  [ -x "$build/bin/$tool" ] || { echo "run-study.sh: $build/bin/$tool missing (build it: ninja -C $build $tool)" >&2; exit 2; }
done
venv=${BTFCUT_STUDY_VENV:-$build/study-venv}
"$here/setup-venv.sh" "$venv"
rm -rf "$out"
mkdir -p "$out"
args=(--mode "$mode" --build "$build" --out "$out")
[ ${#extra[@]} -gt 0 ] && args+=("${extra[@]}")
"$venv/bin/python" "$here/study.py" "${args[@]}"
if [ "$mode" = quick ]; then
  "$venv/bin/python" "$here/check.py" "$out"
fi
