#!/usr/bin/env bash
# Rotating and mirroring modifiers benchmark (docs/compressor.md, "Modifiers"): one material
# compressed with compress_modifiers.xml and the modifiers switched per run.
#
#   core/Compressor/bench/modifiers_bench.sh BUILD_DIR [MATERIAL=data/materials/default.xml] [OUT_DIR] [VARIANTS]
#
# VARIANTS (default "none rotate mirror both all"): none = hfm10; rotate = P4 rotates; mirror =
# P4, P3, M mirror; both = the bundled pipelines/modifiers.xml; all = both + mirror on P2, I2.
# Prints one table row per run: bytes, ratio, quality, seconds, comparisons, tokens using a
# variant, entries. Not a test: the 16 x 16 default material takes minutes per run on two cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
build=${1:?BUILD_DIR}
material=${2:-$root/data/materials/default.xml}
out=${3:-$(mktemp -d)}
variants=${4:-none rotate mirror both all}
bin=$build/bin
mkdir -p "$out/configs/pipelines"
if [ ! -f "$out/m.onionBTF" ]; then
  "$bin/synthesizer" "$material" "$out/raw" --quiet
  "$bin/preprocessor" "$root/data/configs/preprocess_ubo2003.xml" "$out/raw" "$out/m.tempBTF" --quiet
  "$bin/resampler" "$root/data/configs/resample.xml" "$out/m.tempBTF" "$out/m.onionBTF" --quiet
  rm -rf "$out/raw" "$out/m.tempBTF"
fi
# The variants of the bundled pipeline, next to a copy of the stages so that src= paths resolve.
cp -r "$root/data/configs/stages" "$out/configs/"
p=$root/data/configs/pipelines/modifiers.xml
cp "$p" "$out/configs/pipelines/both.xml"
sed 's/ mirror="true"//g; s/ rotate="true"//' "$p" > "$out/configs/pipelines/none.xml"
sed 's/ mirror="true"//g' "$p" > "$out/configs/pipelines/rotate.xml"
sed 's/ rotate="true"//' "$p" > "$out/configs/pipelines/mirror.xml"
sed -E 's/(<Node id="(P2|I2)" [^/]*)\/>/\1 mirror="true"\/>/' "$p" > "$out/configs/pipelines/all.xml"
echo "| modifiers | codeBTF bytes | ratio | mean SSIM | rel. RMSE | seconds | comparisons (pruned) | tokens using a variant | entries P4 / P3 / M / I2 |"
echo "|---|---|---|---|---|---|---|---|---|"
for v in $variants; do
  sed "s#pipelines/modifiers.xml#pipelines/$v.xml#" "$root/data/configs/compress_modifiers.xml" > "$out/configs/$v.xml"
  "$bin/compressor" "$out/configs/$v.xml" "$out/m.onionBTF" "$out/$v.codeBTF" --report "$out/$v.json" --quiet
  python3 - "$out/$v.json" "$v" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
q = r["quality"]
seconds = sum(s["seconds"] for s in r["stages"])
comparisons = sum(s["comparisons"] for s in r["stages"])
pruned = sum(s["pruned"] for s in r["stages"])
e = r["stages"][-1]["entries"]
used = ", ".join(f"{m['node']} {100 * m['modified'] / max(1, m['tokens']):.0f} %" for m in r["modifiers"]) or "-"
print(f"| {sys.argv[2]} | {r['output']['bytes']:,} | 1:{r['compression_ratio']:.1f} | {q['mean_ssim']:.4f} | "
      f"{q['relative_rmse']:.4f} | {seconds:.0f} | {comparisons / 1e6:.1f} M ({100 * pruned / max(1, comparisons):.0f} %) | "
      f"{used} | {e['P4']} / {e['P3']} / {e['M']} / {e['I2']} |")
PY
done
