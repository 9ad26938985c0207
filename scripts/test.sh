#!/usr/bin/env bash
# The whole test suite: builds railvbi with its tests, runs every test with ctest, then runs
# the suite again under ASan + UBSan but for its longest tests (scripts/test-sanitized.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
(cd build && ctest -j "$(nproc)" --output-on-failure --timeout 600)
bash scripts/test-sanitized.sh
