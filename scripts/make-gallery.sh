#!/usr/bin/env bash
# Regenerates docs/gallery/ (README "Gallery", thesis Appendix B): the bundled default material through
# the whole chain, then original / compressed / difference (x4) and an environment-lit sphere, as small PNGs.
# Usage: scripts/make-gallery.sh   (BTFCUT_BUILD_DIR: build folder, default build; BTFCUT_OUT_DIR: scratch)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BTFCUT_BUILD_DIR:-$root/build}
out=${BTFCUT_OUT_DIR:-$root/out/gallery}
bin=$build/bin
gallery=$root/docs/gallery
for tool in synthesizer preprocessor resampler compressor previewer; do
  [[ -x "$bin/$tool" ]] || { echo "make-gallery: $bin/$tool is missing (build first, or set BTFCUT_BUILD_DIR)" >&2; exit 1; }
done
export BTFCUT_TEMP_DIR=${BTFCUT_TEMP_DIR:-$out/temp}
rm -rf "$out/default-ubo2003"
mkdir -p "$out" "$gallery"
step() { echo "== $1"; }
timed() { local start=$SECONDS; "$@"; echo "   ($((SECONDS - start)) s)"; }
step "synthesize, preprocess, resample, compress the default material (data/materials/default.xml)"
timed "$bin/synthesizer" "$root/data/materials/default.xml" "$out/default-ubo2003" --quiet
timed "$bin/preprocessor" "$root/data/configs/preprocess_ubo2003.xml" "$out/default-ubo2003" "$out/default.tempBTF" --quiet
timed "$bin/resampler" "$root/data/configs/resample.xml" "$out/default.tempBTF" "$out/default.onionBTF" --quiet
timed "$bin/compressor" "$root/data/configs/compress.xml" "$out/default.onionBTF" "$out/default.codeBTF" \
  --report "$out/compress.json" --quiet
step "compare the measured data (tempBTF) with the codeBTF on the standard scene"
timed "$bin/previewer" "$root/data/configs/compare.xml" "$out/default.tempBTF" "$out/default.codeBTF" "$out/compare" \
  --report "$out/compare.json"
step "environment-lit sphere from the codeBTF"
timed "$bin/previewer" "$root/data/configs/previewer_codebtf.xml" "$out/default.codeBTF" "$out/environment" \
  --report "$out/environment.json" --quiet
cp "$out/compare/original.png" "$out/compare/compressed.png" "$out/compare/difference.png" "$gallery/"
cp "$out/environment.png" "$gallery/environment.png"
# The figures the README quotes, from the reports (no hand-copied numbers).
python3 - "$out" "$gallery/figures.json" <<'PY'
import json, sys
out, target = sys.argv[1], sys.argv[2]
cmp = json.load(open(f"{out}/compare.json"))
comp = json.load(open(f"{out}/compress.json"))
env = json.load(open(f"{out}/environment.json"))
figures = {
    "material": "data/materials/default.xml (16 x 16 texels, 81 x 81 directions)",
    "compressionRatio": comp.get("compression_ratio"),
    "mssim": cmp["compare"]["mssim"],
    "psnr": cmp["compare"]["psnr"],
    "interpolation": cmp["compare"]["interpolation"],
    "originalSeconds": cmp["render"]["original"]["seconds"],
    "compressedSeconds": cmp["render"]["compressed"]["seconds"],
    "evaluations": cmp["render"]["compressed"]["evaluations"],
    "evaluatorEvaluationsPerSecond": cmp["evaluator"]["evaluationsPerSecond"],
    "environmentEvaluatorEvaluationsPerSecond": env["evaluator"]["evaluationsPerSecond"],
    "backend": cmp["compare"]["backend"],
}
json.dump(figures, open(target, "w"), indent=2)
print(json.dumps(figures, indent=2))
PY
ls -l "$gallery"
for f in "$gallery"/*.png; do
  size=$(stat -c %s "$f")
  (( size <= 120000 )) || echo "make-gallery: warning: $f is $size bytes (meant to stay near 100 KB)" >&2
done
