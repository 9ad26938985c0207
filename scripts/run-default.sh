#!/usr/bin/env bash
# The main job on the shipped default config: builds the program (only it: scripts/build.sh
# railvbi_app), then runs the whole pipeline on
# configs/default.yaml (simulate, filter, smooth, calibrate, compare) into out/default/, prints
# the error table of every method and the calibrated parameters, and writes the plots
# (out/default/plots/*.svg, out/default/calibrate/plots/parameters.svg).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh railvbi_app
build/railvbi run --config configs/default.yaml --out out/default --force
