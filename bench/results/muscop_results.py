"""The MUSCOP experiments of thesis ch. 6 (docs/results-muscop.md), one command each.

    .venv/bin/python bench/results/muscop_results.py EXPERIMENT [--runs DIR] [--out DIR] [--workers N]

EXPERIMENT: tables (Tables 6.1-6.3), fig6_2, fig6_4, fig6_5, fig6_6, or all.
Co-simulations go through the `swarmsim` CLI (engine, netsim, MUSCOP agents as
processes), one folder each under --runs (default runs/results/muscop); a run whose
run.json says completed is reused. Fig. 6.2 drives the netsim channel alone
(`swarmsim-netsim standalone`). Tables and figures go to --out (default docs/results):
CSV, Markdown tables and PNGs.
"""
from __future__ import annotations

import argparse
import copy
import json
import subprocess
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402
import yaml  # noqa: E402

import swarmsim  # noqa: E402
from figures import finish, save  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "scenarios" / "muscop"
CASES = "abcde"
DISTANCES = ("200m", "15m", "0m")
# Thesis Tables 6.1-6.3, "Section" rows 0-3 (overhead per waypoint, ms), columns A-E.
THESIS_TABLES = {
    "200m": [[150, 122, -32, 140, 112], [-50, -33, -1, 300, -150], [-148, -184, -104, -51, 99],
             [448, -185, 197, 200, -206]],
    "15m": [[-77, 594, 20, 123, 75], [2554, 2993, 2555, 2099, 3006], [57, 102, -153, -153, 2101],
            [-1, 301, 147, 147, -1]],
    "0m": [[-198, 383, 234, -128, -135], [4999, 5601, 5601, 5383, 5002], [-3, -397, -397, -394, 4802],
           [0, 203, 4, 0, 0]],
}


def load_yaml(path: Path) -> dict:
    with open(path) as f:
        return yaml.safe_load(f)


def run(scenario: dict | Path, out: Path) -> dict:
    """run.json of `scenario` run into `out` (reused if it completed before)."""
    done = out / "run.json"
    if done.exists() and json.loads(done.read_text()).get("status") == "completed":
        return json.loads(done.read_text())
    return swarmsim.run(scenario, out=out).run_json


def run_all(jobs: dict[str, dict | Path], runs: Path, workers: int) -> dict[str, dict]:
    """Runs every (name -> scenario) into runs/name, `workers` at a time."""
    with ThreadPoolExecutor(max_workers=workers) as pool:
        futures = {name: pool.submit(run, s, runs / name) for name, s in jobs.items()}
        return {name: f.result() for name, f in futures.items()}


def muscop(r: dict) -> dict:
    return r["metrics"]["muscop"]


# Tables 6.1-6.3: overhead of each failure scenario against the control run, per waypoint.
def tables(runs: Path, out: Path, workers: int) -> None:
    names = ["control"] + [f"{c}_{d}" for d in DISTANCES for c in CASES]
    res = run_all({n: SCENARIOS / f"{n}.yaml" for n in names}, runs / "tables", workers)
    control = muscop(res["control"])
    rows = []
    for d in DISTANCES:
        for c in CASES:
            m = muscop(res[f"{c}_{d}"])
            for wp in range(4):
                rows.append({"distance": d, "case": c.upper(), "waypoint": wp,
                             "overhead_ms": 1000 * (m["wait_s_mean"][wp] - control["wait_s_mean"][wp]),
                             "thesis_ms": THESIS_TABLES[d][wp][CASES.index(c)],
                             "mission_overhead_ms": 1000 * (m["mission_time_s"] - control["mission_time_s"])})
    df = pd.DataFrame(rows)
    out.mkdir(parents=True, exist_ok=True)
    df.to_csv(out / "muscop_tables.csv", index=False)
    lines = []
    for d, title in zip(DISTANCES, ("Table 6.1: failure 200 m before the waypoint",
                                    "Table 6.2: failure 15 m before the waypoint",
                                    "Table 6.3: failure on arriving at the waypoint (0 m)")):
        lines += [f"{title}; overhead [ms], ours (thesis)", "",
                  "| section | " + " | ".join(CASES.upper()) + " |", "|---|" + "---:|" * len(CASES)]
        for wp in range(4):
            cells = []
            for c in CASES.upper():
                row = df[(df.distance == d) & (df.case == c) & (df.waypoint == wp)].iloc[0]
                cells.append(f"{row.overhead_ms:.0f} ({row.thesis_ms})")
            lines.append(f"| {wp} | " + " | ".join(cells) + " |")
        lines.append("")
    lines.append(f"Control run: mission {control['mission_time_s']:.2f} s, waits "
                 + ", ".join(f"{w:.3f}" for w in control["wait_s_mean"]) + " s")
    (out / "muscop_tables.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


# Fig. 6.2: messages received per second against the distance, per channel model.
FIG6_2_MODELS = {
    "ardusim_80211a": {"model": "ardusim_80211a"},
    "dcf_80211 (defaults: log-distance, exponent 3)": {"model": "dcf_80211"},
    "dcf_80211, exponent 2, Nakagami fading": {"model": "dcf_80211",
                                               "propagation": {"exponent": 2.0, "nakagami": True}},
}


def fig6_2(runs: Path, out: Path, workers: int) -> None:
    del workers  # each run takes milliseconds
    netsim = ROOT / "build" / "bin" / "swarmsim-netsim"
    duration_s, rate_hz = 20.0, 5.0  # 20 one-second samples per distance, MUSCOP's 200 ms beacon
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for label, radio in FIG6_2_MODELS.items():
            for d in range(0, 1601, 25):
                traffic = Path(tmp) / "traffic.yaml"
                traffic.write_text(yaml.safe_dump({"seed": 1, "duration_s": duration_s, "radio": radio,
                                                   "traffic": [{"nodes": "all", "bytes": 23, "rate_hz": rate_hz}]}))
                positions = Path(tmp) / "positions.csv"
                positions.write_text(f"0,0,0,30\n1,{max(d, 1)},0,30\n")
                csv = Path(tmp) / "stats.csv"
                subprocess.run([str(netsim), "standalone", str(traffic), str(positions), "--csv", str(csv)],
                               check=True, stdout=subprocess.DEVNULL)
                stats = pd.read_csv(csv)
                link = stats[(stats.kind == "link") & (stats.sender == 0) & (stats.receiver == 1)]
                delivered = int(link.delivered.sum()) if len(link) else 0
                rows.append({"model": label, "distance_m": d, "messages_per_s": delivered / duration_s})
    df = pd.DataFrame(rows)
    out.mkdir(parents=True, exist_ok=True)
    df.to_csv(out / "fig6_2.csv", index=False)
    fig, ax = plt.subplots(figsize=(7, 4))
    for label, g in df.groupby("model", sort=False):
        ax.plot(g.distance_m, g.messages_per_s, ".-", label=label)
    finish(fig, ax, out, "fig6_2.png", legend={"fontsize": 8},
           xlabel="distance between the UAVs [m]", ylabel="messages received per second",
           title="Fig. 6.2: message frequency against distance (5 msg/s sent)", ylim=(0, 5.5))


# Fig. 6.4: 3 UAVs in line, the master (middle) failing 15 m before waypoint 1; waits at
# waypoint 1 against the spacing.
def fig6_4(runs: Path, out: Path, workers: int) -> None:
    base = load_yaml(SCENARIOS / "b_15m.yaml")
    jobs = {}
    spacings = list(range(25, 651, 25))  # the ends hear each other on the ground up to ~1300 m apart
    seeds = range(1, 6)  # the distribution: 5 seeds x 2 survivors per spacing
    for spacing in spacings:
        for seed in seeds:
            s = copy.deepcopy(base)
            s["name"] = f"muscop_fig6_4_{spacing}m"
            s["seed"] = seed
            s["uavs"] = {"count": 3, "layout": "line", "spacing_m": spacing}
            s["faults"] = [{"uav": 1, "kind": "motor_failure", "near_waypoint_m": 15, "goto_index": 2,
                            "goto_module": "muscop"}]
            jobs[f"spacing_{spacing}_seed_{seed}"] = s
    res = run_all(jobs, runs / "fig6_4", workers)
    rows = []
    for spacing in spacings:
        for seed in seeds:
            m = muscop(res[f"spacing_{spacing}_seed_{seed}"])
            for a in m["agents"]:
                if a["wait_s"][1] >= 0:
                    rows.append({"spacing_m": spacing, "seed": seed, "uav": a["uav"], "wait_s": a["wait_s"][1],
                                 "sub_swarms": len(m["sub_swarms"])})
    df = pd.DataFrame(rows)
    out.mkdir(parents=True, exist_ok=True)
    df.to_csv(out / "fig6_4.csv", index=False)
    fig, ax = plt.subplots(figsize=(8, 4))
    groups = [df[df.spacing_m == s].wait_s.values for s in spacings]
    ax.boxplot(groups, positions=spacings, widths=15, manage_ticks=False)
    split = df[df.sub_swarms > 1].spacing_m.min()
    if pd.notna(split):
        ax.axvline(split - 12.5, color="red", ls="--", label=f"first split-up at {split} m")
        ax.legend()
    ax.set(xlabel="distance between the UAVs [m]", ylabel="wait at waypoint 1 [s]",
           title="Fig. 6.4: waits at waypoint 1, master failing 15 m before it (ardusim_80211a)")
    ax.set_xticks(spacings[1::2])
    ax.grid(alpha=0.3)
    save(fig, out, "fig6_4.png")


# Fig. 6.5: flight time and wait overhead of 4 and 100 UAVs against a 2-UAV flight.
def line_candidates(n: int) -> list[int]:
    """MUSCOP's master candidates of a ground line of n UAVs: by distance to the centre, then id."""
    centre = (n - 1) / 2
    return sorted(range(n), key=lambda i: (round(abs(i - centre) * 50), i))


def scale_scenario(n: int, case: str) -> dict:
    s = load_yaml(SCENARIOS / "control.yaml")
    s["name"] = f"muscop_fig6_5_{n}_{case}"
    s["uavs"] = {"count": n, "layout": "line", "spacing_m": 50}
    s["radio"] = {"model": "ideal"}  # the thesis: unrestricted range for 100 UAVs 5 km long
    s["outputs"] = {"trajectory_rate_hz": 1}
    s["duration_s"] = 400
    cand = line_candidates(n)
    faults = []
    if case == "half":  # half of the UAVs and the master, 15 m before waypoint 1
        masters, others = cand[:1], cand[len(cand) - (n // 2 - 1):] if n > 2 else []
        faults = [(u, 1) for u in masters + others]
    elif case == "ten_percent":  # 10 % and the master at each of waypoints 1-3
        per_wp = max(1, n // 10)
        rest = [u for u in reversed(cand) if u not in cand[:3]]
        for wp in (1, 2, 3):
            faults.append((cand[wp - 1], wp))
            faults += [(rest.pop(0), wp) for _ in range(per_wp - 1)]
    s["faults"] = [{"uav": u, "kind": "motor_failure", "near_waypoint_m": 15, "goto_index": wp + 1,
                    "goto_module": "muscop"} for u, wp in faults]
    return s


def fig6_5(runs: Path, out: Path, workers: int) -> None:
    jobs = {"2_control": scale_scenario(2, "control")}
    for n in (4, 100):
        for case in ("control", "half", "ten_percent"):
            jobs[f"{n}_{case}"] = scale_scenario(n, case)
    res = run_all(jobs, runs / "fig6_5", workers)
    ref = muscop(res["2_control"])
    rows = []
    for name, r in res.items():
        n, case = name.split("_", 1)
        m = muscop(r)
        rows.append({"uavs": int(n), "case": case, "mission_time_s": m["mission_time_s"],
                     "flight_overhead_s": m["mission_time_s"] - ref["mission_time_s"],
                     "wait_overhead_s": sum(m["wait_s_mean"]) - sum(ref["wait_s_mean"]),
                     "landed": m["uavs_landed"], "wall_time_s": r["wall_time_s"]})
    df = pd.DataFrame(rows)
    out.mkdir(parents=True, exist_ok=True)
    df.to_csv(out / "fig6_5.csv", index=False)
    print(df.to_string(index=False))
    fig, axes = plt.subplots(1, 2, figsize=(9, 4))
    cases = ["control", "half", "ten_percent"]
    for ax, col, label in zip(axes, ("flight_overhead_s", "wait_overhead_s"), ("flight time", "total wait")):
        for k, n in enumerate((4, 100)):
            g = df[df.uavs == n].set_index("case").loc[cases]
            ax.bar([i + 0.4 * k for i in range(3)], g[col], width=0.4, label=f"{n} UAVs")
        ax.set_xticks([i + 0.2 for i in range(3)], ["a) control", "b) half + master", "c) 10 % + master\nper waypoint"])
        ax.set(ylabel=f"{label} − 2-UAV flight [s]")
        ax.grid(alpha=0.3, axis="y")
        ax.legend()
    fig.suptitle("Fig. 6.5: flight and wait overhead against a 2-UAV flight")
    save(fig, out, "fig6_5.png")


# Fig. 6.6: 2, 3, 4 groups, split (master fails) or connected, against a 13-UAV linear control.
def fig6_6(runs: Path, out: Path, workers: int) -> None:
    jobs = {}
    for g in (2, 3, 4):
        split = load_yaml(SCENARIOS / f"split_13_g{g}.yaml")
        jobs[f"g{g}_split"] = split
        connected = copy.deepcopy(split)
        connected["name"] += "_connected"
        connected["faults"] = []
        jobs[f"g{g}_connected"] = connected
    control = load_yaml(SCENARIOS / "split_13_g2.yaml")
    control["name"] = "muscop_split_13_control"
    control["modules"][0]["params"].update({"air_shape": "linear", "air_groups": 1})
    control["faults"] = []
    jobs["control"] = control
    res = run_all(jobs, runs / "fig6_6", workers)
    ref = muscop(res["control"])
    rows = []
    for g in (2, 3, 4):
        for kind in ("split", "connected"):
            r = res[f"g{g}_{kind}"]
            m = muscop(r)
            sub_of = {u: s["master"] for s in m["sub_swarms"] for u in s["uavs"]}
            arrivals = {}
            for e in swarmsim.load(runs / "fig6_6" / f"g{g}_{kind}").events.itertuples():
                if e.kind == "muscop_waypoint_reached" and int(e.uav) in sub_of:
                    key = (int(e.waypoint), sub_of[int(e.uav)])
                    arrivals[key] = min(arrivals.get(key, 1e18), e.t_s)
            for wp in range(4):
                times = [t for (w, _), t in arrivals.items() if w == wp]
                rows.append({"groups": g, "kind": kind, "waypoint": wp, "sub_swarms": len(m["sub_swarms"]),
                             "wait_diff_s": m["wait_s_mean"][wp] - ref["wait_s_mean"][wp],
                             "flight_diff_s": m["mission_time_s"] - ref["mission_time_s"],
                             "arrival_spread_s": max(times) - min(times)})
    df = pd.DataFrame(rows)
    out.mkdir(parents=True, exist_ok=True)
    df.to_csv(out / "fig6_6.csv", index=False)
    print(df.to_string(index=False))
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for kind, marker in (("split", "o-"), ("connected", "s--")):
        for g in (2, 3, 4):
            d = df[(df.groups == g) & (df.kind == kind)]
            axes[0].plot(d.waypoint, 1000 * d.wait_diff_s, marker, label=f"{g} groups, {kind}")
            axes[1].plot(d.waypoint, 1000 * d.arrival_spread_s, marker, label=f"{g} groups, {kind}")
    axes[0].set(xlabel="waypoint", ylabel="wait − 13-UAV linear control [ms]", title="wait at each waypoint")
    axes[1].set(xlabel="waypoint", ylabel="arrival spread between sub-swarms [ms]",
                title="first arrivals: latest − earliest")
    for ax in axes:
        ax.set_xticks(range(4))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("Fig. 6.6: time differences for 2, 3 and 4 groups at each waypoint")
    save(fig, out, "fig6_6.png")


EXPERIMENTS = {"tables": tables, "fig6_2": fig6_2, "fig6_4": fig6_4, "fig6_5": fig6_5, "fig6_6": fig6_6}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("experiment", choices=[*EXPERIMENTS, "all"])
    p.add_argument("--runs", type=Path, default=ROOT / "runs" / "results" / "muscop")
    p.add_argument("--out", type=Path, default=ROOT / "docs" / "results")
    p.add_argument("--workers", type=int, default=2)
    a = p.parse_args()
    for name, fn in EXPERIMENTS.items():
        if a.experiment in (name, "all"):
            fn(a.runs, a.out, a.workers)


if __name__ == "__main__":
    main()
