#!/usr/bin/env bash
# The Slurm test (issue 26): a sharded sweep on a real scheduler, through the shipped scripts.
# Starts a one-node Slurm from Debian's packages in a private folder (its own munged, slurmctld
# and slurmd on this machine, a generated slurm.conf with the node's real cores and memory from
# `slurmd -C`, ports of its own), then:
#   1. submits a small sweep with scripts/slurm/submit.sh as a job array of 3 shards and the
#      dependent merge, waits for them (bounded), and checks that the merged results.csv equals
#      the unsharded run's, wall_s aside;
#   2. submits it again into a new folder, kills one shard's job once it has finished a case,
#      lets the merge run (it lists that shard's missing cases), resubmits that shard alone with
#      its merge, and checks that the rerun kept the shard's finished cases and that the merge is
#      complete and equal to the unsharded run's.
# The daemons stop at the end, whatever happened. Run as root: it installs slurm-wlm and munge
# when missing (scripts/install-deps.sh slurm) and builds railvbi (scripts/build.sh railvbi_app).
# Usage: bash scripts/test-slurm.sh
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
bash scripts/install-deps.sh slurm
bash scripts/build.sh railvbi_app
bin=$root/build/railvbi
timeout_s=${RAILVBI_SLURM_TIMEOUT:-600}  # for each wait on the scheduler

log() { echo "[slurm-test] $* ($((SECONDS - began)) s)" >&2; }
stop_daemon() {  # the pid file's process: TERM, then KILL after 10 s
  local pid_file=$1 pid
  [ -f "$pid_file" ] || return 0
  pid=$(cat "$pid_file")
  kill "$pid" 2>/dev/null || return 0
  for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.1; done
  kill -9 "$pid" 2>/dev/null || true
}
cleanup() {
  local status=$?
  set +e
  if [ "$status" -ne 0 ]; then
    for f in slurmctld.log slurmd.log; do
      [ -f "$dir/$f" ] && { echo "--- $f (last lines)" >&2; tail -20 "$dir/$f" >&2; }
    done
  fi
  # The jobs first (stopping slurmd leaves its running jobs alive), within KillWait and a margin.
  if [ -f "$dir/slurmctld.pid" ] && [ -n "${SLURM_CONF:-}" ]; then
    scancel --quiet --user=root 2>/dev/null
    for _ in $(seq 150); do
      [ -z "$(squeue -h 2>/dev/null)" ] && break
      sleep 0.1
    done
  fi
  stop_daemon "$dir/slurmd.pid"
  stop_daemon "$dir/slurmctld.pid"
  stop_daemon "$dir/munged.pid"
  rm -rf "$dir"
  exit "$status"
}
fail() { log "FAILED: $*"; exit 1; }
# Under /tmp, not $TMPDIR: munge's and slurmstepd's sockets in it must stay within the 108
# bytes of a socket's path. (A /tmp mounted noexec would stop the jobs: Slurm runs their scripts
# from its spool folder.)
dir=$(mktemp -d /tmp/railvbi-slurm.XXXXXX)
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
began=$SECONDS

# The sweep: 12 cases of the default job (the filter and the calibrator), 4 per shard; its
# unsharded run, the reference, before the scheduler starts.
cat > "$dir/sweep.yaml" << EOF
base: "$root/configs/default.yaml"
methods: [filter, calibrate]
repeat: 12
seed: 26
set:
  calibration.profile_intervals: false
EOF
"$bin" experiment --config "$dir/sweep.yaml" --out "$dir/unsharded" --jobs "$(nproc)" > "$dir/unsharded.log" 2>&1 ||
  fail "the unsharded run: $(tail -3 "$dir/unsharded.log")"
log "the unsharded run: 12 cases"

# munge, private: its own key and socket.
mungekey --create --keyfile="$dir/munge.key" --force
chmod 600 "$dir/munge.key"
munged --force --socket="$dir/munge.socket" --key-file="$dir/munge.key" \
  --pid-file="$dir/munged.pid" --log-file="$dir/munged.log" --seed-file="$dir/munge.seed"

# slurm.conf: this node as `slurmd -C` sees it, ports from this process's id (two test runs on
# one machine do not meet), everything in $dir.
port_free() { ! command -v ss > /dev/null || [ -z "$(ss -Htln "sport = :$1")" ]; }
port=$((20000 + ($$ % 5000) * 2))
for _ in $(seq 50); do
  port_free "$port" && port_free $((port + 1)) && break
  port=$((20000 + RANDOM % 5000 * 2))
done
mkdir -p "$dir/state" "$dir/spool"
node_line=$(slurmd -C | head -1)
node=$(echo "$node_line" | sed -e 's/^NodeName=\([^ ]*\).*/\1/')
cat > "$dir/slurm.conf" << EOF
ClusterName=railvbi-test
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge.socket
CredType=cred/munge
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
KillWait=5
$node_line NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$dir/slurm.conf
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
log "one-node Slurm: $node_line, ports $port-$((port + 1))"
start=$SECONDS
while [ "$(sinfo -h -o %t 2>/dev/null)" != idle ] && [ $((SECONDS - start)) -lt "$timeout_s" ]; do
  sleep 0.2
done
[ "$(sinfo -h -o %t)" = idle ] || fail "the node did not come up idle: $(sinfo 2>&1)"


# Waits until none of the given jobs is pending or running.
wait_jobs() {  # a failed squeue (the controller busy) is asked again
  local start=$SECONDS queued
  while true; do
    if queued=$(squeue -h -j "$1" 2>/dev/null); then
      [ -n "$queued" ] || return 0
    fi
    [ $((SECONDS - start)) -lt "$timeout_s" ] || fail "jobs $1 still queued after $timeout_s s: $(squeue)"
    sleep 0.5
  done
}
job_state() { scontrol show job "$1" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -1; }
# results.csv without its wall_s column.
without_wall() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "wall_s") w = i }
           { line = ""; for (i = 1; i <= NF; ++i) if (i != w) line = line (line == "" ? "" : ",") $i; print line }' "$1"
}
submit() { scripts/slurm/submit.sh --sweep "$dir/sweep.yaml" --shards 3 --cpus-per-task 1 --bin "$bin" "$@"; }
ids() { sed -n "s/^$1 //p" "$2"; }

# 1. The whole sweep as an array of 3 shards and the merge after them.
submit --out "$dir/run1" > "$dir/run1.ids"
array=$(ids array "$dir/run1.ids")
merge=$(ids merge "$dir/run1.ids")
log "submitted: array $array, merge $merge"
wait_jobs "$array,$merge"
[ "$(job_state "$merge")" = COMPLETED ] || fail "the merge ended $(job_state "$merge"): $(cat "$dir"/run1/slurm-merge-*.log)"
cmp <(without_wall "$dir/unsharded/results.csv") <(without_wall "$dir/run1/all/results.csv") ||
  fail "the merged results.csv differs from the unsharded run's"
log "1. merged results.csv of 3 shards = the unsharded run's (wall_s aside)"

# 2. A shard killed mid-run, then resubmitted alone.
submit --out "$dir/run2" > "$dir/run2.ids"
array=$(ids array "$dir/run2.ids")
merge=$(ids merge "$dir/run2.ids")
start=$SECONDS
until compgen -G "$dir/run2/shard-2/cases/*/case.json" > /dev/null; do
  [ $((SECONDS - start)) -lt "$timeout_s" ] || fail "shard 2 finished no case in $timeout_s s"
  sleep 0.05
done
scancel "${array}_2"
log "killed shard 2 (job ${array}_2) after its first case"
wait_jobs "$array,$merge"
finished=$(compgen -G "$dir/run2/shard-2/cases/*/case.json" | wc -l)
[ "$finished" -lt 4 ] || fail "shard 2 finished all its cases before it could be killed"
[ "$(job_state "$merge")" != COMPLETED ] || fail "the merge of a killed shard reported complete"
submit --out "$dir/run2" --tasks 2 > "$dir/rerun.ids"
rerun=$(ids array "$dir/rerun.ids")
merge=$(ids merge "$dir/rerun.ids")
wait_jobs "$rerun,$merge"
[ "$(job_state "$merge")" = COMPLETED ] || fail "the merge after the rerun ended $(job_state "$merge")"
kept=$(sed -n 's/.* \([0-9]*\) kept from an earlier run.*/\1/p' "$dir"/run2/slurm-shard-2-"$rerun".log 2>/dev/null | head -1 || true)
[ "${kept:-0}" -ge 1 ] || fail "the rerun of shard 2 kept no finished case: $(head -3 "$dir"/run2/slurm-shard-2-"$rerun".log)"
cmp <(without_wall "$dir/unsharded/results.csv") <(without_wall "$dir/run2/all/results.csv") ||
  fail "the merged results.csv after the rerun differs from the unsharded run's"
log "2. shard 2 killed after $finished of its 4 cases, resubmitted: it kept $kept, the merge is complete and equal"
log "passed"
