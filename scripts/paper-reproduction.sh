#!/usr/bin/env bash
# The paper's studies (Xiao, Sun & Shen 2020, section 4) as railvbi sweeps (configs/paper/*.yaml
# but the two examples), each with the smoother and the calibrator beside the paper's filter.
# Runs them into WORKDIR (resumable: a rerun keeps the finished cases) and writes their tables,
# made by `railvbi experiment --table` from each results.csv, into docs/paper-reproduction.md
# between its two "generated" markers, with the paper's own figures above each.
# Usage: bash scripts/paper-reproduction.sh [WORKDIR]   (default: out/paper)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh > /dev/null
work=${1:-out/paper}
jobs=${JOBS:-$(nproc)}
bin=build/railvbi
doc=docs/paper-reproduction.md

# study NAME "the paper's figures": runs configs/paper/NAME.yaml, prints its tables.
study() {
  local name=$1 paper=$2 started=$SECONDS
  "$bin" experiment --config "configs/paper/$name.yaml" --out "$work/$name" --jobs "$jobs" \
    > "$work/$name.log" 2>&1 || { tail -5 "$work/$name.log" >&2; echo "[paper] $name: a case failed" >&2; }
  echo "[paper] $name: $((SECONDS - started)) s" >&2
  echo
  echo "## \`configs/paper/$name.yaml\`"
  echo
  echo "The paper: $paper"
  echo
  "$bin" experiment --table "$work/$name" | sed -e '1d' -e 's/^## /### /'
}

mkdir -p "$work"
start=$SECONDS
tables=$(mktemp)
{
  study table2 "Table 2, the filter's peak error (%) at 50 / 100 / 150 / 200 / 250 km/h: 10 m: 3.2 2.4 2.3 2.1 2.2; 20 m: 4.0 2.5 2.5 2.5 2.4; 30 m: 2.8 2.2 2.4 1.8 2.0; 40 m: 3.9 2.3 2.8 2.5 2.6."
  study modes "Figs. 5-7: the error falls with m and is small at m = 5 (no figures given)."
  study noise "peak errors 0.8% / 2.9% / 7.1% at 1% / 5% / 10% noise."
  study running_state "the estimated vehicle and bridge responses within 2.1% and 1.9% at 220 km/h; the non-stationary states have little influence on the identified profile (Fig. 16; no profile figures given)."
  study parameter_uncertainty "at 5%: peak 13.1 / 10.5 / 5.8 / 3.0 / 6.0 / 9.5 % and max abs 0.21 / 0.17 / 0.07 / 0.04 / 0.09 / 0.16 mm for k / mc / E / zeta / c / mb; at 25%: peak 30.0 / 24.4 / 25.5 / 5.4 / 13.1 % and max abs 0.48 / 0.40 / 0.42 / 0.09 / 0.22 mm for k / mc / E / zeta / c."
  study pier_spring "with the spring unmodelled max abs 0.16 mm, peak 9.7%."
  study methods "peak errors VBI 4.1%, no VBI 357%, inertial and axle-box 136%; max abs 0.06 mm (VBI) and 2.50 mm (no VBI)."
  study full_physics "(not in the paper)."
} > "$tables"
echo "[paper] all studies: $((SECONDS - start)) s with --jobs $jobs" >&2

bash scripts/replace-generated.sh "$doc" scripts/paper-reproduction.sh "$tables"
rm -f "$tables"
echo "[paper] wrote the tables into $doc" >&2
