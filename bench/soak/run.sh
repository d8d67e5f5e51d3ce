#!/usr/bin/env bash
# Soak: bench/soak/soak_muscop.yaml (one hour of sim time, faults, lossy radio) on a
# lossless bus and with 5 % bus loss. Samples every process's resident memory while
# they run, prints it over time, and a verdict: PASS if the two runs' outputs are
# byte-identical and no process grew by more than 10 % (plus 8 MB) from the first
# to the last quarter of the run.
# Usage: bench/soak/run.sh [DURATION_S]   (default 3600; after make build; SWARMSIM=path
# picks another swarmsim executable)
set -euo pipefail
cd "$(dirname "$0")/../.."
duration=${1:-3600}
swarmsim=${SWARMSIM:-build/bin/swarmsim}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for bus in lossless lossy; do
  extra=()
  [[ $bus == lossy ]] && extra=(--bus-loss 0.05)
  python3 bench/sample_rss.py "$out/$bus.rss" \
    tests/netns-exec.sh "$swarmsim" run bench/soak/soak_muscop.yaml --quiet \
    --set "duration_s=$duration" --out "$out/$bus" "${extra[@]}"
done
python3 - "$out" <<'PY'
import filecmp, json, sys
from pathlib import Path
out = Path(sys.argv[1])
ok = True
for f in ("events.jsonl", "trajectories.csv", "radio.csv"):
    same = filecmp.cmp(out / "lossless" / f, out / "lossy" / f, shallow=False)
    print(f"{f:18s} {'identical' if same else 'DIFFERS'}")
    ok &= same
runs = {b: json.loads((out / b / "run.json").read_text()) for b in ("lossless", "lossy")}
same = runs["lossless"]["metrics"] == runs["lossy"]["metrics"]
print(f"{'metrics':18s} {'identical' if same else 'DIFFERS'}")
ok &= same
for b, r in runs.items():
    print(f"{b}: status {r['status']}, sim {r['sim_time_s']:.0f} s, wall {r['wall_time_s']:.0f} s")
    ok &= r["status"] == "completed"
for b in ("lossless", "lossy"):
    rows = [l.split() for l in (out / f"{b}.rss").read_text().splitlines()]
    names = sorted({r[1] for r in rows})
    print(f"{b}: resident memory [MB] by quarter of the run")
    for name in names:
        mb = [float(r[2]) for r in rows if r[1] == name]
        q = max(1, len(mb) // 4)
        first, last = max(mb[:q]), max(mb[-q:])
        quarters = [max(mb[i * q:(i + 1) * q] or [0]) for i in range(4)]
        flat = last <= first * 1.10 + 8
        print(f"  {name:20s} " + " ".join(f"{x:7.1f}" for x in quarters) + ("" if flat else "  GROWS"))
        ok &= flat
print("VERDICT:", "PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
