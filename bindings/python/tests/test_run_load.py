"""swarmsim.run() and swarmsim.load()."""
import fcntl
import json

import pandas as pd
import pytest

import swarmsim
from conftest import DATA

TRAJECTORY_COLUMNS = ("t_s,uav,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,qw,qx,qy,qz,est_x_m,est_y_m,est_z_m,"
                      "est_vx_mps,est_vy_mps,est_vz_mps,mode,battery_soc,energy_wh").split(",")


def test_run_returns_the_outputs_and_load_reads_them_back(tmp_path):
    r = swarmsim.run(DATA / "heartbeat_tiny.yaml", seed=9, out=tmp_path / "run")
    assert r.status == "completed"
    assert r.run_json["seed"] == 9 and r.scenario["seed"] == 9
    hb = r.metrics["heartbeat"]
    assert hb["heartbeats_sent"] == 30 and hb["delivery_ratio"] == 1.0
    assert r.metrics["events"] == len(r.events)
    assert list(r.events.columns[:5]) == ["t_s", "t_ns", "source", "uav", "kind"]
    assert set(r.events["kind"]) >= {"heartbeat_start", "land_sent", "touchdown"}
    assert list(r.trajectories.columns) == TRAJECTORY_COLUMNS
    assert sorted(r.trajectories["uav"].unique()) == [0, 1, 2]
    assert list(r.radio.columns[:4]) == ["kind", "sender", "receiver", "enqueued"]
    assert list(r.radio["kind"]).count("node") == 3
    assert len(r.links) == 6  # every directed link of 3 UAVs
    assert (r.links["delivery_ratio"] == 1.0).all()  # the ideal channel loses nothing
    assert (r.links["mean_delay_ms"] == 1.0).all()  # its fixed 1 ms latency
    assert r.flat_metrics()["heartbeat.agents.2.sent"] == 10

    back = swarmsim.load(tmp_path / "run")
    assert back.metrics == r.metrics
    pd.testing.assert_frame_equal(back.events, r.events)
    pd.testing.assert_frame_equal(back.trajectories, r.trajectories)


def test_run_takes_a_scenario_dict(tmp_path):
    scenario = {"name": "from_dict", "duration_s": 3, "uavs": {"count": 2},
                "modules": [{"module": "heartbeat", "params": {"takeoff_altitude_m": 2, "hover_s": 0.5}}]}
    r = swarmsim.run(scenario, seed=4, out=tmp_path / "d")
    assert r.run_json["name"] == "from_dict" and r.run_json["uav_count"] == 2


def test_invalid_scenario_raises_with_the_cli_message(tmp_path):
    with pytest.raises(swarmsim.RunError) as err:
        swarmsim.run({"uavs": {"count": 0}}, out=tmp_path / "bad")
    assert err.value.returncode == 2
    assert "uavs.count" in str(err.value)


def test_python_module_needs_a_script(tmp_path):
    with pytest.raises(swarmsim.RunError) as err:
        swarmsim.run({"modules": [{"module": "python", "params": {"args": {"x": 1}}}]}, out=tmp_path / "bad")
    assert "modules[0].params.script" in str(err.value)


def test_load_refuses_a_folder_that_is_not_a_run(tmp_path):
    with pytest.raises(FileNotFoundError):
        swarmsim.load(tmp_path)


def test_flatten():
    assert swarmsim.flatten({"a": {"b": [1, {"c": 2}]}, "d": 3}) == {"a.b.0": 1, "a.b.1.c": 2, "d": 3}


def test_a_running_run_whose_process_died_loads_as_crashed(tmp_path):
    (tmp_path / "run.json").write_text(json.dumps({"status": "running", "sim_time_s": 12.5}))
    (tmp_path / ".lock").write_text("4242\n")
    assert swarmsim.load(tmp_path).status == "crashed"  # nobody holds the lock
    with open(tmp_path / ".lock") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # as `swarmsim run` holds it while it runs
        assert swarmsim.load(tmp_path).status == "running"
    assert swarmsim.load(tmp_path).status == "crashed"
    (tmp_path / ".lock").unlink()
    assert swarmsim.load(tmp_path).status == "crashed"  # a run that never took a lock
    (tmp_path / "run.json").write_text(json.dumps({"status": "completed"}))
    assert swarmsim.load(tmp_path).status == "completed"


def test_a_python_module_that_misses_the_join_deadline_has_said_how_far_it_got(tmp_path):
    (tmp_path / "slow.py").write_text("import time\ntime.sleep(30)\n")
    (tmp_path / "slow.yaml").write_text(
        "name: slow_start\nduration_s: 1\nuavs: {count: 1}\nradio: {model: ideal}\n"
        "cosim: {startup_timeout_s: 2}\n"  # python starts in well under 2 s
        "modules:\n  - module: python\n    name: slow\n    params: {script: slow.py}\n")
    with pytest.raises(swarmsim.RunError) as e:
        swarmsim.run(tmp_path / "slow.yaml", out=tmp_path / "out", timeout_s=60)
    assert "slow did not join the bus within 2.0 s (cosim.startup_timeout_s" in str(e.value)
    log = (tmp_path / "out" / "logs" / "slow.log").read_text()
    assert log.startswith("swarmsim.module: slow: loading ")
    assert e.value.result.status == "failed"
