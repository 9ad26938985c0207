#!/usr/bin/env bash
# Submits a railvbi sweep to Slurm: a job array of shards (shard.sbatch, one shard per task) and
# the merge of their results (merge.sbatch) as a job that waits for the whole array (afterany:
# it merges even when a shard failed, listing that shard's cases). Prints the two job ids.
#
# Usage: scripts/slurm/submit.sh --sweep FILE --out DIR --shards N [--cpus-per-task C]
#                                [--tasks LIST] [--bin PATH] [-- SBATCH_OPTION...]
#   --sweep          the sweep file (railvbi experiment --config)           env RAILVBI_SWEEP
#   --out            the output folder: DIR/shard-i per shard, DIR/all merged env RAILVBI_OUT
#   --shards         the number of shards N                                 env RAILVBI_SHARDS
#   --cpus-per-task  CPUs per shard (its --jobs)                  default 1, env RAILVBI_CPUS_PER_TASK
#   --tasks          which shards to submit, an sbatch --array list: a failed or killed shard is
#                    resubmitted alone (its finished cases kept) once the first submission's
#                    jobs have ended (its merge waits for these only) default 1-N, env RAILVBI_TASKS
#   --bin            the railvbi program   default: railvbi on PATH, else this checkout's
#                    build/railvbi                                          env RAILVBI_BIN
#   after --         options for both sbatch calls (--partition, --time, --mem, ...)
# The folders must be on a file system every node sees.
set -euo pipefail
here=$(cd "$(dirname "$0")" > /dev/null && pwd)
# The comment block above, from "Usage:" to its end; exit $1 (0 when asked for it).
usage() {
  local text
  text=$(sed -n '/^# Usage:/,/^[^#]/p' "$0" | sed -e '/^[^#]/d' -e 's/^# \{0,1\}//')
  if [ "$1" -eq 0 ]; then echo "$text"; else echo "$text" >&2; fi
  exit "$1"
}

sweep=${RAILVBI_SWEEP:-}
out=${RAILVBI_OUT:-}
shards=${RAILVBI_SHARDS:-}
cpus=${RAILVBI_CPUS_PER_TASK:-1}
tasks=${RAILVBI_TASKS:-}
bin=${RAILVBI_BIN:-}
extra=()
while [ $# -gt 0 ]; do
  case $1 in
    --sweep | --out | --shards | --cpus-per-task | --tasks | --bin)
      [ $# -ge 2 ] || { echo "submit.sh: $1: expected a value, found the end of the line" >&2; usage 2; } ;;
  esac
  case $1 in
    --sweep) sweep=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --shards) shards=$2; shift 2 ;;
    --cpus-per-task) cpus=$2; shift 2 ;;
    --tasks) tasks=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    -h | --help) usage 0 ;;
    *) echo "submit.sh: unknown option '$1'" >&2; usage 2 ;;
  esac
done
[ -n "$sweep" ] && [ -n "$out" ] && [ -n "$shards" ] || {
  echo "submit.sh: --sweep, --out and --shards are required" >&2
  usage 2
}
[[ $shards =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: --shards: expected a count, found '$shards'" >&2; exit 2; }
[[ $cpus =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: --cpus-per-task: expected a count, found '$cpus'" >&2; exit 2; }
[ -f "$sweep" ] || { echo "submit.sh: --sweep: no file '$sweep'" >&2; exit 2; }
if [ -z "$bin" ]; then
  bin=$(command -v railvbi || true)
  [ -n "$bin" ] || bin=$here/../../build/railvbi
fi
[ -x "$bin" ] || { echo "submit.sh: --bin: '$bin' is not an executable (build with scripts/build.sh)" >&2; exit 2; }
tasks=${tasks:-1-$shards}

mkdir -p "$out"
RAILVBI_OUT=$(realpath "$out")
RAILVBI_BIN=$(realpath "$bin")
RAILVBI_SWEEP=$(realpath "$sweep")
RAILVBI_SHARDS=$shards
export RAILVBI_BIN RAILVBI_SWEEP RAILVBI_OUT RAILVBI_SHARDS
# ${extra[@]+...}: an empty array under set -u on bash before 4.4 too.
array=$(sbatch --parsable --array="$tasks" --cpus-per-task="$cpus" \
  --output="$RAILVBI_OUT/slurm-shard-%a-%A.log" --export=ALL ${extra[@]+"${extra[@]}"} \
  "$here/shard.sbatch")
array=${array%%;*}  # "id;cluster" on a multi-cluster set-up
echo "array $array"
merge=$(sbatch --parsable --dependency="afterany:$array" \
  --output="$RAILVBI_OUT/slurm-merge-%j.log" --export=ALL ${extra[@]+"${extra[@]}"} \
  "$here/merge.sbatch")
echo "merge ${merge%%;*}"
