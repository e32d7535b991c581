#!/usr/bin/env bash
# A real one-node Slurm (scripts/slurm/cluster.sh): a library of four 8x8 materials, one of them in
# 3 shards, through scripts/library.sh --slurm and through plain sbatch --array/--dependency
# (scripts/slurm/library-sbatch.sh); every codeBTF must equal the local run's bytes. The cluster is
# stopped by its PIDs whatever happens; a second cluster (ports 6817/6818 in use) is refused.
#   library_slurm_test.sh ROOT BUILD VENV
set -euo pipefail
root=$1 build=$2 venv=$3
. "$root/tests/workflows/small_library.sh"
start_test library_slurm
cluster=$work/cluster
trap 'bash "$root/scripts/slurm/cluster.sh" stop "$cluster"' EXIT
bash "$root/scripts/slurm/cluster.sh" start "$cluster"
export SLURM_CONF=$cluster/slurm.conf
if bash "$root/scripts/slurm/cluster.sh" start "$work/second" 2> "$work/second.err"; then
  bash "$root/scripts/slurm/cluster.sh" stop "$work/second"
  fail "a second cluster started beside the first"
fi
grep -q "6817 is in use" "$work/second.err" || fail "the refusal does not name the port: $(cat "$work/second.err")"

names=(weave diffuse lacquer stone)
materials=(default.xml diffuse.xml lacquer_glossy.xml stone_rough.xml)
layouts=(ubo2003 ubo2003 utia ubo2003)
shards=(0 0 0 3)
echo "materials:" > "$work/library.yaml"
: > "$work/library.tsv"
for i in "${!names[@]}"; do
  make_raw "$bin" "$data" "${materials[$i]}" 8 "$work/raw/${names[$i]}"
  echo "  - {name: ${names[$i]}, input: raw/${names[$i]}, layout: ${layouts[$i]}, shards: ${shards[$i]}}" >> "$work/library.yaml"
  printf '%s\t%s\t%s\t%s\n' "${names[$i]}" "$work/raw/${names[$i]}" "${layouts[$i]}" "${shards[$i]}" >> "$work/library.tsv"
done
bash "$root/scripts/library.sh" "$work/library.yaml" "$work/local" --cores 2 > "$work/local.log" 2>&1 ||
  { tail -30 "$work/local.log"; fail "the local run"; }

# The bundled profile, with a short poll for this small cluster.
cp -r "$root/workflows/profiles/slurm" "$work/profile"
echo "seconds-between-status-checks: 5" >> "$work/profile/config.yaml"
start=$(date +%s)
bash "$root/scripts/library.sh" "$work/library.yaml" "$work/snakemake" --slurm "$work/profile" > "$work/snakemake.log" 2>&1 ||
  { tail -40 "$work/snakemake.log"; fail "library.sh --slurm"; }
echo "ok: library.sh --slurm in $(( $(date +%s) - start )) s"
start=$(date +%s)
bash "$root/scripts/slurm/library-sbatch.sh" "$work/library.tsv" "$work/sbatch" > "$work/sbatch.log" 2>&1 ||
  { cat "$work/sbatch.log"; tail -20 "$work"/sbatch/slurm/*.out; fail "library-sbatch.sh"; }
echo "ok: sbatch --array/--dependency in $(( $(date +%s) - start )) s"
for name in "${names[@]}"; do
  same_bytes "$work/snakemake/$name.codeBTF" "$work/local/$name.codeBTF"
  same_bytes "$work/sbatch/$name.codeBTF" "$work/local/$name.codeBTF"
done
grep -q "^stone,ok,3," "$work/snakemake/library.csv" || fail "the sharded row: $(cat "$work/snakemake/library.csv")"
echo "1 passed, 0 failed"
