#!/usr/bin/env bash
# Peak resident memory (VmHWM) of every process of a MUSCOP run against the swarm's size:
# bench/memory/muscop_ideal.yaml with uavs.count = each COUNT (default 300 1000 3000), one
# line per count and process, with the run's status and wall time.
# Usage: bench/memory/run.sh [COUNT...]   (after make build; SWARMSIM=path picks another
# swarmsim executable, DURATION_S another sim time, default 5, TRANSPORT=lcm the LCM bus)
set -euo pipefail
cd "$(dirname "$0")/../.."
swarmsim=${SWARMSIM:-build/bin/swarmsim}
counts=("$@")
[[ ${#counts[@]} -eq 0 ]] && counts=(300 1000 3000)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "# machine: $(lscpu | sed -n 's/^Model name: *//p') ($(nproc) cores), load $(cut -d' ' -f1-3 /proc/loadavg)"
for n in "${counts[@]}"; do
  start=$(date +%s.%N)
  python3 bench/sample_rss.py "$out/$n.rss" tests/netns-exec.sh "$swarmsim" run \
    bench/memory/muscop_ideal.yaml --quiet --set "uavs.count=$n" \
    --set "duration_s=${DURATION_S:-5}" ${TRANSPORT:+--transport "$TRANSPORT"} --out "$out/$n" \
    >/dev/null 2>&1 || true
  python3 - "$out/$n" "$n" "$start" <<'PY'
import json, sys, time
from pathlib import Path
run, n, start = Path(sys.argv[1]), sys.argv[2], float(sys.argv[3])
peak = {}
for line in (run.parent / f"{n}.rss").read_text().splitlines():
    _, program, _, hwm = line.split()
    peak[program] = max(peak.get(program, 0.0), float(hwm))
status = json.loads((run / "run.json").read_text()).get("status", "?")
print(f"{n:>6} UAVs  {status:9s} wall {time.time() - start:6.1f} s  " +
      "  ".join(f"{p} {mb:.0f} MB" for p, mb in sorted(peak.items())))
PY
done
