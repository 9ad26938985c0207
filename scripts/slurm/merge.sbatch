#!/usr/bin/env bash
# The merge of a sweep's shards (RAILVBI_OUT/shard-*) into RAILVBI_OUT/all: results.csv,
# results.md and plots as one unsharded run writes them; a case no shard finished is listed as
# not run (exit 1). Submitted by scripts/slurm/submit.sh after the shards (afterany).
#SBATCH --job-name=railvbi-merge
set -euo pipefail
: "${RAILVBI_BIN:?}" "${RAILVBI_OUT:?}"
exec "$RAILVBI_BIN" experiment --merge "$RAILVBI_OUT"/shard-* --out "$RAILVBI_OUT/all"
