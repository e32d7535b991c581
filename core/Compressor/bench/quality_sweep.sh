#!/usr/bin/env bash
# Quality sweep of the Compressor (docs/compressor.md, "Choosing the compare unit and thresholds"):
# threshold x compare unit x window on one onionBTF -> ratio, mean SSIM, relative RMSE, time.
#
#   core/Compressor/bench/quality_sweep.sh BUILD_DIR IN.onionBTF [OUT_DIR] [CASES...]
#
# A case is UNIT:THRESHOLD:WINDOW:SIGMA with UNIT window or block (block ignores the window), e.g.
# window:0.97:11:1.5. Without cases, the table of docs/compressor.md is run. Each case derives a
# pipeline from data/configs/pipelines/hfm10.xml (every compare node at THRESHOLD, the units
# swapped) with the default stages, and prints one Markdown row from the --report.
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
build=${1:?BUILD_DIR}
input=${2:?IN.onionBTF}
out=${3:-$(mktemp -d)}
shift $(( $# < 3 ? $# : 3 ))
cases=("$@")
if [ ${#cases[@]} -eq 0 ]; then
  cases=(window:0.97:11:1.5 window:0.99:11:1.5 window:0.999:11:1.5
         window:0.97:11:0.5 window:0.99:11:0.5 window:0.97:1:1 window:0.99:1:1
         block:0.9:1:1 block:0.95:1:1 block:0.97:1:1 block:0.99:1:1)
fi
limit=${BTFCUT_SWEEP_TIMEOUT:-900}
mkdir -p "$out/configs/pipelines" "$out/configs/stages"
cp "$root/data/configs/stages/default.xml" "$out/configs/stages/"
echo "| unit | threshold | window | codeBTF bytes | ratio | mean SSIM | rel. RMSE | seconds |"
echo "|---|---|---|---|---|---|---|---|"
for c in "${cases[@]}"; do
  IFS=: read -r unit threshold size sigma <<<"$c"
  name="${unit}_${threshold}_${size}_${sigma}"
  pipeline="$out/configs/pipelines/$name.xml"
  # Every unit first to its window type, then (block) all to the block type: the node wiring of
  # hfm10.xml stays, only the metric changes.
  sed -e "s/threshold=\"[0-9.]*\"/threshold=\"$threshold\"/" -e 's/type="BlockSSIM/type="SSIM/' \
    "$root/data/configs/pipelines/hfm10.xml" > "$pipeline"
  if [ "$unit" = block ]; then
    sed -i -e 's/type="SSIM/type="BlockSSIM/' "$pipeline"
    size=1 sigma=1
  fi
  cat > "$out/configs/$name.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<BTFCut version="1.0">
  <Compressor>
    <OnionBTF><Source>BTFCUT_ARG1</Source></OnionBTF>
    <OpenCL/>
    <Compute backend="opencl" minWork="262144"/>
    <Pipeline src="pipelines/$name.xml"/>
    <Stages src="stages/default.xml"/>
    <WindowManager><Window size="$size" sigma="$sigma"/></WindowManager>
    <CodeBTF><Target>BTFCUT_ARG2</Target><Options optimizeCodebooks="true" floatBits="8" hdrLuminanceBits="16"/></CodeBTF>
  </Compressor>
</BTFCut>
XML
  window="$size×$size σ $sigma"
  [ "$unit" = block ] && window="—"
  start=$(date +%s.%N)
  if timeout "$limit" "$build/bin/compressor" "$out/configs/$name.xml" "$input" "$out/$name.codeBTF" \
      --report "$out/$name.json" --quiet >"$out/$name.log" 2>&1; then
    python3 - "$out/$name.json" "$unit" "$threshold" "$window" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
q = r.get("quality", {})
print(f"| {sys.argv[2]} | {sys.argv[3]} | {sys.argv[4]} | {r['output']['bytes']:,} | 1:{r['compression_ratio']:.0f} | "
      f"{q.get('mean_ssim', float('nan')):.3f} | {q.get('relative_rmse', float('nan')):.3f} | {r['wall_seconds']:.0f} |")
PY
  else
    echo "| $unit | $threshold | $window | — | — | — | — | > $limit (stopped) |"
  fi
done
