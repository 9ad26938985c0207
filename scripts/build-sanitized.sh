#!/usr/bin/env bash
# Configures and builds railvbi and its tests under AddressSanitizer and UndefinedBehaviorSanitizer
# (gcc, -O2 -g1, every UB finding fatal) into build-asan/, after scripts/build.sh has installed the
# packages. No benchmarks.
set -euo pipefail
cd "$(dirname "$0")/.."
# Eigen allocates with plain malloc under libceres (not sanitized) but would switch to its own
# aligned allocator under ASan: objects that cross between them must use one allocator.
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
flags+=" -DEIGEN_MALLOC_ALREADY_ALIGNED=1"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRAILVBI_BUILD_BENCHMARKS=OFF \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" > build-asan.log 2>&1 ||
  { cat build-asan.log; exit 1; }
cmake --build build-asan -j "$(nproc)" >> build-asan.log 2>&1 || { tail -50 build-asan.log; exit 1; }
echo "[build] build-asan/ (ASan + UBSan) ready (log: build-asan.log)"
