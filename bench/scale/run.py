#!/usr/bin/env python3
"""The cost curve of a swarmsim run against the swarm's size.

Runs one scenario per combination of swarm size N, grid (dense: 10 m, sparse: 50 m
between UAVs), module (heartbeat: 64 B at 5 Hz; muscop: the thesis mission) and radio
(range: the `range` channel; dcf_80211: the 802.11 model, defaults) through
`swarmsim run` in a private network namespace, and writes one row per run to
OUT/scale.csv: simulated time, wall time and real-time factor (run.json's), the wall
time of the whole command, each participant's busy time and peak resident memory
(VmHWM), the run's peak total resident memory, receptions, receptions per wall second
and neighbours per UAV (receptions per frame sent). With --figure, a PNG of the
real-time factor and the run's peak memory against N.

Usage (after make build; .venv/bin/python for --figure):
  bench/scale/run.py [--counts 10 100 300 1000 3000 10000] [--grids dense sparse]
                     [--modules heartbeat muscop] [--radios range dcf_80211]
                     [--duration-s 60] [--range-m 110] [--out DIR] [--figure FILE]
A size the scenario schema refuses (uavs.count) is reported as `refused`, with the
validator's message, and the curve goes on.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
GRID_SPACING_M = {"dense": 10, "sparse": 50}
# The thesis's mission (Fabra, "Coordinated UAV swarm missions", MUSCOP chapter): four
# waypoints, 1.1 km, flown at 10 m/s, 30 m up.
MUSCOP_WAYPOINTS = [(0, 0), (0, 300), (150, 600), (0, 900)]


def scenario_text(n, grid, module, radio, duration_s, range_m):
    lines = [
        f"# bench/scale: {n} UAVs, {grid} grid, {module}, {radio}",
        f"name: scale_{module}_{radio}_{grid}_{n}",
        "seed: 7",
        f"duration_s: {duration_s}",
        "cosim: {timeout_s: 600}",
        f"uavs: {{count: {n}, layout: grid, spacing_m: {GRID_SPACING_M[grid]}}}",
        "outputs: {trajectory_rate_hz: 1}",
    ]
    if radio == "range":
        lines.append(f"radio: {{model: range, range: {{range_m: {range_m}}}}}")
    else:
        lines.append("radio: {model: dcf_80211}")
    lines.append("modules:")
    if module == "heartbeat":
        lines.append("  - module: heartbeat")
        lines.append("    params: {takeoff_altitude_m: 10, period_ms: 200, payload_bytes: 64, "
                     "hover_s: 1000000}")
    else:
        lines.append("  - module: muscop")
        lines.append("    params:")
        lines.append("      start: ground")
        lines.append("      speed_mps: 10")
        lines.append("      waypoints:")
        for east, north in MUSCOP_WAYPOINTS:
            lines.append(f"        - {{east_m: {east}, north_m: {north}, up_m: 30}}")
    return "\n".join(lines) + "\n"


def peak_memory_mb(rss_file):
    """Peak VmHWM [MB] per program, and the peak of the run's total resident memory (the
    sum over its processes at one sample), from bench/sample_rss.py's samples."""
    peak, total = {}, {}
    if rss_file.exists():
        for line in rss_file.read_text().splitlines():
            when, program, rss, hwm = line.split()
            peak[program] = max(peak.get(program, 0.0), float(hwm))
            total[when] = total.get(when, 0.0) + float(rss)
    return peak, max(total.values(), default=0.0)


def run_one(swarmsim, work, n, grid, module, radio, args):
    name = f"{module}_{radio}_{grid}_{n}"
    scenario = work / f"{name}.yaml"
    scenario.write_text(scenario_text(n, grid, module, radio, args.duration_s, args.range_m))
    row = {"uavs": n, "grid": grid, "module": module, "radio": radio}
    check = subprocess.run([swarmsim, "validate", str(scenario)], capture_output=True, text=True)
    if check.returncode != 0:
        row["status"] = "refused"
        row["note"] = (check.stderr or check.stdout).strip().splitlines()[-1]
        return row
    out = work / name
    rss = work / f"{name}.rss"
    start = time.monotonic()
    done = subprocess.run(
        [sys.executable, str(ROOT / "bench/sample_rss.py"), str(rss),
         str(ROOT / "tests/netns-exec.sh"), swarmsim, "run", str(scenario), "--quiet",
         "--out", str(out)],
        capture_output=True, text=True)
    row["process_wall_s"] = round(time.monotonic() - start, 2)
    report = json.loads((out / "run.json").read_text()) if (out / "run.json").exists() else {}
    row["status"] = report.get("status", f"exit {done.returncode}")
    if done.returncode != 0:
        row["note"] = (done.stderr.strip().splitlines() or [""])[-1]
    row["sim_s"] = report.get("sim_time_s", 0.0)
    row["wall_s"] = round(report.get("wall_time_s", 0.0), 2)  # the coordinator's, from start-up on
    row["real_time_factor"] = round(report.get("real_time_factor", 0.0), 3)
    for p in report.get("participants", []):
        row[f"busy_s.{p['name']}"] = round(p["busy_s"], 2)
    peak, total_mb = peak_memory_mb(rss)
    row["peak_total_mb"] = round(total_mb, 1)
    for program, mb in peak.items():
        row[f"peak_mb.{program}"] = round(mb, 1)
    netsim = report.get("metrics", {}).get("netsim", {})
    receptions = netsim.get("receptions", 0)
    row["receptions"] = receptions
    row["receptions_per_wall_s"] = round(receptions / row["wall_s"]) if row["wall_s"] > 0 else ""
    sent = netsim.get("frames_sent", 0)
    row["neighbours_per_uav"] = round(receptions / sent, 1) if sent else ""
    return row


def write_figure(rows, path):
    try:
        import matplotlib
    except ImportError:
        sys.exit("bench/scale/run.py: --figure needs matplotlib: run it with .venv/bin/python "
                 "(make setup installs it there)")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax_rtf, ax_mem) = plt.subplots(1, 2, figsize=(11, 4.2))
    series = sorted({(r["module"], r["radio"], r["grid"]) for r in rows})
    for key in series:
        done = [r for r in rows if (r["module"], r["radio"], r["grid"]) == key
                and r["status"] == "completed"]
        if not done:
            continue
        label = " ".join(key)
        ns = [r["uavs"] for r in done]
        ax_rtf.plot(ns, [r["real_time_factor"] for r in done], "o-", label=label)
        ax_mem.plot(ns, [r["peak_total_mb"] for r in done], "o-", label=label)
    for ax, title in ((ax_rtf, "real-time factor (sim s / wall s)"),
                      (ax_mem, "peak resident memory of the whole run [MB]")):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("UAVs")
        ax.set_title(title, fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
    ax_rtf.axhline(1.0, color="grey", linewidth=0.8)
    ax_rtf.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--counts", type=int, nargs="+", default=[10, 100, 300, 1000, 3000, 10000])
    parser.add_argument("--grids", nargs="+", choices=sorted(GRID_SPACING_M),
                        default=["dense", "sparse"])
    parser.add_argument("--modules", nargs="+", choices=["heartbeat", "muscop"],
                        default=["heartbeat", "muscop"])
    parser.add_argument("--radios", nargs="+", choices=["range", "dcf_80211"],
                        default=["range", "dcf_80211"])
    parser.add_argument("--duration-s", type=float, default=60.0, help="simulated time of a run")
    parser.add_argument("--range-m", type=float, default=110.0,
                        help="range of the `range` channel (110 m: about dcf_80211's default)")
    parser.add_argument("--out", type=Path, default=Path("bench-scale"),
                        help="folder for the runs and scale.csv (default ./bench-scale)")
    parser.add_argument("--figure", type=Path, help="write the figure to this PNG")
    parser.add_argument("--keep-runs", action="store_true",
                        help="keep every run's outputs (default: only run.json and scale.csv)")
    args = parser.parse_args()
    swarmsim = os.environ.get("SWARMSIM", str(ROOT / "build/bin/swarmsim"))
    args.out.mkdir(parents=True, exist_ok=True)
    with open("/proc/loadavg") as f:
        load = " ".join(f.read().split()[:3])
    print(f"# {os.cpu_count()} cores, load {load}; outputs in {args.out}", flush=True)
    rows = []
    for module in args.modules:
        for radio in args.radios:
            for grid in args.grids:
                for n in args.counts:
                    row = run_one(swarmsim, args.out, n, grid, module, radio, args)
                    rows.append(row)
                    busy = " ".join(f"{k[7:]} {v} s" for k, v in row.items() if k.startswith("busy_s."))
                    mem = " ".join(f"{k[8:]} {v} MB" for k, v in row.items() if k.startswith("peak_mb."))
                    print(f"{module:9s} {radio:9s} {grid:6s} {n:>6} UAVs  {row['status']:9s} "
                          f"rtf {row.get('real_time_factor', '-')}  wall {row.get('wall_s', '-')} s  "
                          f"busy: {busy}  peak: {mem}  rx/s {row.get('receptions_per_wall_s', '-')}  "
                          f"nbrs {row.get('neighbours_per_uav', '-')} {row.get('note', '')}",
                          flush=True)
                    if not args.keep_runs:
                        run_dir = args.out / f"{module}_{radio}_{grid}_{n}"
                        for f in sorted(run_dir.rglob("*"), reverse=True) if run_dir.exists() else []:
                            if f.name != "run.json":
                                f.unlink() if f.is_file() or f.is_symlink() else f.rmdir()
    keys = []
    for row in rows:
        keys += [k for k in row if k not in keys]
    with open(args.out / "scale.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=keys)
        writer.writeheader()
        writer.writerows(rows)
    if args.figure:
        write_figure(rows, args.figure)
        print(f"figure: {args.figure}")


if __name__ == "__main__":
    main()
