#!/usr/bin/env bash
# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer: builds build-asan/
# (scripts/build-sanitized.sh) and runs every test but the long ones listed in
# tests/sanitizer_skip.txt. Any sanitizer report fails its test (UBSan halts, ASan always does).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build-sanitized.sh
# One alternative per listed name, its regex characters escaped, anchored at its start only
# (ctest appends "  # GetParam() = ..." to a parameterized test's name).
skip=$(grep -v '^#' tests/sanitizer_skip.txt | grep -v '^$' |
  sed -e 's/[][\.*^$+?(){}|/"]/\\&/g' -e 's/^/^/' | paste -sd '|')
cd build-asan
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ctest -j "$(nproc)" --output-on-failure --timeout 600 -E "$skip"
