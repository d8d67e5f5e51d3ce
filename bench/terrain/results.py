#!/usr/bin/env python3
"""Terrain-following results (thesis §7.3, docs/results-ch7.md "Terrain following").

  bench/terrain/results.py dems                 # write the synthetic DEMs into scenarios/terrain/dems/
  bench/terrain/results.py lookahead rural      # Table 7.3: look-ahead 2..20 m on scenario A
  bench/terrain/results.py lookahead mountain   # Table 7.5: look-ahead 0..10 m on scenario B
  bench/terrain/results.py cost rural           # Table 7.4: with and without the adjustment
  bench/terrain/results.py cost mountain        # Table 7.6
  bench/terrain/results.py profile rural        # Fig. 7.13 data (after `cost rural`): altitude, terrain, v_z at 1 Hz
  bench/terrain/results.py profile mountain     # Fig. 7.14 data (after `cost mountain`)

Runs build/bin/swarmsim (SWARMSIM_BIN to override) on the scenarios of
scenarios/terrain/, two at a time, into runs/terrain/, and writes one CSV per
table into docs/results/ (and prints it). Only the Python standard library.
"""
import concurrent.futures
import csv
import json
import math
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = os.path.join(ROOT, "build", "bin")
SWARMSIM = os.environ.get("SWARMSIM_BIN", os.path.join(BIN, "swarmsim"))
SCENARIOS = os.path.join(ROOT, "scenarios", "terrain")
DEMS = os.path.join(SCENARIOS, "dems")
RUNS = os.path.join(ROOT, "runs", "terrain")
RESULTS = os.path.join(ROOT, "docs", "results")
TERRAINS = {"rural": "rural-hills", "mountain": "mountain"}
LOOK_AHEADS = {"rural": [2, 4, 6, 8, 10, 12, 14, 16, 18, 20], "mountain": [0, 2, 4, 6, 8, 10]}


def dems():
    os.makedirs(DEMS, exist_ok=True)
    for name in TERRAINS.values():
        subprocess.run([os.path.join(BIN, "swarmsim-dem"), name, "-o", os.path.join(DEMS, name + ".asc")], check=True)


def run(scenario, tag, look_ahead_m=None):
    """Runs scenarios/terrain/<scenario>.yaml (look-ahead replaced) into runs/terrain/<tag>."""
    out = os.path.join(RUNS, tag)
    os.makedirs(out, exist_ok=True)
    text = open(os.path.join(SCENARIOS, scenario + ".yaml")).read()
    text = re.sub(r"dem: dems/", "dem: " + DEMS + "/", text)
    if look_ahead_m is not None:
        text, n = re.subn(r"look_ahead_m: [0-9.]+", "look_ahead_m: %g" % look_ahead_m, text)
        assert n == 1, scenario + ": no look_ahead_m to vary"
    path = os.path.join(out, "scenario.yaml")
    open(path, "w").write(text)
    subprocess.run([SWARMSIM, "run", path, "--quiet", "--out", out], check=True)
    return out


def leg(out):
    """The mission leg of UAV 0 (leaving waypoint 0 to reaching the last one) from the
    run's events and truth: time, energy, horizontal and vertical distance."""
    start = end = None
    for line in open(os.path.join(out, "events.jsonl")):
        e = json.loads(line)
        if e["uav"] != 0:
            continue
        if e["kind"] == "muscop_wait_end" and e["waypoint"] == 0:
            start = e["t_s"]
        if e["kind"] == "muscop_waypoint_reached":
            end = e["t_s"]
    rows = [r for r in csv.DictReader(open(os.path.join(out, "trajectories.csv")))
            if r["uav"] == "0" and start <= float(r["t_s"]) <= end]
    horizontal = vertical = 0.0
    for a, b in zip(rows, rows[1:]):
        horizontal += math.hypot(float(b["x_m"]) - float(a["x_m"]), float(b["y_m"]) - float(a["y_m"]))
        vertical += abs(float(b["z_m"]) - float(a["z_m"]))
    return {"time_s": end - start, "energy_wh": float(rows[-1]["energy_wh"]) - float(rows[0]["energy_wh"]),
            "horizontal_m": horizontal, "vertical_m": vertical}


def metrics(out):
    return json.load(open(os.path.join(out, "run.json")))["metrics"]


def write(name, header, rows):
    os.makedirs(RESULTS, exist_ok=True)
    path = os.path.join(RESULTS, name)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    print(open(path).read(), end="")
    print("->", os.path.relpath(path, ROOT))


def lookahead(terrain):
    scenario = terrain + "_tf"
    values = LOOK_AHEADS[terrain]
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        outs = list(pool.map(lambda l: run(scenario, "%s_lookahead_%g" % (terrain, l), l), values))
    rows = []
    for l, out in zip(values, outs):
        m = metrics(out)
        t = m["muscop"]["agents"][0]["terrain"]
        g = leg(out)
        rows.append([l, "%.4f" % t["error_mean_m"], "%.4f" % t["error_sigma_m"], "%.4f" % t["within_5m"],
                     "%.2f" % t["error_max_abs_m"], "%.1f" % g["time_s"], "%.1f" % g["vertical_m"],
                     m["engine"]["crashes"]])
    write("terrain_lookahead_%s.csv" % terrain,
          ["look_ahead_m", "error_mean_m", "error_sigma_m", "within_5m", "error_max_abs_m", "flight_time_s",
           "vertical_distance_m", "crashes"], rows)


def cost(terrain):
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        flat, tf = pool.map(lambda s: run(terrain + "_" + s, terrain + "_cost_" + s), ["flat", "tf"])
    a, b = leg(flat), leg(tf)
    rows = []
    for key, label in [("horizontal_m", "horizontal distance [m]"), ("vertical_m", "vertical distance [m]"),
                       ("time_s", "flight time [s]"), ("energy_wh", "energy consumed [Wh]")]:
        rows.append([label, "%.1f" % a[key], "%.1f" % b[key],
                     "%+.2f%%" % (100.0 * (b[key] / a[key] - 1.0)) if key != "vertical_m" else "-"])
    write("terrain_cost_%s.csv" % terrain, ["figure", "without_adjustment", "with_adjustment", "difference"], rows)
    crashes = [metrics(o)["engine"]["crashes"] for o in (flat, tf)]
    print("crashes without / with:", crashes)


def profile(terrain):
    out = os.path.join(RUNS, terrain + "_cost_tf")
    if not os.path.exists(os.path.join(out, "run.json")):
        sys.exit("profile: run `bench/terrain/results.py cost %s` first" % terrain)
    path = os.path.join(RESULTS, "terrain_profile_%s.csv" % terrain)
    with open(path, "w") as f:
        subprocess.run([os.path.join(BIN, "bench-terrain-profile"), out,
                        os.path.join(DEMS, TERRAINS[terrain] + ".asc")], stdout=f, check=True)
    print("->", os.path.relpath(path, ROOT))


def main(argv):
    if len(argv) == 2 and argv[1] == "dems":
        return dems()
    if len(argv) == 3 and argv[1] == "profile" and argv[2] in TERRAINS:
        return profile(argv[2])
    if len(argv) == 3 and argv[1] in ("lookahead", "cost") and argv[2] in TERRAINS:
        if not os.path.exists(os.path.join(DEMS, TERRAINS[argv[2]] + ".asc")):
            dems()
        return lookahead(argv[2]) if argv[1] == "lookahead" else cost(argv[2])
    sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv)
