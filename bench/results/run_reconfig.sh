#!/usr/bin/env bash
# The reconfiguration experiments of docs/results-ch7.md (thesis §7.1.2): CSV
# tables into docs/results/, then the plots.
#   bench/results/run_reconfig.sh [mode...]
# modes: planning (Table 7.1, Figs. 7.3-7.4; bench-results-reconfig, < 1 s),
#        table7_2, overhead, transitions (co-simulations; Table 7.2, Figs. 7.6, 7.5)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$root"
out=docs/results
mkdir -p "$out"
modes=("$@")
[ ${#modes[@]} -gt 0 ] || modes=(planning table7_2 overhead transitions)
for m in "${modes[@]}"; do
  case "$m" in
    planning)
      build/bin/bench-results-reconfig table7_1 > "$out/reconfig_table7_1.csv"
      build/bin/bench-results-reconfig sectors > "$out/reconfig_sectors.csv"
      build/bin/bench-results-reconfig transitions > "$out/reconfig_transitions.csv"
      echo "wrote $out/reconfig_{table7_1,sectors,transitions}.csv" ;;
    table7_2 | overhead | transitions) python3 bench/results/reconfig_cosim.py "$m" ;;
    *) echo "unknown mode $m" >&2; exit 2 ;;
  esac
done
.venv/bin/python bench/results/plot_reconfig.py --csv "$out" --out "$out"
