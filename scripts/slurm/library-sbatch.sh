#!/usr/bin/env bash
# A material library on Slurm without Python or Snakemake (docs/scale-out.md): plain sbatch jobs,
# one array over the materials compressed whole, and per sharded material a seed job, an array of
# shards (--dependency=afterok on the seed) and a merge (afterok on the shards). Waits for all.
#   library-sbatch.sh MATERIALS.tsv OUT [SBATCH_OPTION...]
# MATERIALS.tsv: one material a line, tab-separated: NAME  RAW_FOLDER  LAYOUT  SHARDS (0: whole).
# Outputs as scripts/library.sh names them (OUT/NAME.codeBTF, NAME.compare.json, reports/, logs/);
# Slurm's own job logs in OUT/slurm/. Exit status 1 when a material's codeBTF is missing.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
[ $# -ge 2 ] || { sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
list=$(realpath "$1")
out=$(realpath -m "$2")
shift 2
bin=${BTFCUT_BUILD_DIR:-$root/build}/bin
data=$root/data
step=$root/scripts/slurm/library-step.sh
mkdir -p "$out/slurm"
common=(--parsable --chdir "$out" --output "$out/slurm/%x-%A_%a.out" "$@")

whole=() names=() jobs=()
n=0
while IFS=$'\t' read -r name input layout shards; do
  n=$((n + 1))
  [ -n "$name" ] || continue
  [ -d "$input" ] || { echo "library-sbatch: $list line $n: '$input' is not a folder" >&2; exit 2; }
  names+=("$name")
  if [ "${shards:-0}" -gt 0 ]; then
    seed=$(sbatch "${common[@]}" --job-name "$name-seed" "$step" seed "$list" "$out" "$bin" "$data" "$n")
    array=$(sbatch "${common[@]}" --job-name "$name-shard" --array "0-$((shards - 1))" --dependency "afterok:$seed" \
      "$step" shard "$list" "$out" "$bin" "$data" "$n")
    merge=$(sbatch "${common[@]}" --job-name "$name-merge" --dependency "afterok:$array" "$step" merge "$list" "$out" "$bin" "$data" "$n")
    jobs+=("$seed" "$array" "$merge")
    echo "library-sbatch: $name: seed $seed, shards $array (0-$((shards - 1))), merge $merge"
  else
    whole+=("$((n - 1))")
  fi
done < "$list"
if [ ${#whole[@]} -gt 0 ]; then
  indices=$(IFS=,; echo "${whole[*]}")
  array=$(sbatch "${common[@]}" --job-name library --array "$indices" "$step" whole "$list" "$out" "$bin" "$data")
  jobs+=("$array")
  echo "library-sbatch: whole materials: array $array ($indices)"
fi
# One job after all others (whatever their end) that sbatch --wait blocks on.
deps=$(IFS=:; echo "${jobs[*]}")
sbatch "${common[@]}" --job-name library-done --dependency "afterany:$deps" --wait --wrap "true" > /dev/null || true
missing=0
for name in "${names[@]}"; do
  if [ -s "$out/$name.codeBTF" ] && [ -s "$out/$name.compare.json" ]; then echo "library-sbatch: $name done"
  else echo "library-sbatch: $name NOT done (logs: $out/logs/$name.*, $out/slurm/)" >&2; missing=1; fi
done
exit $missing
