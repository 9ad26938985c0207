#!/usr/bin/env bash
# The calibrator's Monte Carlo validation (issue 9): runs the sweeps of configs/validation/ into
# WORKDIR (resumable) and writes their summaries, made by `railvbi experiment --table` from each
# results.csv, into docs/validation.md between its "generated" markers, with each sweep's
# coverage plot copied to docs/validation/.
# Usage: bash scripts/validation.sh [WORKDIR]   (default: out/validation)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh > /dev/null
work=${1:-out/validation}
jobs=${JOBS:-$(nproc)}
bin=build/railvbi
doc=docs/validation.md
mkdir -p "$work" docs/validation
tables=$(mktemp)
start=$SECONDS
for sweep in configs/validation/*.yaml; do
  name=$(basename "$sweep" .yaml)
  began=$SECONDS
  "$bin" experiment --config "$sweep" --out "$work/$name" --jobs "$jobs" > "$work/$name.log" 2>&1 ||
    echo "[validation] $name: some cases failed (see $work/$name/results.md)" >&2
  echo "[validation] $name: $((SECONDS - began)) s" >&2
  {
    echo
    echo "## \`$sweep\`"
    "$bin" experiment --table "$work/$name" | sed -e '1d' -e 's/^## /### /'
    for plot in coverage parameters; do
      if [ -f "$work/$name/plots/$plot.svg" ]; then
        cp "$work/$name/plots/$plot.svg" "docs/validation/$name-$plot.svg"
        echo
        echo "![$name: $plot](validation/$name-$plot.svg)"
      fi
    done
  } >> "$tables"
done
echo "[validation] all sweeps: $((SECONDS - start)) s with --jobs $jobs" >&2
bash scripts/replace-generated.sh "$doc" scripts/validation.sh "$tables"
rm -f "$tables"
echo "[validation] wrote $doc" >&2
