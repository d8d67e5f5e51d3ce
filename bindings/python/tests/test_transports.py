"""A run is the same on either bus: shared memory and LCM write byte-identical outputs,
for Python agents (the C++ agent host) and for a raw Python participant alike."""
import filecmp

import pytest
import yaml

import swarmsim
from conftest import DATA, ROOT

# What legitimately differs between the two runs of a pair, and why:
# - logs/: each process's stderr (timings of the coordinator, process details);
# - in run.json: wall_time_s, real_time_factor and participants[].busy_s are wall-clock,
#   run_id is drawn per run, bus names the transport, cpus is the scheduler's placement;
# - in scenario.resolved.yaml: cosim.transport records the transport asked for.
# Everything else is compared byte for byte (the two JSON/YAML files key by key).
RUN_JSON_NOT_COMPARED = {"wall_time_s", "real_time_factor", "run_id", "bus", "cpus"}


def outputs(result):
    return sorted(p.relative_to(result.dir) for p in result.dir.rglob("*")
                  if p.is_file() and p.relative_to(result.dir).parts[0] != "logs")


def comparable_run_json(result):
    j = {k: v for k, v in result.run_json.items() if k not in RUN_JSON_NOT_COMPARED}
    j["participants"] = [{k: v for k, v in p.items() if k != "busy_s"} for p in j["participants"]]
    return j


def comparable_resolved(result):
    resolved = yaml.safe_load((result.dir / "scenario.resolved.yaml").read_text())
    assert resolved["cosim"].pop("transport") in ("shm", "lcm")
    return resolved


@pytest.mark.parametrize("scenario", [ROOT / "scenarios" / "python_waypoints.yaml",
                                      DATA / "observed_heartbeat.yaml"], ids=["agents", "raw_model"])
def test_shared_memory_and_lcm_write_the_same_outputs(scenario, tmp_path):
    shm = swarmsim.run(scenario, out=tmp_path / "shm", transport="shm")
    lcm = swarmsim.run(scenario, out=tmp_path / "lcm", transport="lcm")
    assert shm.run_json["bus"].startswith("shm://")
    assert lcm.run_json["bus"].startswith("udpm://")
    files = outputs(shm)
    assert files == outputs(lcm)
    assert {"events.jsonl", "trajectories.csv", "radio.csv", "run.json"} <= {str(f) for f in files}
    for f in files:
        if str(f) in ("run.json", "scenario.resolved.yaml"):
            continue
        assert filecmp.cmp(shm.dir / f, lcm.dir / f, shallow=False), f
    assert comparable_run_json(shm) == comparable_run_json(lcm)
    assert comparable_resolved(shm) == comparable_resolved(lcm)
    # Python participants really took part, on each bus.
    assert shm.metrics == lcm.metrics and len(shm.events) > 0


def test_auto_is_shared_memory_with_a_python_module(waypoints_run):
    assert waypoints_run.run_json["bus"].startswith("shm://")
