"""The script side of a Python module: an `Agent` class without its own __init__, a
`summarise` that returns its metrics, and a scenario run by its bare file name."""
import subprocess

import pytest

import swarmsim
from conftest import ROOT

CIRCLE = ROOT / "scenarios" / "python" / "circle.yaml"


@pytest.fixture(scope="module")
def circle(tmp_path_factory):
    # `swarmsim run circle.yaml` in the scenario's folder: a bare file name.
    out = tmp_path_factory.mktemp("circle") / "run"
    proc = subprocess.run([swarmsim.find_cli(), "run", CIRCLE.name, "--out", str(out), "--quiet"],
                          cwd=CIRCLE.parent, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    return swarmsim.load(out)


def test_an_agent_subclass_without_init_gets_its_uav_and_context(circle):
    agents = circle.metrics["circle"]["agents"]
    assert len(agents) == 3 and all(a["landed"] for a in agents)
    assert [a["lap_time_s"] for a in agents] == [12.566] * 3  # 2 pi 8 m / 4 m/s, from context.args
    assert all(a["worst_stray_m"] < 1.5 for a in agents)     # within the GNSS error of the circle


def test_the_dict_summarise_returns_is_added_to_the_module_metrics(circle):
    metrics = circle.metrics["circle"]
    assert metrics["uavs_landed"] == 3
    assert metrics["worst_stray_m"] == max(a["worst_stray_m"] for a in metrics["agents"])


def test_a_summarise_that_returns_no_dict_fails_the_run_naming_it(tmp_path):
    (tmp_path / "bad.py").write_text(
        "from swarmsim.agent import Agent as Base\n"
        "class Agent(Base):\n"
        "    done = True\n"
        "    def step(self, tick, act):\n"
        "        pass\n"
        "def summarise(metrics, context):\n"
        "    return 42\n")
    (tmp_path / "bad.yaml").write_text(
        "name: bad_summarise\nduration_s: 1\nuavs: {count: 1}\nradio: {model: ideal}\n"
        "modules:\n  - module: python\n    params: {script: bad.py}\n")
    with pytest.raises(swarmsim.RunError) as e:
        swarmsim.run(tmp_path / "bad.yaml", out=tmp_path / "out")
    log = (tmp_path / "out" / "logs" / "python.log").read_text()
    assert "summarise() returned int: return a dict of metrics (or None after changing `metrics` in place)" \
        in log + str(e.value)
