"""Co-simulation experiments of the thesis's §7.1.2 (docs/results-ch7.md, "Reconfiguration").

    python3 bench/results/reconfig_cosim.py table7_2     Table 7.2 (+ Table 7.1 measured): linear -> mesh, A-D
    python3 bench/results/reconfig_cosim.py transitions  Fig. 7.5: 15 UAVs, every transition, its minimum sectors
    python3 bench/results/reconfig_cosim.py overhead     Fig. 7.6: linear -> mesh (9 UAVs, D), 2..8 sectors

Each point is one `swarmsim run` (engine + netsim ardusim_80211a + take-off and
reconfiguration agents) into runs/reconfig/<mode>/<point>/; the table goes to
docs/results/reconfig_<mode>.csv. Needs build/bin/swarmsim and, for
`transitions`, docs/results/reconfig_transitions.csv (bench/results/run_reconfig.sh).
Only the standard library and PyYAML.
"""
from __future__ import annotations

import csv
import json
import math
import subprocess
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]
SWARMSIM = ROOT / "build" / "bin" / "swarmsim"
RESULTS = ROOT / "docs" / "results"
RUNS = ROOT / "runs" / "reconfig"
STAGES = ["move_z", "move_xy", "move_z_initial"]


def events(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / "events.jsonl").read_text().splitlines() if line]


def run(scenario: dict, out: Path) -> dict:
    """Runs `scenario` into `out`; returns the figures of one reconfiguration."""
    out.mkdir(parents=True, exist_ok=True)
    path = out.parent / (out.name + ".yaml")
    path.write_text(yaml.safe_dump(scenario, sort_keys=False))
    subprocess.run([str(SWARMSIM), "run", str(path), "--quiet", "--out", str(out)], check=True)
    metrics = json.loads((out / "run.json").read_text())["metrics"]
    engine, rc = metrics["engine"], metrics["reconfig"]
    ev = events(out)
    pairs = {tuple(sorted((e["uav"], e["other_uav"]))) for e in ev if e["kind"] == "near_miss"}
    row = {
        "uavs_finished": rc["uavs_finished"],
        "crashes": engine["crashes"],
        "potential_collisions": len(pairs),
        "planned_collisions": rc.get("plan", {}).get("planned_potential_collisions", -1),
        "min_separation_m": engine["min_separation_m"] if engine["min_separation_m"] is not None else "",
    }
    for stage, s in zip(STAGES, rc.get("stage_s", [-1, -1, -1])):
        row[f"{stage}_s"] = s
    row["min_distance_xy_m"] = min_distance_xy(out, ev)
    return row


def min_distance_xy(out: Path, ev: list[dict]) -> float | str:
    """Closest pair on the truth during the master's Move_XY window (trajectories.csv), m."""
    start = [e["t_s"] for e in ev if e["kind"] == "reconfig_stage_start" and e["stage"] == "move_xy"]
    end = [e["t_s"] for e in ev if e["kind"] == "reconfig_stage_complete" and e["stage"] == "move_xy"]
    traj = out / "trajectories.csv"
    if not start or not traj.exists() or traj.stat().st_size == 0:
        return ""
    t0, t1 = min(start), (end[0] if end else math.inf)
    by_t: dict[str, list[tuple[float, float, float]]] = {}
    with traj.open() as f:
        for r in csv.DictReader(f):
            t = float(r["t_s"])
            if t0 <= t <= t1:
                by_t.setdefault(r["t_s"], []).append((float(r["x_m"]), float(r["y_m"]), float(r["z_m"])))
    best = math.inf
    for pts in by_t.values():
        for i in range(len(pts)):
            for j in range(i + 1, len(pts)):
                best = min(best, math.dist(pts[i], pts[j]))
    return round(best, 3) if math.isfinite(best) else ""


def write(mode: str, rows: list[dict]) -> None:
    RESULTS.mkdir(parents=True, exist_ok=True)
    path = RESULTS / f"reconfig_{mode}.csv"
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    print(path)


def load(name: str) -> dict:
    return yaml.safe_load((ROOT / "scenarios" / "reconfig" / name).read_text())


def table7_2() -> None:
    rows = []
    for approach in "ABCD":
        scenario = load(f"linear_to_mesh_{approach.lower()}.yaml")
        rows.append({"approach": approach, **run(scenario, RUNS / "table7_2" / approach)})
    write("table7_2", rows)


def transitions() -> None:
    with (RESULTS / "reconfig_transitions.csv").open() as f:
        points = list(csv.DictReader(f))
    rows = []
    for p in points:
        sectors = int(p["min_sectors"])
        if sectors < 0:
            continue  # no number of sectors separates the UAVs (docs/results-ch7.md)
        s = load("transition_base.yaml")
        s["modules"][0]["params"]["air_shape"] = p["from"]
        s["modules"][1]["params"]["shape"] = p["to"]
        s["modules"][1]["params"]["sectors"] = sectors
        rows.append({"from": p["from"], "to": p["to"], "sectors": sectors,
                     **run(s, RUNS / "transitions" / f"{p['from']}_{p['to']}")})
    write("cosim_transitions", rows)


def overhead() -> None:
    rows = []
    for sectors in range(2, 9):
        s = load("linear_to_mesh_d.yaml")
        s["modules"][1]["params"]["sectors"] = sectors
        s["outputs"]["trajectory_rate_hz"] = 0
        rows.append({"sectors": sectors, **run(s, RUNS / "overhead" / str(sectors))})
    write("overhead", rows)


if __name__ == "__main__":
    modes = {"table7_2": table7_2, "transitions": transitions, "overhead": overhead}
    if len(sys.argv) != 2 or sys.argv[1] not in modes:
        sys.exit(__doc__)
    modes[sys.argv[1]]()
