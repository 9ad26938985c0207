#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang, ASan + UBSan) into build-fuzz/ and runs each for
# SECONDS seconds, one after the other, on build-fuzz/corpus/<target>: a working copy of its
# seed corpus fuzz/corpus/<target> that the fuzzer grows (kept between runs). Prints each
# target's executions per second and corpus size; exits 1 if any target found a crash (or a
# leak, a timeout, an out-of-memory), naming the input it wrote. docs/fuzzing.md.
#   scripts/fuzz.sh SECONDS
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-}
if ! [[ "$seconds" =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: scripts/fuzz.sh SECONDS (the time each target runs)" >&2
  exit 2
fi
targets=(crossing_csv_fuzzer config_yaml_fuzzer sweep_fuzzer)

bash scripts/install-deps.sh
# clang and its libFuzzer runtime (as root), only when missing.
if ! command -v clang++ > /dev/null ||
  ! compgen -G "$(clang++ -print-runtime-dir)/libclang_rt.fuzzer-*.a" > /dev/null; then
  echo "[fuzz] installing: clang libclang-rt-14-dev"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends clang libclang-rt-14-dev
fi

mkdir -p build-fuzz
log=build-fuzz/build.log
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DRAILVBI_BUILD_FUZZERS=ON \
  -DBUILD_TESTING=OFF -DRAILVBI_BUILD_BENCHMARKS=OFF > "$log" 2>&1 || { cat "$log"; exit 1; }
cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]}" >> "$log" 2>&1 ||
  { tail -50 "$log"; exit 1; }
echo "[fuzz] built ${targets[*]} (log: $log)"

# UBSan only reports and goes on by default: make its findings crashes libFuzzer keeps.
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
found=0
for target in "${targets[@]}"; do
  corpus=build-fuzz/corpus/$target
  artifacts=build-fuzz/artifacts/$target
  mkdir -p "$corpus" "$artifacts"
  for seed in fuzz/corpus/"$target"/*; do
    [ -e "$corpus/${seed##*/}" ] || cp "$seed" "$corpus/"
  done
  run_log=build-fuzz/$target.log
  echo "[fuzz] $target: ${seconds} s on $corpus (log: $run_log)"
  status=0
  build-fuzz/fuzz/"$target" -max_total_time="$seconds" -timeout=10 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "$corpus" > "$run_log" 2>&1 || status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$run_log")
  exec_s=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$run_log")
  files=$(find "$corpus" -type f | wc -l)
  bytes=$(find "$corpus" -type f -printf '%s\n' | awk '{ s += $1 } END { print s + 0 }')
  echo "[fuzz] $target: ${exec_s:-?} exec/s, ${runs:-?} runs, corpus $files files, $bytes bytes"
  if [ "$status" -ne 0 ]; then
    found=1
    grep -E '^(==[0-9]+== ?ERROR|SUMMARY):' "$run_log" || tail -20 "$run_log"
    sed -n 's/.*Test unit written to \(.*\)$/[fuzz] FOUND: \1/p' "$run_log"
    echo "[fuzz] $target exited $status: see $run_log"
  fi
done
exit "$found"
