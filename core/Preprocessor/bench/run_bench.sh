#!/usr/bin/env bash
# Preprocessor benchmark: a 256x256 UBO2003 set of 6561 JPEGs (written once), converted by the
# real executable with the bundled config; prints images/s, peak memory (VmHWM) and the budget.
# Usage: core/Preprocessor/bench/run_bench.sh [BUILD_DIR] [MEMORY_BUDGET]   (defaults: build-pre, 1GiB)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
build="$(cd "${1:-$root/build-pre}" && pwd)"
budget="${2:-1GiB}"
work="${BTFCUT_TEMP_DIR:-${TMPDIR:-/tmp}/btfcut}/bench-preprocessor"
mkdir -p "$work"

cmake --build "$build" --target preprocessor make_ubo_bench_set >/dev/null
"$build/bin/make_ubo_bench_set" "$work/ubo256"

# The bundled config with only the budget changed, so that the figures are those of the real tool.
sed "s/memoryBudget=\"[^\"]*\"/memoryBudget=\"$budget\"/" "$root/data/configs/preprocess_ubo2003.xml" > "$work/config.xml"
rm -f "$work/out.tempBTF"
/usr/bin/time -v "$build/bin/preprocessor" "$work/config.xml" "$work/ubo256" "$work/out.tempBTF" \
  --report "$work/report.json" --no-log-file --no-progress 2> "$work/stderr.txt" || { cat "$work/stderr.txt"; exit 1; }
grep -v "^\s" "$work/stderr.txt" || true
python3 - "$work/report.json" "$work/stderr.txt" <<'PY'
import json, re, sys
report = json.load(open(sys.argv[1]))
text = open(sys.argv[2]).read()
hwm_kib = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", text).group(1))
wall = re.search(r"Elapsed \(wall clock\) time.*: (\S+)", text).group(1)
budget = report["memory"]["budgetBytes"]
print(f"images:            {report['input']['images']} of {report['input']['width']}x{report['input']['height']}")
print(f"images/s overall:  {report['speed']['imagesPerSecond']:.0f}")
print(f"images/s decoding: {report['speed']['decodeImagesPerSecond']:.0f}")
print(f"phases (s):        {json.dumps(report.get('phases', {}))}")
print(f"reshape:           {'in memory' if report['reshape']['inMemory'] else 'out of core'}, {report['reshape']['bands']} bands")
print(f"peak memory:       {hwm_kib / 1024:.1f} MiB (VmHWM, /usr/bin/time), budget {budget / 2**20:.0f} MiB -> {'within' if hwm_kib * 1024 <= budget else 'OVER'} budget")
print(f"output:            {report['output']['bytes'] / 2**20:.1f} MiB, wall {wall}")
PY
