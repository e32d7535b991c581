#!/usr/bin/env bash
# Candidate search benchmark (docs/compressor.md, "Candidate index" and "Candidate pruning"): a
# SIZE x SIZE version of a material, compressed with one config in several search modes, side by
# side in one run:
#   index       the bundled default: FLANN index over row descriptors, exact SSIM on the nearest rows
#   exhaustive  every row (index="false"), with the exact pruning bound
#   unpruned    every row, no pruning (the thesis' search)
#
#   core/Compressor/bench/search_bench.sh BUILD_DIR [SIZE=64] [OUT_DIR] [MODES=index,exhaustive]
#                                         [CONFIG=data/configs/compress.xml] [MATERIAL=data/materials/default.xml]
#
# Prints seconds, CPU seconds, texels/s, comparisons, ratio, mean SSIM, relative RMSE and peak
# memory per mode, and whether exhaustive and unpruned wrote identical codeBTFs (they must).
# Not a test: exhaustive at 64 x 64 takes hours on two cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
build=${1:?BUILD_DIR}
size=${2:-64}
out=${3:-$(mktemp -d)}
modes=${4:-index,exhaustive}
config=${5:-$root/data/configs/compress.xml}
material=${6:-$root/data/materials/default.xml}
bin=$build/bin
mkdir -p "$out"
if [ ! -f "$out/m.onionBTF" ]; then
  sed -E "s/width=\"[0-9]+\" height=\"[0-9]+\"/width=\"$size\" height=\"$size\"/" "$material" > "$out/material.xml"
  "$bin/synthesizer" "$out/material.xml" "$out/raw" --quiet
  "$bin/preprocessor" "$root/data/configs/preprocess_ubo2003.xml" "$out/raw" "$out/m.tempBTF" --quiet
  "$bin/resampler" "$root/data/configs/resample.xml" "$out/m.tempBTF" "$out/m.onionBTF" --quiet
  rm -rf "$out/raw" "$out/m.tempBTF"
fi
# Each mode: the config with its pipeline's block compare units rewritten, pipeline and stages
# copied next to it so that relative src= paths resolve.
cfgdir=$(dirname "$config")
mkdir -p "$out/configs"
cp -r "$cfgdir/pipelines" "$cfgdir/stages" "$out/configs/"
pipeline=$(sed -n 's/.*<Pipeline src="\([^"]*\)".*/\1/p' "$config")
attributes() {
  case $1 in
    index) echo 'prune="true" index="true"' ;;
    exhaustive) echo 'prune="true" index="false"' ;;
    unpruned) echo 'prune="false" index="false"' ;;
    *) echo "unknown mode '$1' (index, exhaustive, unpruned)" >&2; exit 2 ;;
  esac
}
echo "| size | mode | seconds | CPU seconds | texels/s | comparisons | ratio | mean SSIM | rel. RMSE | peak MiB |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for mode in ${modes//,/ }; do
  sed -e 's/ prune="[a-z]*"//' -e 's/ index="[a-z]*"//' \
      -e "s/<CompareUnit \([^/]*type=\"BlockSSIM[^/]*\)\/>/<CompareUnit \1 $(attributes "$mode")\/>/" \
      "$cfgdir/$pipeline" > "$out/configs/pipelines/$mode.xml"
  sed "s#<Pipeline src=\"$pipeline\"/>#<Pipeline src=\"pipelines/$mode.xml\"/>#" "$config" > "$out/configs/$mode.xml"
  /usr/bin/time -f "%U %S %M" -o "$out/$mode.time" \
    "$bin/compressor" "$out/configs/$mode.xml" "$out/m.onionBTF" "$out/$mode.codeBTF" --report "$out/$mode.json" --quiet
  python3 - "$out/$mode.json" "$out/$mode.time" "$size" "$mode" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
user, system, peak_kb = open(sys.argv[2]).read().split()[-3:]
texels = sum(s["texels"] for s in r["stages"])
seconds = sum(s["seconds"] for s in r["stages"])
comparisons = sum(s["comparisons"] for s in r["stages"])
q = r["quality"]
print(f"| {sys.argv[3]}x{sys.argv[3]} | {sys.argv[4]} | {seconds:.0f} | {float(user) + float(system):.0f} | {texels / seconds:.1f} | "
      f"{comparisons / 1e6:.2f} M | 1:{r['compression_ratio']:.1f} | {q['mean_ssim']:.4f} | {q['relative_rmse']:.4f} | "
      f"{int(peak_kb) / 1024:.0f} |")
PY
done
if [ -f "$out/exhaustive.codeBTF" ] && [ -f "$out/unpruned.codeBTF" ]; then
  cmp -s "$out/exhaustive.codeBTF" "$out/unpruned.codeBTF" && echo "exhaustive and unpruned codeBTFs identical" \
    || echo "exhaustive and unpruned codeBTFs DIFFER (pruning must be exact)"
fi
