"""Shared fixtures: the source tree, the C++ CLI, and runs reused by several tests."""
import os
import sys
from pathlib import Path

import pytest

import swarmsim

ROOT = Path(__file__).resolve().parents[3]
DATA = Path(__file__).resolve().parent / "data"


def cli() -> str:
    path = swarmsim.find_cli()
    assert Path(path).is_file(), f"the swarmsim CLI {path} is not built"
    return path


@pytest.fixture(scope="session", autouse=True)
def _environment():
    # Python modules of every run use this interpreter (the venv with the package).
    os.environ.setdefault("SWARMSIM_PYTHON", sys.executable)
    cli()


@pytest.fixture(scope="session")
def waypoints_run(tmp_path_factory):
    """scenarios/python_waypoints.yaml, run once for the tests that only read it."""
    return swarmsim.run(ROOT / "scenarios" / "python_waypoints.yaml", out=tmp_path_factory.mktemp("wp") / "a")


@pytest.fixture(scope="session")
def heartbeat_small(tmp_path_factory):
    """A tiny heartbeat scenario file (3 UAVs, ~5 s), for sweeps."""
    return DATA / "heartbeat_tiny.yaml"
