#!/usr/bin/env bash
# Several materials in one set of codebooks (docs/compressor.md, "Several materials in one
# codeBTF"): SIZE x SIZE versions of bundled materials, compressed separately with the default
# config and together with a batch config built from it (same pipeline and stages).
#
#   core/Compressor/bench/material_set_bench.sh BUILD_DIR [SIZE=12] [OUT_DIR] [MATERIALS="default diffuse specular_shadowed"]
#
# A material is a data/materials/NAME.xml, or NAME:SEED for that material with another seed (the
# same kind of surface, another texture; named NAME-sSEED).
# Prints bytes, ratio, mean SSIM per material and seconds of each run. Not a test (minutes).
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
build=${1:?BUILD_DIR}
size=${2:-12}
out=${3:-$(mktemp -d)}
materials=${4:-default diffuse specular_shadowed}
bin=$build/bin
cfg=$root/data/configs
mkdir -p "$out"
names=""
for item in $materials; do
  base=${item%%:*}
  m=$base
  seed=""
  if [ "$item" != "$base" ]; then seed=${item#*:}; m=$base-s$seed; fi
  names="$names $m"
  if [ ! -f "$out/$m.onionBTF" ]; then
    sed -E "s/width=\"[0-9]+\" height=\"[0-9]+\"/width=\"$size\" height=\"$size\"/" "$root/data/materials/$base.xml" > "$out/$m.xml"
    if [ -n "$seed" ]; then sed -i -E "s/seed=\"[0-9]+\"/seed=\"$seed\"/; s/name=\"$base\"/name=\"$m\"/" "$out/$m.xml"; fi
    "$bin/synthesizer" "$out/$m.xml" "$out/$m-raw" --quiet
    "$bin/preprocessor" "$cfg/preprocess_ubo2003.xml" "$out/$m-raw" "$out/$m.tempBTF" --quiet
    "$bin/resampler" "$cfg/resample.xml" "$out/$m.tempBTF" "$out/$m.onionBTF" --quiet
    rm -rf "$out/$m-raw" "$out/$m.tempBTF"
  fi
done
materials=$names
# The batch config: compress.xml with <Materials> instead of <OnionBTF>, beside the bundled
# pipelines and stages so that their relative src= paths resolve.
list=""
for m in $materials; do list="$list<Material name=\"$m\" file=\"$out/$m.onionBTF\"/>"; done
sed -e "s#<OnionBTF><Source>BTFCUT_ARG1</Source></OnionBTF>#<Materials>$list</Materials>#" \
    -e "s#BTFCUT_ARG2#BTFCUT_ARG1#" "$cfg/compress.xml" > "$cfg/.material_set_bench.$$.xml"
trap 'rm -f "$cfg/.material_set_bench.$$.xml"' EXIT
run() {  # run NAME ARGS...: the compressor with --report NAME.json, wall seconds into NAME.seconds
  local name=$1; shift
  local start end
  start=$(date +%s.%N)
  "$bin/compressor" "$@" --report "$out/$name.json" --quiet --no-progress
  end=$(date +%s.%N)
  python3 -c "print($end - $start)" > "$out/$name.seconds"
}
for m in $materials; do run "alone-$m" "$cfg/compress.xml" "$out/$m.onionBTF" "$out/alone-$m.codeBTF"; done
run together "$cfg/.material_set_bench.$$.xml" "$out/together.codeBTF"
python3 - "$out" $materials <<'PY'
import json, sys
out, names = sys.argv[1], sys.argv[2:]
def load(n): return json.load(open(f"{out}/{n}.json")), float(open(f"{out}/{n}.seconds").read())
print("| run | codeBTF bytes | raw bytes | ratio | mean SSIM per material | shared entries | seconds |")
print("|---|---|---|---|---|---|---|")
tb = tr = ts = te = 0
for n in names:
    r, s = load("alone-" + n)
    shared = sum(c["entries"] for c in r["codebooks"] if c["type"] != "Materials")
    tb += r["output"]["bytes"]; tr += r["raw"]["bytes"]; ts += s; te += shared
    print(f"| {n} alone | {r['output']['bytes']} | {r['raw']['bytes']} | 1:{r['compression_ratio']:.1f} | "
          f"{r['quality']['mean_ssim']:.4f} | {shared} | {s:.1f} |")
print(f"| **separately, sum** | **{tb}** | {tr} | **1:{tr / tb:.1f}** | | {te} | {ts:.1f} |")
r, s = load("together")
shared = sum(c["entries"] for c in r["codebooks"] if c["type"] != "Materials")
ssim = ", ".join(f"{m['name']} {m['quality']['mean_ssim']:.4f}" for m in r["materials"])
print(f"| **together (one codeBTF)** | **{r['output']['bytes']}** | {r['raw']['bytes']} | **1:{r['compression_ratio']:.1f}** | "
      f"{ssim} | {shared} | {s:.1f} |")
PY
