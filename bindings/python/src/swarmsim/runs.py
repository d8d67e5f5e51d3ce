"""Running scenarios and reading their outputs (docs/outputs.md) from Python.

    r = swarmsim.run("scenarios/quickstart.yaml", seed=3, out="runs/qs3")
    r.metrics["heartbeat"]["delivery_ratio"]; r.events; r.trajectories; r.radio
    r = swarmsim.load("runs/qs3")

Both call or read what the C++ `swarmsim` CLI writes; the CLI is found as
$SWARMSIM_BIN (the executable), else build/bin/swarmsim of the source tree
this package was installed from, else `swarmsim` on PATH.
"""
from __future__ import annotations

import fcntl
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING, Any, Dict, Optional, Union

import yaml

if TYPE_CHECKING:
    import pandas as pd  # imported where used: sweep workers start without it

PathLike = Union[str, os.PathLike]

# bindings/python/src/swarmsim/runs.py -> the source tree
_SOURCE_TREE = Path(__file__).resolve().parents[4]


class RunError(RuntimeError):
    """A run did not complete; `result` holds what it wrote, `returncode` the CLI's status."""

    def __init__(self, message: str, returncode: int, result: Optional["Result"]):
        super().__init__(message)
        self.returncode = returncode
        self.result = result


def source_tree() -> Optional[Path]:
    """The swarmsim source tree this package comes from (editable or in-tree installs), if any."""
    env = os.environ.get("SWARMSIM_SOURCE_DIR")
    if env:
        return Path(env)
    for tree in (_SOURCE_TREE, Path(sys.prefix).parent):  # editable install; a venv inside the tree
        if (tree / "interface" / "lcmtypes").is_dir():
            return tree
    return None


def find_cli() -> str:
    """The `swarmsim` executable: $SWARMSIM_BIN, build/bin/swarmsim of the source tree, or PATH."""
    env = os.environ.get("SWARMSIM_BIN")
    if env:
        return env
    tree = source_tree()
    if tree is not None and (tree / "build" / "bin" / "swarmsim").is_file():
        return str(tree / "build" / "bin" / "swarmsim")
    found = shutil.which("swarmsim")
    if found:
        return found
    raise FileNotFoundError("cannot find the swarmsim CLI: set SWARMSIM_BIN or build the C++ tree "
                            "(cmake --preset release && cmake --build --preset release)")


def _flatten(prefix: str, value: Any, out: Dict[str, Any]) -> None:
    if isinstance(value, dict):
        for k, v in value.items():
            _flatten(f"{prefix}.{k}" if prefix else str(k), v, out)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            _flatten(f"{prefix}.{i}", v, out)
    else:
        out[prefix] = value


def flatten(value: Dict[str, Any]) -> Dict[str, Any]:
    """{"a": {"b": [1, 2]}} -> {"a.b.0": 1, "a.b.1": 2}."""
    out: Dict[str, Any] = {}
    _flatten("", value, out)
    return out


def load_yaml(text: Any) -> Any:
    """`text` (a string or an open file) parsed as yaml.safe_load does, with libyaml's C
    loader when PyYAML has it: a resolved scenario of megabytes loads several times faster."""
    return yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))


def _held(lock: Path) -> bool:
    """Whether a live process holds the run's lock `lock` (OUT/.lock, flock(2))."""
    try:
        fd = os.open(lock, os.O_RDONLY | os.O_CLOEXEC)
    except OSError:
        return False
    try:
        fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
        return False
    except BlockingIOError:
        return True
    finally:
        os.close(fd)  # also releases the shared lock, if it was taken


def run_status(run_dir: PathLike, run_json: Optional[Dict[str, Any]]) -> str:
    """The status of the run in `run_dir` whose run.json is `run_json`: run.json's `status`,
    except `crashed` for a run.json still `running` whose process died (its lock is free),
    and `missing` without a run.json."""
    status = (run_json or {}).get("status", "missing")
    if status == "running" and not _held(Path(run_dir) / ".lock"):
        return "crashed"
    return status


class Result:
    """A run's outputs, read lazily from its folder."""

    def __init__(self, run_dir: PathLike):
        self.dir = Path(run_dir)
        self._cache: Dict[str, Any] = {}

    def __repr__(self) -> str:
        return f"Result({str(self.dir)!r}, status={self.status!r})"

    @property
    def run_json(self) -> Dict[str, Any]:
        """run.json as a dict (re-read on every access: it changes while a run goes)."""
        with open(self.dir / "run.json") as f:
            return json.load(f)

    @property
    def status(self) -> str:
        """`running`, `completed`, `failed`, `interrupted`, `crashed` (run.json says
        `running` but the run's process is gone: killed, or the machine stopped), or
        `missing` (no run.json)."""
        try:
            return run_status(self.dir, self.run_json)
        except (OSError, ValueError):
            return "missing"

    @property
    def metrics(self) -> Dict[str, Any]:
        """run.json's `metrics`: `events` and one object per participant."""
        return self.run_json.get("metrics", {})

    @property
    def scenario(self) -> Dict[str, Any]:
        """scenario.resolved.yaml, every default filled in."""
        if "scenario" not in self._cache:
            with open(self.dir / "scenario.resolved.yaml") as f:
                self._cache["scenario"] = load_yaml(f)
        return self._cache["scenario"]

    @property
    def events(self) -> pd.DataFrame:
        """events.jsonl: one row per event (t_s, t_ns, source, uav, kind, then the event's fields)."""
        if "events" not in self._cache:
            import pandas as pd
            path = self.dir / "events.jsonl"
            rows = []
            if path.exists():
                with open(path) as f:
                    rows = [json.loads(line) for line in f if line.strip()]
            df = pd.DataFrame(rows)
            if df.empty:
                df = pd.DataFrame(columns=["t_s", "t_ns", "source", "uav", "kind"])
            self._cache["events"] = df
        return self._cache["events"]

    def _csv(self, name: str) -> pd.DataFrame:
        if name not in self._cache:
            import pandas as pd
            path = self.dir / name
            self._cache[name] = pd.read_csv(path) if path.exists() and path.stat().st_size else pd.DataFrame()
        return self._cache[name]

    @property
    def trajectories(self) -> pd.DataFrame:
        """trajectories.csv: truth and estimate per UAV and sample."""
        return self._csv("trajectories.csv")

    @property
    def radio(self) -> pd.DataFrame:
        """radio.csv as written (node and link rows; columns in docs/outputs.md)."""
        return self._csv("radio.csv")

    @property
    def links(self) -> pd.DataFrame:
        """The link rows of radio.csv, with `src`, `dst`, `heard` (delivered + every loss at the
        receiver), `delivery_ratio` and `mean_delay_ms` (queueing + access + airtime + propagation)."""
        radio = self.radio
        if radio.empty:
            return radio
        links = radio[radio["kind"] == "link"].rename(columns={"sender": "src", "receiver": "dst"}).copy()
        losses = ["lost_range", "lost_sinr", "lost_rx_busy_tx", "lost_radio_off"]
        links["heard"] = links["delivered"] + links[losses].sum(axis=1)
        links["delivery_ratio"] = links["delivered"] / links["heard"].where(links["heard"] > 0)
        parts = ["mean_queueing_us", "mean_access_us", "mean_airtime_us", "mean_propagation_us"]
        links["mean_delay_ms"] = links[parts].sum(axis=1, min_count=len(parts)) / 1000.0
        return links.reset_index(drop=True)

    def flat_metrics(self) -> Dict[str, Any]:
        """Metrics flattened to dotted keys ("heartbeat.delivery_ratio", "heartbeat.agents.0.sent")."""
        return flatten(self.metrics)


def load(run_dir: PathLike) -> Result:
    """The outputs of a finished (or failed) run in `run_dir`."""
    path = Path(run_dir)
    if not (path / "run.json").exists():
        raise FileNotFoundError(f"{path} holds no run.json: not a swarmsim run folder")
    return Result(path)


def _scenario_file(scenario: Union[PathLike, Dict[str, Any]], out: Path) -> str:
    if isinstance(scenario, dict):
        out.mkdir(parents=True, exist_ok=True)
        path = out / "scenario.input.yaml"
        with open(path, "w") as f:
            yaml.safe_dump(scenario, f, sort_keys=False)
        return str(path)
    return str(scenario)


def run(scenario: Union[PathLike, Dict[str, Any]], seed: Optional[int] = None, out: Optional[PathLike] = None,
        *, bus_loss: float = 0.0, transport: Optional[str] = None, check: bool = True,
        timeout_s: Optional[float] = None, quiet: bool = True,
        env: Optional[Dict[str, str]] = None) -> Result:
    """Runs `scenario` (a YAML path, or a dict written to out/scenario.input.yaml) with the C++ CLI.

    `seed` overrides the scenario's seed; `out` is the output folder (default: a new
    temporary folder); `transport` ("auto", "shm" or "lcm") overrides `cosim.transport`. With `check` (the default) a run that does not complete raises
    RunError, whose `.result` still reads what was written. Python modules of the
    scenario run with this interpreter unless $SWARMSIM_PYTHON says otherwise.
    """
    out_dir = Path(out) if out is not None else Path(tempfile.mkdtemp(prefix="swarmsim-run-"))
    path = _scenario_file(scenario, out_dir)
    cmd = [find_cli(), "run", path, "--out", str(out_dir)]
    if seed is not None:
        cmd += ["--seed", str(int(seed))]
    if bus_loss:
        cmd += ["--bus-loss", str(bus_loss)]
    if transport is not None:
        cmd += ["--transport", str(transport)]
    if quiet:
        cmd.append("--quiet")
    full_env = dict(os.environ)
    full_env.setdefault("SWARMSIM_PYTHON", sys.executable)
    if env:
        full_env.update(env)
    proc = subprocess.run(cmd, env=full_env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          timeout=timeout_s)
    result = Result(out_dir) if (out_dir / "run.json").exists() else None
    if check and proc.returncode != 0:
        raise RunError(f"swarmsim run {path} exited with {proc.returncode}: {proc.stderr.strip()}",
                       proc.returncode, result)
    if result is None:
        raise RunError(f"swarmsim run {path} wrote no run.json: {proc.stderr.strip()}", proc.returncode, None)
    return result
