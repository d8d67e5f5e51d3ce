#!/usr/bin/env bash
# Runs every benchmark and prints its lines. Usage: bench/run-all.sh (after make build).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/bin
echo "# machine: $(lscpu | sed -n 's/^Model name: *//p') ($(nproc) cores)"
echo "# lockstep cost per step (bench/cosim)"
for transport in shm lcm; do
  for n in 2 4 8; do
    for bytes in 1024 10240 102400; do
      tests/netns-exec.sh "$bin/bench-cosim" --transport "$transport" --participants "$n" \
        --payload-bytes "$bytes" --steps 3000
    done
  done
done
echo "# engine step cost (bench/engine)"
"$bin/bench-engine" 10
echo "# netsim channel cost (bench/netsim)"
"$bin/bench-netsim"
echo "# MUSCOP, 100 UAVs through dcf_80211, end to end (bench/muscop)"
bench/muscop/run.sh 1
echo "# exact assignment vs scipy, take-off planning: see docs/performance.md (needs .venv-bench)"
echo "# camera rendering, detection and bus cost per frame (bench/vision), three-marker pad"
"$bin/bench-vision" 40 1 1 3
"$bin/bench-vision" 40 2 1 3
echo "# 20 UAVs landing on 20 pads in one co-simulation (several minutes)"
bench/landing/run-swarm.sh
