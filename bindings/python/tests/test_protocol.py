"""A Python participant against the C++ coordinator, engine, netsim and heartbeat module."""
import filecmp
import subprocess
import sys
import time

import pytest

import swarmsim
from conftest import DATA

OUTPUTS = ["events.jsonl", "trajectories.csv", "radio.csv"]


@pytest.fixture(scope="module")
def observed(tmp_path_factory):
    base = tmp_path_factory.mktemp("observed")
    scenario = DATA / "observed_heartbeat.yaml"
    return (swarmsim.run(scenario, out=base / "a"), swarmsim.run(scenario, out=base / "b"),
            swarmsim.run(scenario, out=base / "lossy", bus_loss=0.05))


def test_python_participant_receives_every_message_in_order(observed):
    a = observed[0]
    obs = a.metrics["observer"]
    steps = a.run_json["steps"]
    assert obs["steps"] == steps
    # One swarm state per step, visible one step later: every one of them arrived.
    assert obs["SWARM_STATE"] == steps - 1
    # Every radio batch and command batch of the C++ heartbeat module arrived.
    assert obs["COMMANDS"] >= 2
    assert obs["RADIO_TX"] > 0
    assert a.metrics["heartbeat"]["delivery_ratio"] == 1.0
    seen = a.events.query("kind == 'observed'")
    assert len(seen) >= 5 and (seen["source"] == "observer").all()


def test_repeat_runs_are_byte_identical(observed):
    a, b, _ = observed
    for name in OUTPUTS:
        assert filecmp.cmp(a.dir / name, b.dir / name, shallow=False), name
    assert a.metrics["observer"] == b.metrics["observer"]


def test_five_percent_bus_loss_changes_nothing(observed):
    a, _, lossy = observed
    for name in OUTPUTS:
        assert filecmp.cmp(a.dir / name, lossy.dir / name, shallow=False), name
    # Same bytes received in the same order, though 5 % of the datagrams were dropped.
    assert lossy.metrics["observer"] == a.metrics["observer"]


def test_python_participant_exits_on_stop(observed):
    for r in observed:
        log = (r.dir / "logs" / "observer.log").read_text()
        assert f"STOP after {r.run_json['steps']} steps" in log, log[-2000:]


def test_participant_gives_up_when_the_coordinator_is_silent(tmp_path):
    scenario = next(iter(sorted((DATA).glob("heartbeat_tiny.yaml"))))
    start = time.monotonic()
    proc = subprocess.run(
        [sys.executable, "-m", "swarmsim.module", str(DATA / "observer.py"), "--lcm-url",
         "udpm://239.255.76.67:7990?ttl=0", "--run-id", "nobody", "--id", "3", "--name", "observer",
         "--scenario", str(scenario), "--out", str(tmp_path), "--module-index", "0",
         "--coordinator-timeout", "1"], capture_output=True, text=True, timeout=30)
    elapsed = time.monotonic() - start
    assert proc.returncode == 1
    assert "swarmsim.module: error: observer: the coordinator has been silent for 1" in proc.stderr
    assert 1.0 <= elapsed < 10


def test_script_errors_fail_the_run_with_the_reason(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text("raise RuntimeError('broken agent script')\n")
    scenario = {"name": "bad_script", "duration_s": 5, "uavs": {"count": 2},
                "modules": [{"module": "python", "params": {"script": str(bad)}}]}
    with pytest.raises(swarmsim.RunError) as err:
        swarmsim.run(scenario, out=tmp_path / "run")
    assert err.value.returncode == 1
    res = err.value.result
    assert res.status == "failed"
    assert res.run_json["failure"]["participant"] == "python"
    assert "broken agent script" in (res.dir / "logs" / "python.log").read_text()
