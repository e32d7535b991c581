#!/usr/bin/env bash
# Resampler throughput benchmark (not a test): a 256x256 RGB material at the default discretization
# (13,552 values per channel per texel), per bundled config: MB/s of onionBTF written, texels/s, peak memory.
# Usage: core/Resampler/bench/run_benchmark.sh [BUILD_DIR [WORK_DIR]]   (WORK_DIR needs ~12 GB free)
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
build=${1:-$root/build}
work=${2:-${TMPDIR:-/tmp}/btfcut-resampler-bench}
mkdir -p "$work"
export POCL_CACHE_DIR=${POCL_CACHE_DIR:-$build/pocl-cache}
input=$work/bench256.tempBTF
[[ -f $input ]] || "$build/bin/resampler_bench_input" "$input" 256 256
small=$work/bench16.tempBTF
[[ -f $small ]] || "$build/bin/resampler_bench_input" "$small" 16 16

# The per-texel variants (the thesis' scheme) solve 13,552 systems per texel: run on 16x16 texels,
# next to the precomputed configs on the same input.
sed 's/weights="precomputed"/weights="per-texel"/' "$root/data/configs/resample.xml" > "$work/resample_per_texel.xml"
sed 's/weights="precomputed"/weights="per-texel"/' "$root/data/configs/resample_rbf_cl.xml" > "$work/resample_rbf_cl_per_texel.xml"

printf '| input | config | weights | MB/s written | texels/s | peak memory MiB | prepare s | resample s |\n|---|---|---|---|---|---|---|---|\n'
run() {  # run INPUT CONFIG LABEL
  local out=$work/out.onionBTF report=$work/report.json
  "$build/bin/resampler" "$2" "$1" "$out" --report "$report" --no-progress --no-log-file --quiet
  python3 - "$report" "$(basename "$1")" "$(basename "$2")" "$3" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(f"| {sys.argv[2]} | {sys.argv[3]} | {sys.argv[4]} | {r['throughput']['mbPerSecond']:.0f} | "
      f"{r['throughput']['texelsPerSecond']:.0f} | {r['memory']['peakRssBytes'] / 2**20:.0f} | "
      f"{r['phases'].get('prepare', 0):.2f} | {r['phases']['resample']:.2f} |")
PY
  rm -f "$out"
}
for config in resample_nn.xml resample.xml resample_rbf_cl.xml; do
  run "$input" "$root/data/configs/$config" precomputed
done
run "$small" "$root/data/configs/resample.xml" precomputed
run "$small" "$work/resample_per_texel.xml" per-texel
run "$small" "$root/data/configs/resample_rbf_cl.xml" precomputed
run "$small" "$work/resample_rbf_cl_per_texel.xml" per-texel
