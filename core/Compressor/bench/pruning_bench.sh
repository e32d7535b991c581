#!/usr/bin/env bash
# Candidate-pruning benchmark (docs/compressor.md, "Candidate pruning"): a SIZE x SIZE version of
# the bundled default material, compressed with the default config with and without pruning.
#
#   core/Compressor/bench/pruning_bench.sh BUILD_DIR [SIZE=64] [OUT_DIR] [CONFIG=data/configs/compress.xml]
#
# Prints texels/s, ratio, mean SSIM, relative RMSE and the pruned share of comparisons per run.
# Not a test: a 64 x 64 run takes many minutes on two cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
build=${1:?BUILD_DIR}
size=${2:-64}
out=${3:-$(mktemp -d)}
config=${4:-$root/data/configs/compress.xml}
bin=$build/bin
mkdir -p "$out"
if [ ! -f "$out/m.onionBTF" ]; then
  sed -E "s/width=\"[0-9]+\" height=\"[0-9]+\"/width=\"$size\" height=\"$size\"/" "$root/data/materials/default.xml" > "$out/material.xml"
  "$bin/synthesizer" "$out/material.xml" "$out/raw" --quiet
  "$bin/preprocessor" "$root/data/configs/preprocess_ubo2003.xml" "$out/raw" "$out/m.tempBTF" --quiet
  "$bin/resampler" "$root/data/configs/resample.xml" "$out/m.tempBTF" "$out/m.onionBTF" --quiet
  rm -rf "$out/raw" "$out/m.tempBTF"
fi
# The variant without pruning: the same config with prune="false" on every compare unit, its
# pipeline and stages copied next to it so that relative src= paths resolve.
cfgdir=$(dirname "$config")
mkdir -p "$out/configs"
cp -r "$cfgdir/pipelines" "$cfgdir/stages" "$out/configs/"
cp "$config" "$out/configs/on.xml"
cp "$config" "$out/configs/off.xml"
pipeline=$(sed -n 's/.*<Pipeline src="\([^"]*\)".*/\1/p' "$config")
sed -e 's/ prune="[a-z]*"//' -e 's/<CompareUnit \([^/]*\)\/>/<CompareUnit \1 prune="false"\/>/' "$cfgdir/$pipeline" > "$out/configs/pipelines/off.xml"
sed -i "s#<Pipeline src=\"$pipeline\"/>#<Pipeline src=\"pipelines/off.xml\"/>#" "$out/configs/off.xml"
echo "| size | pruning | seconds | texels/s | comparisons | pruned | ratio | mean SSIM | rel. RMSE |"
echo "|---|---|---|---|---|---|---|---|---|"
for mode in on off; do
  "$bin/compressor" "$out/configs/$mode.xml" "$out/m.onionBTF" "$out/$mode.codeBTF" --report "$out/$mode.json" --quiet
  python3 - "$out/$mode.json" "$size" "$mode" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
texels = sum(s["texels"] for s in r["stages"])
seconds = sum(s["seconds"] for s in r["stages"])
comparisons = sum(s["comparisons"] for s in r["stages"])
pruned = sum(s.get("pruned", 0) for s in r["stages"])
q = r["quality"]
print(f"| {sys.argv[2]}x{sys.argv[2]} | {sys.argv[3]} | {seconds:.0f} | {texels / seconds:.2f} | {comparisons / 1e6:.1f} M | "
      f"{100 * pruned / max(comparisons, 1):.0f} % | 1:{r['compression_ratio']:.0f} | {q['mean_ssim']:.3f} | {q['relative_rmse']:.3f} |")
PY
done
cmp -s "$out/on.codeBTF" "$out/off.codeBTF" && echo "codeBTF identical with and without pruning" || echo "codeBTF DIFFERS"
