#!/usr/bin/env bash
# The 100-UAV MUSCOP mission through dcf_80211, end to end (engine, netsim, muscop via
# `swarmsim run`), RUNS times (default 3): one line per run with the simulated and wall
# time, the real-time factor, the CPU time of the whole process tree (user, sys), each
# participant's busy time and the load average.
# Usage: bench/muscop/run.sh [RUNS]   (after make build; runs in a private network namespace)
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-3}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "# machine: $(lscpu | sed -n 's/^Model name: *//p') ($(nproc) cores)"
for i in $(seq 1 "$runs"); do
  load=$(cut -d' ' -f1-3 /proc/loadavg)
  /usr/bin/time -f "%U %S" -o "$out/$i.cpu" \
    tests/netns-exec.sh build/bin/swarmsim run bench/muscop/muscop_100_dcf.yaml --quiet --out "$out/$i" >/dev/null
  python3 - "$out/$i/run.json" "$load" "$out/$i.cpu" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
user_s, sys_s = (float(x) for x in open(sys.argv[3]).read().split()[-2:])
busy = " ".join(f"{p['name']}={p['busy_s']:.1f}s" for p in r["participants"])
m = r["metrics"]["muscop"]
print(f"muscop 100 UAVs dcf_80211: sim {r['sim_time_s']:.1f} s, wall {r['wall_time_s']:.2f} s, "
      f"{r['real_time_factor']:.1f}x real time; CPU user {user_s:.1f} s + sys {sys_s:.1f} s; busy {busy}; "
      f"landed {m['uavs_landed']}; load before {sys.argv[2]}")
PY
done
