#!/usr/bin/env bash
# The rate-distortion mode of the study (docs/accuracy-vs-time.md, "Rate-distortion"): MLVQ at
# several thresholds and the factor codec at several steps against the PCA baseline at each file's
# bytes, on the periodic weave and the non-periodic materials, scored against the uncompressed onionBTF.
#
#   scripts/study/run-rd.sh [--side N] [--materials NAME...] [--thresholds T...] [--factor-steps S...]
#                           [--edit KNOB=VALUE...] [--workers N] [--reuse EARLIER_OUT] BUILD_DIR OUT_DIR
#
# Writes OUT_DIR/rd.csv, OUT_DIR/plots/rd-NAME.png (PSNR and relative RMSE against bytes, both
# codecs) and OUT_DIR/summary.md (each codec and PCA side by side at equal bytes). Defaults: 64 x 64
# texels, all four materials, thresholds 0.9 0.94 0.97 0.98 0.99 on every compare node of
# compress.xml, factor steps 1.6 0.8 0.4 0.2 0.1 (compress_factor.xml), one worker. --edit changes the MLVQ config as the study's knobs do (e.g.
# refine=off); --reuse takes an earlier run's onionBTFs (same side) instead of synthesizing again.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
args=()
while [ $# -gt 2 ]; do args+=("$1"); shift; done
[ $# -eq 2 ] || { sed -n '2,14p' "$0" >&2; exit 2; }
case "$1" in -h|--help) sed -n '2,14p' "$0"; exit 0 ;; esac
build=$(cd "$1" && pwd)
out=$2
for tool in synthesizer preprocessor resampler compressor previewer bench_evaluator study_truth_rmse pca_baseline; do
  [ -x "$build/bin/$tool" ] || { echo "run-rd.sh: $build/bin/$tool missing (build it: ninja -C $build $tool)" >&2; exit 2; }
done
venv=${BTFCUT_STUDY_VENV:-$build/study-venv}
"$here/setup-venv.sh" "$venv"
mkdir -p "$out"
exec "$venv/bin/python" "$here/rd.py" --build "$build" --out "$out" "${args[@]}"
