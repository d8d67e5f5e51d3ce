"""The worked example: bindings/python/examples/waypoints.py in scenarios/python_waypoints.yaml."""
import filecmp

import numpy as np

import swarmsim
from conftest import ROOT

SCENARIO = ROOT / "scenarios" / "python_waypoints.yaml"


def test_example_is_about_fifty_lines():
    code = [l for l in (ROOT / "bindings/python/examples/waypoints.py").read_text().splitlines()
            if l.strip() and not l.strip().startswith("#")]
    assert len(code) <= 70  # docstring included


def test_repeat_runs_are_byte_identical(waypoints_run, tmp_path):
    again = swarmsim.run(SCENARIO, out=tmp_path / "b")
    for name in ["events.jsonl", "trajectories.csv", "radio.csv"]:
        assert filecmp.cmp(waypoints_run.dir / name, again.dir / name, shallow=False), name


def test_bus_loss_leaves_the_mission_unchanged(waypoints_run, tmp_path):
    lossy = swarmsim.run(SCENARIO, out=tmp_path / "lossy", bus_loss=0.05)
    for name in ["events.jsonl", "trajectories.csv"]:
        assert filecmp.cmp(waypoints_run.dir / name, lossy.dir / name, shallow=False), name


def test_every_uav_reaches_every_waypoint_and_waits_for_the_others(waypoints_run):
    r = waypoints_run
    args = r.scenario["modules"][0]["params"]["args"]
    n = r.scenario["uavs"]["count"]
    ev = r.events
    reached = ev.query("kind == 'waypoint_reached'")
    for uav in range(n):
        assert list(reached.query("uav == @uav")["waypoint"]) == [0, 1, 2, 3], uav
    # The formation waits at each corner: nobody reaches w+1 before everyone reached w.
    times = reached.groupby("waypoint")["t_s"]
    for w in range(3):
        assert times.max()[w] < times.min()[w + 1]
    # Checked on the ground truth, not on the agents' word: each UAV passes within 1.5 m
    # of its formation slot (ground offset + corner) at every corner, then lands.
    tr = r.trajectories
    side, alt = args["side_m"], args["altitude_m"]
    corners = [(side, 0), (side, side), (0, side), (0, 0)]
    for uav, g in tr.groupby("uav"):
        start = g.iloc[0]
        xyz = g[["x_m", "y_m", "z_m"]].to_numpy()
        for cx, cy in corners:
            slot = np.array([start.x_m + cx, start.y_m + cy, alt])
            assert np.linalg.norm(xyz - slot, axis=1).min() < 1.5, (uav, cx, cy)
        assert g.iloc[-1].z_m < 0.3  # back on the ground (the body rests 0.25 m above it)
    assert len(ev.query("kind == 'touchdown'")) == n
    assert r.run_json["ended_early"] is True
    assert [a["waypoints_reached"] for a in r.metrics["waypoints"]["agents"]] == [[0, 1, 2, 3]] * n
