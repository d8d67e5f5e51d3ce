#!/usr/bin/env python3
"""Vision-landing results (thesis ch. 8, Table 8.3, Figs. 8.6-8.12) from co-simulations.

  bench/results/landing_results.py run [--seeds 30] [--workers 2] [strategy ...]
      runs scenarios/landing/<strategy>.yaml with seeds 1..N through build/bin/swarmsim
      into runs/results/landing/<strategy>/seed_<n>/ (a finished run is kept)
  .venv/bin/python bench/results/landing_results.py plot [--seeds 30]
      docs/results/landing_runs.csv, landing_table8_3.csv and fig8_6.png ... fig8_12.png

Strategies: gps, static (Algorithm 8.1), adaptive (Algorithm 8.2). docs/results-landing.md.
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RUNS = os.path.join(ROOT, "runs", "results", "landing")
DOCS = os.path.join(ROOT, "docs", "results")
STRATEGIES = ["gps", "static", "adaptive"]
LABEL = {"gps": "GPS only", "static": "Algorithm 8.1", "adaptive": "Algorithm 8.2"}


def run_dir(strategy, seed):
    return os.path.join(RUNS, strategy, f"seed_{seed}")


def run_one(strategy, seed):
    out = run_dir(strategy, seed)
    if os.path.exists(os.path.join(out, "run.json")):
        return strategy, seed, 0
    cmd = [os.path.join(ROOT, "build", "bin", "swarmsim"), "run",
           os.path.join(ROOT, "scenarios", "landing", f"{strategy}.yaml"),
           "--seed", str(seed), "--quiet", "--out", out + ".part"]
    code = subprocess.call(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    if code == 0:
        os.replace(out + ".part", out)
    return strategy, seed, code


def command_run(args):
    strategies = args.strategies or STRATEGIES
    unknown = [s for s in strategies if s not in STRATEGIES]
    if unknown:
        sys.exit(f"landing_results.py: unknown strategy {unknown[0]}; one of: {' '.join(STRATEGIES)}")
    jobs = [(s, n) for s in strategies for n in range(1, args.seeds + 1)]
    with concurrent.futures.ThreadPoolExecutor(args.workers) as pool:
        for strategy, seed, code in pool.map(lambda j: run_one(*j), jobs):
            print(f"{strategy} seed {seed}: {'ok' if code == 0 else f'failed ({code})'}", flush=True)


def load(strategy, seed):
    path = os.path.join(run_dir(strategy, seed), "run.json")
    if not os.path.exists(path):
        return None
    metrics = json.load(open(path))["metrics"]
    agent = metrics["landing"]["agents"][0]
    error = metrics["engine"]["landing"]["error_m"][0]
    on_pad = metrics["engine"]["landing"]["on_pad"][0]
    return {"strategy": strategy, "seed": seed, "error_m": error, "on_pad": on_pad, "landed": agent["landed"],
            "landing_time_s": agent["landing_time_s"], "aborted": agent["aborted"],
            "longest_gap_frames": agent["longest_gap_frames"], "frames": agent["frames"],
            "marker_switches": agent["marker_switches"]}


def events(strategy, seed, kind):
    with open(os.path.join(run_dir(strategy, seed), "events.jsonl")) as f:
        return [e for e in map(json.loads, f) if e["kind"] == kind]


def trajectory(strategy, seed):
    rows = csv.DictReader(open(os.path.join(run_dir(strategy, seed), "trajectories.csv")))
    return [{k: float(r[k]) for k in ("t_s", "x_m", "y_m", "z_m")} for r in rows]


def mean(xs):
    return sum(xs) / len(xs) if xs else float("nan")


def command_plot(args):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(DOCS, exist_ok=True)
    rows = [r for s in STRATEGIES for n in range(1, args.seeds + 1) if (r := load(s, n))]
    with open(os.path.join(DOCS, "landing_runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    # Table 8.3: accuracy, landing speed (approach altitude / landing time), maximum altitude,
    # over the runs that landed (aborts and the longest gap over every run); not_landed counts
    # the runs still armed when they ended.
    table = []
    for s in STRATEGIES:
        rs = [r for r in rows if r["strategy"] == s and r["landed"]]
        if not rs:
            continue
        err = [r["error_m"] for r in rs]
        t = [r["landing_time_s"] for r in rs]
        kept = [r for r in rs if not r["aborted"]]
        flown = [r for r in rows if r["strategy"] == s]
        table.append({"strategy": LABEL[s], "runs": len(rs), "not_landed": len(flown) - len(rs),
                      "mean_error_m": round(mean(err), 3),
                      "mean_error_without_aborts_m": round(mean([r["error_m"] for r in kept]), 3),
                      "mean_landing_time_without_aborts_s": round(mean([r["landing_time_s"] for r in kept]), 1),
                      "mean_marker_switches": round(mean([r["marker_switches"] for r in rs]), 1),
                      "min_error_m": round(min(err), 3),
                      "max_error_m": round(max(err), 3), "on_pad": sum(bool(r["on_pad"]) for r in rs),
                      "mean_landing_time_s": round(mean(t), 1),
                      "landing_speed_mps": round(20.0 / mean(t), 3),
                      "aborts": sum(r["aborted"] for r in flown),
                      "max_longest_gap_frames": max(r["longest_gap_frames"] for r in flown)})
    with open(os.path.join(DOCS, "landing_table8_3.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(table[0].keys()))
        w.writeheader()
        w.writerows(table)
    for t in table:
        print(t)

    # Fig. 8.5/8.6: landing offsets and their distribution per strategy.
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for s, marker in zip(STRATEGIES, "o^s"):
        rs = [r for r in rows if r["strategy"] == s and r["landed"]]
        ax[1].plot([r["seed"] for r in rs], [r["error_m"] for r in rs], marker, label=LABEL[s])
        ends = []
        for r in rs:
            traj = trajectory(s, r["seed"])
            ends.append((traj[-1]["x_m"], traj[-1]["y_m"]))
        ax[0].plot([e[0] for e in ends], [e[1] for e in ends], marker, label=LABEL[s], ms=4)
    ax[0].set_aspect("equal")
    ax[0].set_xlabel("east of the pad [m]")
    ax[0].set_ylabel("north of the pad [m]")
    ax[0].set_title("Fig. 8.5: landing positions")
    ax[1].set_yscale("log")
    ax[1].set_xlabel("seed")
    ax[1].set_ylabel("horizontal landing error [m]")
    ax[1].set_title("Fig. 8.6: landing offset, GPS vs vision")
    ax[1].legend()
    fig.tight_layout()
    fig.savefig(os.path.join(DOCS, "fig8_6.png"), dpi=110)

    def frame_events(s):
        # The seed with the longest blind run, as the thesis shows its worst flight.
        rs = [r for r in rows if r["strategy"] == s]
        if not rs:
            return None, []
        worst = max(rs, key=lambda r: (r["longest_gap_frames"], -r["seed"]))
        return worst["seed"], events(s, worst["seed"], "landing_frame")

    # Figs. 8.7 / 8.11: consecutive frames without the pad, vs time since the first detection.
    for s, name in (("static", "fig8_7.png"), ("adaptive", "fig8_11.png")):
        seed, ev = frame_events(s)
        if not ev:
            continue
        t0 = ev[0]["frame_ns"] * 1e-9
        gap, ts, gaps = 0, [], []
        for e in ev:
            gap = 0 if e["seen"] else gap + 1
            ts.append(e["frame_ns"] * 1e-9 - t0)
            gaps.append(gap)
        fig, ax = plt.subplots(figsize=(7, 3.5))
        ax.plot(ts, gaps)
        ax.set_xlabel("time since the vision stage began [s]")
        ax.set_ylabel("consecutive frames without the pad")
        ax.set_title(f"{'Fig. 8.7' if s == 'static' else 'Fig. 8.11'}: {LABEL[s]} (seed {seed}, worst of the runs)")
        fig.tight_layout()
        fig.savefig(os.path.join(DOCS, name), dpi=110)

    # Figs. 8.8 / 8.12: displacement (truth x, y, z) during the landing.
    for s, name in (("static", "fig8_8.png"), ("adaptive", "fig8_12.png")):
        if not any(r["strategy"] == s for r in rows):
            continue
        start = events(s, 1, "landing_start")[0]["t_s"]
        traj = [r for r in trajectory(s, 1) if r["t_s"] >= start]
        fig, ax = plt.subplots(figsize=(7, 3.5))
        for k, label in (("x_m", "x (east)"), ("y_m", "y (north)"), ("z_m", "z (altitude)")):
            ax.plot([r["t_s"] - start for r in traj], [r[k] for r in traj], label=label)
        ax.set_xlabel("time since the approach ended [s]")
        ax.set_ylabel("position [m] (truth, pad at 0, 0)")
        ax.set_title(f"{'Fig. 8.8' if s == 'static' else 'Fig. 8.12'}: displacement, {LABEL[s]} (seed 1)")
        ax.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(DOCS, name), dpi=110)

    # Fig. 8.9: beta_x, beta_y against alpha, Algorithm 8.1; Fig. 8.10: estimated x, y of the pad.
    if any(r["strategy"] == "static" for r in rows):
        ev = [e for e in events("static", 1, "landing_frame") if e["seen"]]
        t0 = ev[0]["frame_ns"] * 1e-9
        ts = [e["frame_ns"] * 1e-9 - t0 for e in ev]
        bx = [math.degrees(math.atan(abs(e["x_m"]) / e["z_m"])) for e in ev]
        by = [math.degrees(math.atan(abs(e["y_m"]) / e["z_m"])) for e in ev]
        alpha = [20.0 if e["z_m"] > 13.0 else 10.0 for e in ev]
        fig, ax = plt.subplots(figsize=(7, 3.5))
        ax.plot(ts, bx, label="beta_x")
        ax.plot(ts, by, label="beta_y")
        ax.plot(ts, alpha, "k--", label="alpha")
        ax.set_xlabel("time since the first detection [s]")
        ax.set_ylabel("angle [deg]")
        ax.set_title("Fig. 8.9: beta_x, beta_y vs alpha, Algorithm 8.1 (seed 1)")
        ax.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(DOCS, "fig8_9.png"), dpi=110)
        fig, ax = plt.subplots(figsize=(5, 4))
        ax.boxplot([[e["x_m"] for e in ev], [e["y_m"] for e in ev]])
        ax.set_xticks([1, 2], ["x (east)", "y (north)"])
        ax.set_ylabel("pad offset estimated by vision [m]")
        ax.set_title("Fig. 8.10: estimated x, y of the pad (8.1, seed 1)")
        fig.tight_layout()
        fig.savefig(os.path.join(DOCS, "fig8_10.png"), dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run")
    r.add_argument("--seeds", type=int, default=30)
    r.add_argument("--workers", type=int, default=2)
    r.add_argument("strategies", nargs="*", default=[], help="some of: " + " ".join(STRATEGIES))
    p = sub.add_parser("plot")
    p.add_argument("--seeds", type=int, default=30)
    args = parser.parse_args()
    command_run(args) if args.command == "run" else command_plot(args)


if __name__ == "__main__":
    sys.exit(main())
