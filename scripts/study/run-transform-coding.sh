#!/usr/bin/env bash
# The transform-coding prototype of issue 11 (docs/accuracy-vs-time.md, "A transform-coded stage,
# prototyped"), end to end: per material the study's 64 x 64 onionBTF, the bundled compress.xml's
# codeBTF and its rendering, the prototype's relative RMSE and bytes at every step (measure), and
# rendered PSNR / MSSIM of the saved points and of the PCA baseline at their bytes (render); then
# one CSV and one plot per material (plot), with the MLVQ rows of the committed R-D study.
#
#   scripts/study/run-transform-coding.sh [--materials NAME...] [--workers N] BUILD_DIR OUT_DIR
#
# Writes OUT_DIR/MATERIAL-measured.json, OUT_DIR/MATERIAL-rendered.json, OUT_DIR/MATERIAL-default.json
# (the bundled default's bytes and rendered quality) and OUT_DIR/plots/ (transform-coding.csv,
# tc-MATERIAL.png). About 25 min a material on 2 cores; 4 GB of decoded onionBTFs at a time.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
materials=(stone_rough lacquer_glossy weave slate_hdr)
workers=2
while [ $# -gt 2 ]; do
  case "$1" in
    --materials) shift; materials=(); while [ $# -gt 2 ] && [[ "$1" != --* ]]; do materials+=("$1"); shift; done ;;
    --workers) workers=$2; shift 2 ;;
    *) sed -n '2,12p' "$0" >&2; exit 2 ;;
  esac
done
case "${1:-}" in -h|--help) sed -n '2,12p' "$0"; exit 0 ;; esac
[ $# -eq 2 ] || { sed -n '2,12p' "$0" >&2; exit 2; }
build=$(cd "$1" && pwd)
mkdir -p "$2"
out=$(cd "$2" && pwd)
for tool in synthesizer preprocessor resampler compressor previewer pca_baseline; do
  [ -x "$build/bin/$tool" ] || { echo "run-transform-coding.sh: $build/bin/$tool missing" >&2; exit 2; }
done
venv=${BTFCUT_STUDY_VENV:-$build/study-venv}
"$here/setup-venv.sh" "$venv"
py() { "$venv/bin/python" "$here/transform_coding.py" "$@"; }
field() { "$venv/bin/python" -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$@"; }
export POCL_CACHE_DIR=${POCL_CACHE_DIR:-$out/pocl-cache} BTFCUT_DATA_DIR=$root/data

for m in "${materials[@]}"; do
  start=$(date +%s)
  # The steps each material's points are saved at (cap 64 components a channel): from about the
  # smallest file the PCA can reach to about 1:200. The HDR slate is coded in the square-root
  # domain, where its rendered error is even (LogLuv, the Compressor's HDR domain, was measured
  # and is not: the docs give its figures).
  if [ "$m" = slate_hdr ]; then
    domain=sqrt-ycbcr steps=(6.4 3.2 1.6 0.8 0.4 0.1 0.025)
  else
    domain=ycbcr steps=(1.6 0.8 0.4 0.2 0.1 0.05 0.02)
  fi
  py prepare "$m" --build "$build" --work "$out/work" | tail -1 > "$out/$m-default.json"
  saves=()
  for s in "${steps[@]}"; do saves+=("64:$s"); done
  py measure "$out/work/data/$m.onionBTF" "$out/$m-measured.json" --domain "$domain" \
    --steps "${steps[@]}" 0.012 0.008 0.005 --caps none 64 24 \
    --save-prefix "$out/work/data/$m" --save "${saves[@]}"
  py render "$m" "$out/$m-measured.json" "$out/$m-rendered.json" --onion "$out/work/data/$m.onionBTF" \
    --build "$build" --work "$out/work/render-$m" --workers "$workers" \
    --match "$(field "$out/$m-default.json" match)" --reference "$(field "$out/$m-default.json" reference)"
  echo "run-transform-coding.sh: $m done in $(( $(date +%s) - start )) s"
done
rendered=()
for m in "${materials[@]}"; do rendered+=("$out/$m-rendered.json"); done
py plot "$out/plots" "${rendered[@]}" --study "$root/docs/study/rd-default-s11/rd.csv" \
  "$root/docs/study/rd-hdr-roots/rd-square-roots.csv"
echo "run-transform-coding.sh: $out/plots"
