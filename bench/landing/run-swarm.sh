#!/usr/bin/env bash
# 20 UAVs land at once on 20 pads (scenarios/landing/swarm20.yaml) in one
# co-simulation; prints the real-time factor, the frames rendered and the
# landing figures. Usage: bench/landing/run-swarm.sh [out_dir] (after make build).
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-runs/bench/landing_swarm20}
rm -rf "$out"
echo "# machine: $(lscpu | sed -n 's/^Model name: *//p') ($(nproc) cores), load: $(cut -d' ' -f1-3 /proc/loadavg)"
start=$(date +%s.%N)
tests/netns-exec.sh build/bin/swarmsim run scenarios/landing/swarm20.yaml --quiet --out "$out"
end=$(date +%s.%N)
echo "# load after: $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$out" "$start" "$end" <<'PY'
import json, sys
out, start, end = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
r = json.load(open(out + "/run.json"))
m = r["metrics"]
err = [e for e in m["engine"]["landing"]["error_m"] if e is not None]
on = sum(bool(x) for x in m["engine"]["landing"]["on_pad"] if x is not None)
print(f"sim {r['sim_time_s']:.1f} s, wall {r['wall_time_s']:.1f} s, real-time factor {r['real_time_factor']:.3f}")
print(f"camera frames {m['engine']['camera_frames']}, landed {m['landing']['uavs_landed']}/20, on pad {on}, "
      f"aborts {m['landing']['aborts']}, mean error {sum(err)/len(err):.3f} m, max {max(err):.3f} m, "
      f"mean landing time {m['landing']['mean_landing_time_s']:.1f} s")
PY
