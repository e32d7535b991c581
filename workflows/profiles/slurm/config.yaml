# Snakemake profile of `scripts/library.sh --slurm` (docs/scale-out.md): every step one Slurm job.
# Copy this folder, set your site's account/partition, and pass it: library.sh LIB OUT --slurm DIR.
executor: slurm
jobs: 64
latency-wait: 30
# Without slurmdbd, sacct fails and the executor would wait forever; squeue works everywhere
# (keep the cluster's MinJobAge above the executor's 180 s polling gap so finished jobs stay listed).
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 5
# Sites with accounting set slurm_account (and slurm_partition) below instead.
slurm-no-account: true
default-resources:
  runtime: 240
  mem_mb: 4096
  cpus_per_task: 1
