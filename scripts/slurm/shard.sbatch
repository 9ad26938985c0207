#!/usr/bin/env bash
# One shard of a railvbi sweep: array task i of RAILVBI_SHARDS runs every RAILVBI_SHARDS-th case
# from the i-th into RAILVBI_OUT/shard-i, on the task's CPUs. A rerun of the task (a resubmitted
# shard) keeps the cases the folder already holds. Submitted by scripts/slurm/submit.sh, which
# sets the environment (RAILVBI_BIN, RAILVBI_SWEEP, RAILVBI_OUT, RAILVBI_SHARDS).
#SBATCH --job-name=railvbi-shard
set -euo pipefail
: "${RAILVBI_BIN:?}" "${RAILVBI_SWEEP:?}" "${RAILVBI_OUT:?}" "${RAILVBI_SHARDS:?}"
: "${SLURM_ARRAY_TASK_ID:?submit this script as a job array (scripts/slurm/submit.sh)}"
# The shard count is the sweep's, not the array's: a resubmitted shard is an array of one.
exec "$RAILVBI_BIN" experiment --config "$RAILVBI_SWEEP" \
  --out "$RAILVBI_OUT/shard-$SLURM_ARRAY_TASK_ID" \
  --shard "$SLURM_ARRAY_TASK_ID/$RAILVBI_SHARDS" --jobs "${SLURM_CPUS_PER_TASK:-1}"
