#!/usr/bin/env python3
"""MUSCOP overhead of a run against its failure-free control run (thesis Tables 6.1-6.3).

Usage: scripts/muscop_overhead.py CONTROL_RUN_DIR RUN_DIR [RUN_DIR...]
Prints, per run, the change of the mean wait at every waypoint and of the mission
time [ms], from run.json -> metrics.muscop.{wait_s_mean, mission_time_s}.
"""
import json
import sys


def muscop_metrics(run_dir):
    with open(f"{run_dir}/run.json") as f:
        return json.load(f)["metrics"]["muscop"]


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    control = muscop_metrics(argv[1])
    waypoints = len(control["wait_s_mean"])
    print("run\t" + "\t".join(f"wp{k} [ms]" for k in range(waypoints)) + "\tmission [ms]")
    for run_dir in argv[2:]:
        m = muscop_metrics(run_dir)
        cells = [f"{1000 * (m['wait_s_mean'][k] - control['wait_s_mean'][k]):.0f}" for k in range(waypoints)]
        mission = 1000 * (m["mission_time_s"] - control["mission_time_s"])
        print(f"{run_dir}\t" + "\t".join(cells) + f"\t{mission:.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
