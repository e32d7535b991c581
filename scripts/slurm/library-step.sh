#!/usr/bin/env bash
# One Slurm job of scripts/slurm/library-sbatch.sh: a step of one material of MATERIALS.tsv, with the
# files, reports and logs named as workflows/Snakefile names them (so the outputs are comparable).
#   library-step.sh STEP MATERIALS.tsv OUT BIN DATA [MATERIAL_LINE]
# STEP: whole (preprocess, resample, compress, compare, preview), seed (preprocess, resample,
# --seed-only), shard (share SLURM_ARRAY_TASK_ID), merge (merge, compare, preview).
# The material is line MATERIAL_LINE of MATERIALS.tsv, or line SLURM_ARRAY_TASK_ID + 1 for `whole`.
set -euo pipefail
step=$1 list=$2 out=$3 bin=$4 data=$5
line=${6:-$(( ${SLURM_ARRAY_TASK_ID:?an array job or a line number} + 1 ))}
IFS=$'\t' read -r name input layout shards < <(sed -n "${line}p" "$list")
[ -n "${name:-}" ] || { echo "library-step: $list has no line $line" >&2; exit 1; }
case "$layout" in
  ubo2003) prep=preprocess_ubo2003.xml ;;
  utia) prep=preprocess_utia.xml ;;
  atrium) prep=preprocess_atrium_hdr.xml ;;
  *) echo "library-step: $list line $line: layout '$layout' (expected ubo2003, utia or atrium)" >&2; exit 1 ;;
esac
mkdir -p "$out/reports" "$out/logs" "$out/shards"
opts="--no-progress"
run() {  # TOOL_STEP_NAME COMMAND...: each tool's report and log as the workflow writes them
  local what=$1
  shift
  "$@" --report "$out/reports/$name.$what.json" --log-file "$out/logs/$name.$what.log" $opts
}
chain() {
  run preprocess "$bin/preprocessor" "$data/configs/$prep" "$input" "$out/$name.tempBTF"
  run resample "$bin/resampler" "$data/configs/resample.xml" "$out/$name.tempBTF" "$out/$name.onionBTF"
}
finish() {
  "$bin/previewer" "$data/configs/compare.xml" "$out/$name.tempBTF" "$out/$name.codeBTF" "$out/$name.compare" \
    --report "$out/$name.compare.json" --log-file "$out/logs/$name.compare.log" $opts
  run preview "$bin/previewer" "$data/configs/previewer_codebtf.xml" "$out/$name.codeBTF" "$out/$name.preview"
}
config=$data/configs/compress.xml
case "$step" in
  whole)
    chain
    run compress "$bin/compressor" "$config" "$out/$name.onionBTF" "$out/$name.codeBTF"
    finish ;;
  seed)
    chain
    run seed "$bin/compressor" "$config" "$out/$name.onionBTF" "$out/shards/$name.seed.stateBTF" --seed-only ;;
  shard)
    i=${SLURM_ARRAY_TASK_ID:?shard jobs are array jobs}
    run "shard$i" "$bin/compressor" "$config" "$out/$name.onionBTF" "$out/shards/$name.shard$i.stateBTF" \
      --shard "$i/$shards" --seed "$out/shards/$name.seed.stateBTF" ;;
  merge)
    parts=()
    for ((i = 0; i < shards; ++i)); do parts+=("$out/shards/$name.shard$i.stateBTF"); done
    run merge "$bin/compressor" merge "$config" "${parts[@]}" "$out/$name.codeBTF" --input "$out/$name.onionBTF"
    finish ;;
  *) echo "library-step: unknown step '$step'" >&2; exit 2 ;;
esac
