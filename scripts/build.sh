#!/usr/bin/env bash
# Installs missing packages, then configures and builds railvbi (Release) into build/: the given
# CMake targets (railvbi_app: the program; railvbi_tests: it and every test; railvbi_bench), or
# everything when none is given.
# Usage: bash scripts/build.sh [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
targets=()
[ $# -eq 0 ] || targets=(--target "$@")
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build -j "$(nproc)" "${targets[@]}" >> build.log 2>&1 || { tail -50 build.log; exit 1; }
echo "[build] build/: ${*:-everything} ready (log: build.log)"
