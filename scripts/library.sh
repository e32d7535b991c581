#!/usr/bin/env bash
# Runs a material library (a YAML list of {name, input, layout}) through workflows/Snakefile:
# every material's tempBTF, onionBTF, codeBTF, compare figures and preview, and OUT/library.csv/.md.
# Sets up its own Snakemake venv (pinned, workflows/requirements.txt) on first use. See docs/scale-out.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

usage() {
  cat <<USAGE
usage: bash scripts/library.sh LIBRARY.yaml OUT [--cores N | --slurm [PROFILE]] [-- SNAKEMAKE_ARGS...]

  LIBRARY.yaml   materials: [{name, input (raw folder), layout (ubo2003|utia|atrium),
                 optional shards: N, preprocess/resample/compress: CONFIG.xml}], optional keep: [codeBTF, ...]
  OUT            output folder (NAME.tempBTF/.onionBTF/.codeBTF, NAME.compare.json, NAME.preview.png,
                 library.csv, library.md; reports/ and logs/ per step)
  --cores N      run on this machine with N cores (default: all)
  --slurm [P]    submit every step as a Slurm job through snakemake-executor-plugin-slurm, with the
                 Snakemake profile folder P (default: workflows/profiles/slurm)
  -- ARGS        passed to snakemake as they are (e.g. -- --dry-run)

Environment: BTFCUT_BUILD_DIR (default build/: the tools are BTFCUT_BUILD_DIR/bin/*),
BTFCUT_SNAKEMAKE_VENV (default BTFCUT_BUILD_DIR/snakemake-venv).
A failed material does not stop the others (its row says 'not done'); the exit status is then 1.
A re-run redoes only what is missing or older than its inputs (configs and tools included).
USAGE
}

[ $# -ge 1 ] && { [ "$1" = "-h" ] || [ "$1" = "--help" ]; } && { usage; exit 0; }
[ $# -ge 2 ] || { usage >&2; exit 2; }
library=$(realpath "$1")
out=$(realpath -m "$2")
shift 2
cores=$(nproc)
mode=local
profile=$root/workflows/profiles/slurm
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --cores) [ $# -ge 2 ] || { echo "library.sh: --cores needs a number" >&2; exit 2; }; cores=$2; shift 2 ;;
    --slurm)
      mode=slurm; shift
      if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then profile=$(realpath "$1"); shift; fi ;;
    --) shift; extra=("$@"); break ;;
    *) echo "library.sh: unknown option '$1'" >&2; usage >&2; exit 2 ;;
  esac
done
[ -f "$library" ] || { echo "library.sh: $library: no such file (the library description)" >&2; exit 2; }
build=${BTFCUT_BUILD_DIR:-$root/build}
bin=$build/bin
for t in preprocessor resampler compressor previewer; do
  [ -x "$bin/$t" ] || { echo "library.sh: $bin/$t is missing: build first (bash scripts/build.sh)" >&2; exit 1; }
done

venv=${BTFCUT_SNAKEMAKE_VENV:-$build/snakemake-venv}
bash "$root/workflows/setup_venv.sh" "$venv"

mkdir -p "$out"
args=(--snakefile "$root/workflows/Snakefile" --directory "$out" --configfile "$library"
      --config "library=$library" "out=$out" "bin=$bin" "data=$root/data"
      --keep-going --rerun-incomplete --printshellcmds)
if [ "$mode" = slurm ]; then
  args+=(--workflow-profile "$profile")
else
  args+=(--cores "$cores")
fi
echo "library.sh: $library -> $out ($mode)"
status=0
"$venv/bin/snakemake" "${args[@]}" "${extra[@]}" || status=$?
if [ "$status" -ne 0 ]; then
  # Some material failed: the table still lists every material, the failed ones as 'not done'.
  "$venv/bin/python" "$root/workflows/library.py" "$library" "$out" "$root/data" || true
  echo "library.sh: snakemake failed (status $status); logs in $out/logs" >&2
  exit 1
fi
echo "library.sh: done: $out/library.md"
