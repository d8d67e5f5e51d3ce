#!/usr/bin/env bash
# The planning experiments of docs/results-takeoff.md: CSV tables into
# docs/results/ (one bench-results-planning mode each), then the plots.
#   bench/results/run.sh [mode...]      (default: all five)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$root"
bin=build/bin/bench-results-planning
out=docs/results
mkdir -p "$out"
modes=("$@")
[ ${#modes[@]} -gt 0 ] || modes=(assignment irregular granularity range variants)
for m in "${modes[@]}"; do
  case "$m" in
    assignment) RESULTS_SEEDS=3 "$bin" assignment > "$out/assignment.csv" ;;
    irregular) "$bin" irregular > "$out/irregular.csv" ;;
    granularity) "$bin" granularity > "$out/granularity.csv" ;;
    range) "$bin" range > "$out/range.csv" ;;
    variants) "$bin" variants > "$out/variants.csv" ;;
    *) echo "unknown mode $m" >&2; exit 2 ;;
  esac
  echo "wrote $out/$m.csv"
done
.venv/bin/python bench/results/plot_results.py --csv "$out" --out "$out"
