#!/usr/bin/env bash
# The main job: installs, builds, and runs the whole chain that exists today on the bundled default
# material (synthesize -> preprocess -> resample -> compress -> preview -> inspect), then prints where every
# output went.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BTFCUT_BUILD_DIR:-$root/build}
out=${BTFCUT_OUT_DIR:-$root/out/default}
bin=$build/bin
bash "$root/scripts/install-deps.sh"
bash "$root/scripts/build.sh"

export BTFCUT_TEMP_DIR=${BTFCUT_TEMP_DIR:-$out/temp}
rm -rf "$out/default-ubo2003"
mkdir -p "$out"
echo "== synthesize the default material (data/materials/default.xml)"
"$bin/synthesizer" "$root/data/materials/default.xml" "$out/default-ubo2003" --report "$out/synthesize.json"
echo "== preprocess (UBO2003 layout) into a tempBTF"
"$bin/preprocessor" "$root/data/configs/preprocess_ubo2003.xml" "$out/default-ubo2003" "$out/default.tempBTF" \
  --report "$out/preprocess.json"
echo "== resample to Onion-Slices (RBF, k = 8)"
"$bin/resampler" "$root/data/configs/resample.xml" "$out/default.tempBTF" "$out/default.onionBTF" \
  --report "$out/resample.json"
echo "== compress (MLVQ, data/configs/compress.xml)"
"$bin/compressor" "$root/data/configs/compress.xml" "$out/default.onionBTF" "$out/default.codeBTF" \
  --report "$out/compress.json"
echo "== compare the measured data with the codeBTF on the standard scene (MSSIM, PSNR; difference x4)"
"$bin/previewer" "$root/data/configs/compare.xml" "$out/default.tempBTF" "$out/default.codeBTF" "$out/compare" --report "$out/compare.json"
echo "== render previews (measured data on a plane, resampled data on a sphere under a sky)"
"$bin/previewer" "$root/data/configs/previewer_plane.xml" "$out/default.tempBTF" "$out/preview_plane" \
  --report "$out/preview_plane.json"
"$bin/previewer" "$root/data/configs/previewer_sphere_env.xml" "$out/default.onionBTF" "$out/preview_sphere" \
  --report "$out/preview_sphere.json"
echo "== inspect"
for f in default.tempBTF default.onionBTF default.codeBTF; do
  "$bin/btfinfo" "$out/$f" --verify > "$out/$f.txt"
done
cat "$out/default.codeBTF.txt"
"$bin/btfinfo" "$out/default.tempBTF" --texel 0 0 --out "$out/texel_0_0.tempBTF.csv"
"$bin/btfinfo" "$out/default.onionBTF" --texel 0 0 --out "$out/texel_0_0.onionBTF.csv"

cat <<DONE

Outputs of the main job:
  raw data set (UBO2003 layout)  $out/default-ubo2003
  tempBTF (measured samples)     $out/default.tempBTF
  onionBTF (resampled)           $out/default.onionBTF
  codeBTF (compressed)           $out/default.codeBTF
  previews (PNG tone-mapped, EXR linear)  $out/preview_plane.png $out/preview_sphere.png (.exr)
  original vs compressed         $out/compare/original.png compressed.png difference.png (x4) (.exr)
  comparison (MSSIM, PSNR)       $out/compare.json
  headers (btfinfo)              $out/*.txt
  texel (0,0) as CSV             $out/texel_0_0.tempBTF.csv $out/texel_0_0.onionBTF.csv
  reports (JSON)                 $out/synthesize.json $out/preprocess.json $out/resample.json $out/compress.json
  logs                           $BTFCUT_TEMP_DIR/logs/
DONE
