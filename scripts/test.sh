#!/usr/bin/env bash
# The whole test suite in Release: builds railvbi and every test (not the benchmarks) into
# build/, then runs every test with ctest. CI (.ci/run) runs it, then the suite under ASan +
# UBSan (scripts/test-sanitized.sh) and the Slurm test (scripts/test-slurm.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh railvbi_tests
cd build
ctest -j "$(nproc)" --output-on-failure --timeout 600
