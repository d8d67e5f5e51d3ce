"""Parameter sweeps: a base scenario, parameter grids over dotted keys, a seed list.

    # sweep.yaml
    base: ../scenarios/quickstart.yaml      # relative to this file
    out: runs/period_sweep                  # relative to this file; default: runs/<file stem> in the cwd
    grid:                                   # cartesian product over dotted keys
      modules.0.params.period_ms: [100, 200, 400]
      uavs.count: [4, 8]
    seeds: [1, 2, 3, 4]                     # or {from: 1, count: 4}
    workers: 2                              # local parallel runs (default: CPU count)
    scheduler: tcp://10.0.0.5:8786          # optional: run on this Dask cluster instead

Every (grid point, seed) is one run in `<out>/runs/<index>-<key>=<value>,...,seed=<seed>/`
(the last part of each grid key), started as `swarmsim run` with its own output folder
(the CLI gives each run its own LCM port and run id, so runs never hear each other). A
run whose run.json says `completed` is not redone, so an interrupted sweep resumes where
it stopped. Relative file paths of the base scenario (`world.dem`, `world.buildings`,
`mission_file`, Python scripts: every key the schema declares a path) are read against
the base scenario's folder, and relative paths among the grid values against the sweep
file's folder, wherever the run's copy of the scenario is written.

Tables in `<out>/`:
- `results.csv`, `results.parquet`: one row per run: `run`, `index`, `seed`, one column
  per grid key, `status`, `returncode`, `reused`, `error`, `wall_time_s`, `sim_time_s`,
  `dir`, and every scalar metric as `metrics.<participant>.<key>` (per-UAV lists are
  left to the long table);
- `results_long.parquet`: one row per run and numeric metric (lists element by element):
  `run`, `index`, `seed`, the grid keys, `metric` (the dotted path in run.json's
  `metrics`, e.g. `engine.distance_flown_m.2`), `value`.
"""
from __future__ import annotations

import concurrent.futures as cf
import copy
import hashlib
import itertools
import json
import multiprocessing
import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Dict, List, Optional, Union

import yaml

if TYPE_CHECKING:
    import pandas as pd  # imported where used: sweep workers start without it

from swarmsim.runs import find_cli, flatten, run_status
from swarmsim.scenario_paths import absolute_paths

PathLike = Union[str, os.PathLike]


def set_dotted(tree: Any, key: str, value: Any) -> None:
    """Sets `tree[a][b][0][c] = value` for key "a.b.0.c" (numeric parts index lists)."""
    parts = key.split(".")
    node = tree
    for i, part in enumerate(parts):
        last = i == len(parts) - 1
        if isinstance(node, list):
            idx = int(part)
            if idx >= len(node):
                raise KeyError(f"{key}: index {idx} is past the end of a list of {len(node)}")
            if last:
                node[idx] = value
            else:
                node = node[idx]
        else:
            if last:
                node[part] = value
            else:
                if part not in node or node[part] is None:
                    node[part] = {}
                node = node[part]


def _short_names(keys: List[str]) -> Dict[str, str]:
    """The shortest dotted suffix of each grid key that no other key ends with."""
    names = {}
    for key in keys:
        parts = key.split(".")
        for n in range(1, len(parts) + 1):
            name = ".".join(parts[-n:])
            if not any(other != key and (other == name or other.endswith("." + name)) for other in keys):
                break
        names[key] = name
    return names


def _folder_name(index: int, point: Dict[str, Any], seed: int, names: Dict[str, str]) -> str:
    """`0007-period_ms=200,count=8,seed=3`: the run's index, grid values and seed, safe as a
    folder name (other characters become `_`; very long names end in a hash instead)."""
    parts = [f"{names[k]}={v}" for k, v in point.items()] + [f"seed={seed}"]
    text = "".join(c if c.isalnum() or c in "._=,+-" else "_" for c in ",".join(parts))
    if len(text) > 120:
        digest = hashlib.sha1(text.encode()).hexdigest()[:8]
        text = text[:110] + "~" + digest
    return f"{index:04d}-{text}"


@dataclass
class Sweep:
    """A sweep: `base` scenario (path or dict), `grid` of dotted keys -> values, `seeds`."""
    base: Union[PathLike, Dict[str, Any]]
    grid: Dict[str, List[Any]] = field(default_factory=dict)
    seeds: List[int] = field(default_factory=lambda: [1])
    out: Optional[PathLike] = None
    workers: Optional[int] = None
    scheduler: Optional[str] = None   # Dask scheduler address
    timeout_s: Optional[float] = None  # per run; None = no limit
    base_dir: Optional[Path] = None    # folder relative paths of the base scenario refer to
    spec_dir: Optional[Path] = None    # folder relative paths among the grid values refer to (cwd)

    @classmethod
    def from_yaml(cls, path: PathLike) -> "Sweep":
        path = Path(path)
        with open(path) as f:
            spec = yaml.safe_load(f) or {}
        unknown = set(spec) - {"base", "grid", "seeds", "out", "workers", "scheduler", "timeout_s"}
        if unknown:
            raise ValueError(f"{path}: unknown keys {sorted(unknown)} (allowed: base, grid, seeds, out, "
                             f"workers, scheduler, timeout_s)")
        if "base" not in spec:
            raise ValueError(f"{path}: base: required (the scenario to vary)")
        base = spec["base"]
        if isinstance(base, str) and not os.path.isabs(base):
            base = str((path.parent / base).resolve())
        seeds = spec.get("seeds", [1])
        if isinstance(seeds, dict):
            seeds = list(range(int(seeds.get("from", 1)), int(seeds.get("from", 1)) + int(seeds["count"])))
        grid = spec.get("grid") or {}
        for k, v in grid.items():
            if not isinstance(v, list) or not v:
                raise ValueError(f"{path}: grid.{k}: must be a non-empty list of values")
        out = spec.get("out")
        out = str(path.parent / out) if out and not os.path.isabs(out) else (out or f"runs/{path.stem}")
        return cls(base=base, grid=grid, seeds=[int(s) for s in seeds], out=out,
                   workers=spec.get("workers"), scheduler=spec.get("scheduler"),
                   timeout_s=spec.get("timeout_s"), spec_dir=path.parent.resolve())

    def base_scenario(self) -> Dict[str, Any]:
        if isinstance(self.base, dict):
            return copy.deepcopy(self.base)
        with open(self.base) as f:
            return yaml.safe_load(f)

    def points(self) -> List[Dict[str, Any]]:
        """The grid points, in a fixed order (keys as written, values as listed)."""
        keys = list(self.grid)
        return [dict(zip(keys, values)) for values in itertools.product(*(self.grid[k] for k in keys))]

    def tasks(self, out: Path) -> List[Dict[str, Any]]:
        """One task per (grid point, seed), each with its scenario and its own run folder."""
        base = self.base_scenario()
        base_dir = self.base_dir or (Path(self.base).resolve().parent if not isinstance(self.base, dict)
                                     else Path.cwd())
        absolute_paths(base, base_dir)
        names = _short_names(list(self.grid))
        tasks = []
        index = 0
        for point in self.points():
            scenario_of_point = copy.deepcopy(base)
            for key, value in point.items():
                set_dotted(scenario_of_point, key, value)
            absolute_paths(scenario_of_point, self.spec_dir or Path.cwd())  # grid values that are paths
            for seed in self.seeds:
                run = _folder_name(index, point, seed, names)
                tasks.append({"index": index, "run": run, "seed": seed, "params": point,
                              "scenario": copy.deepcopy(scenario_of_point), "dir": str(out / "runs" / run),
                              "timeout_s": self.timeout_s})
                index += 1
        return tasks


def _read_run_json(run_dir: Path) -> Optional[Dict[str, Any]]:
    try:
        with open(run_dir / "run.json") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


_LONG = "_long"  # a row's (metric, value) pairs for the long table; not a column


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float))  # bools count as 0/1


def _scalars(metrics: Dict[str, Any], prefix: str = "") -> Dict[str, Any]:
    """The metrics that are single values, flattened to dotted keys; lists are left out."""
    out: Dict[str, Any] = {}
    for key, value in metrics.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            out.update(_scalars(value, name + "."))
        elif not isinstance(value, list):
            out[name] = value
    return out


def _row(task: Dict[str, Any], run_json: Optional[Dict[str, Any]], returncode: Optional[int], error: str,
         reused: bool) -> Dict[str, Any]:
    row: Dict[str, Any] = {"run": task["run"], "index": task["index"], "seed": task["seed"]}
    row.update(task["params"])
    status = run_status(task["dir"], run_json)
    row.update({"status": status, "returncode": returncode, "reused": reused, "error": error,
                "wall_time_s": (run_json or {}).get("wall_time_s"), "sim_time_s": (run_json or {}).get("sim_time_s"),
                "dir": task["dir"]})
    if run_json and status == "completed":
        metrics = run_json.get("metrics", {})
        for k, v in _scalars(metrics).items():
            row[f"metrics.{k}"] = v
        row[_LONG] = [(k, float(v)) for k, v in flatten(metrics).items() if _is_number(v)]
    elif run_json and "failure" in run_json and not error:
        row["error"] = str(run_json["failure"].get("reason", ""))
    return row


def is_finished(run_dir: PathLike) -> bool:
    """A run folder whose run.json says `completed` (what resuming skips)."""
    rj = _read_run_json(Path(run_dir))
    return bool(rj) and rj.get("status") == "completed"


def run_task(task: Dict[str, Any]) -> Dict[str, Any]:
    """Runs one task of a sweep (in a worker process, or on a Dask worker) and returns its row."""
    run_dir = Path(task["dir"])
    if is_finished(run_dir):
        return _row(task, _read_run_json(run_dir), 0, "", reused=True)
    run_dir.mkdir(parents=True, exist_ok=True)
    scenario_path = run_dir / "scenario.yaml"
    with open(scenario_path, "w") as f:
        yaml.safe_dump(task["scenario"], f, sort_keys=False)
    cmd = [task.get("cli") or find_cli(), "run", str(scenario_path), "--out", str(run_dir),
           "--seed", str(task["seed"]), "--quiet"]
    if task.get("shared_cpus"):
        # Several runs share this machine: each pinning itself over every CPU would stack
        # all their coordinators on the first one. The scheduler places them instead.
        cmd += ["--cpu-affinity", "none"]
    env = dict(os.environ)
    if task.get("python"):
        env.setdefault("SWARMSIM_PYTHON", task["python"])
    error = ""
    try:
        proc = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                              timeout=task.get("timeout_s"))
        returncode = proc.returncode
        if returncode != 0:
            error = proc.stderr.strip().splitlines()[0] if proc.stderr.strip() else f"exit {returncode}"
    except subprocess.TimeoutExpired:
        returncode, error = None, f"timed out after {task.get('timeout_s')} s"
    return _row(task, _read_run_json(run_dir), returncode, error, reused=False)


class _Progress:
    """One self-overwriting line on a TTY; nothing otherwise."""

    def __init__(self, total: int, enabled: Optional[bool]):
        self.total, self.done, self.failed, self.reused = total, 0, 0, 0
        self.enabled = sys.stderr.isatty() if enabled is None else enabled
        self.start = time.monotonic()

    def update(self, row: Dict[str, Any]) -> None:
        self.done += 1
        self.failed += row["status"] != "completed"
        self.reused += bool(row.get("reused"))
        if not self.enabled:
            return
        width = 30
        filled = int(width * self.done / max(1, self.total))
        elapsed = time.monotonic() - self.start
        sys.stderr.write(f"\rsweep [{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total}"
                         f"  {self.failed} failed  {self.reused} reused  {elapsed:.0f} s ")
        sys.stderr.flush()

    def finish(self) -> None:
        if self.enabled:
            sys.stderr.write("\n")
            sys.stderr.flush()


def _to_parquet(df: pd.DataFrame, path: Path) -> None:
    try:
        df.to_parquet(path, index=False)
    except Exception:  # mixed-type object columns: store them as text
        fixed = df.copy()
        for c in fixed.columns:
            if fixed[c].dtype == object:
                fixed[c] = fixed[c].map(lambda v: None if v is None else str(v))
        fixed.to_parquet(path, index=False)


def _table(rows: List[Dict[str, Any]], grid_keys: List[str], out: Path) -> pd.DataFrame:
    """Writes the wide and the long table of `rows` into `out`; returns the wide one."""
    import pandas as pd
    rows = sorted(rows, key=lambda r: r["index"])
    long_rows = [{"run": r["run"], "index": r["index"], "seed": r["seed"], **{k: r.get(k) for k in grid_keys},
                  "metric": metric, "value": value}
                 for r in rows for metric, value in r.get(_LONG, [])]
    df = pd.DataFrame([{k: v for k, v in r.items() if k != _LONG} for r in rows])
    out.mkdir(parents=True, exist_ok=True)
    df.to_csv(out / "results.csv", index=False)
    _to_parquet(df, out / "results.parquet")
    columns = ["run", "index", "seed"] + grid_keys + ["metric", "value"]
    _to_parquet(pd.DataFrame(long_rows, columns=columns), out / "results_long.parquet")
    return df


def run_sweep(sweep: Union[Sweep, PathLike], *, out: Optional[PathLike] = None, workers: Optional[int] = None,
              scheduler: Any = None, progress: Optional[bool] = None,
              limit: Optional[int] = None) -> pd.DataFrame:
    """Runs every run of `sweep` (a Sweep or a sweep YAML path) not yet finished; returns the table.

    Local by default, `workers` runs at a time in a process pool; on a Dask cluster when
    `scheduler` is given: its address (such as tcp://host:8786) or a connected
    `dask.distributed.Client` (e.g. of a LocalCluster; the caller keeps it open). `limit` stops after that
    many runs have been started (testing; the table then holds the runs that were done).
    """
    if not isinstance(sweep, Sweep):
        sweep = Sweep.from_yaml(sweep)
    out_dir = Path(out or sweep.out or "runs/sweep").resolve()
    tasks = sweep.tasks(out_dir)
    cli, python = find_cli(), os.environ.get("SWARMSIM_PYTHON", sys.executable)
    for t in tasks:
        t["cli"], t["python"] = cli, python
    if limit is not None:
        tasks = tasks[:limit]
    out_dir.mkdir(parents=True, exist_ok=True)
    with open(out_dir / "sweep.json", "w") as f:
        json.dump({"grid": sweep.grid, "seeds": sweep.seeds, "runs": len(tasks),
                   "base": sweep.base if not isinstance(sweep.base, dict) else "<dict>"}, f, indent=2, default=str)
    _validate_points(tasks, cli, out_dir)
    bar = _Progress(len(tasks), progress)
    rows: List[Dict[str, Any]] = []
    # Finished runs are read here, not sent to a worker.
    pending = []
    for t in tasks:
        if is_finished(t["dir"]):
            rows.append(_row(t, _read_run_json(Path(t["dir"])), 0, "", reused=True))
            bar.update(rows[-1])
        else:
            pending.append(t)
    scheduler = scheduler if scheduler is not None else sweep.scheduler
    try:
        if scheduler is not None:
            for t in pending:
                t["shared_cpus"] = True  # a Dask worker may run several at once
            _run_dask(pending, scheduler, rows, bar)
        else:
            local_workers = workers or sweep.workers or os.cpu_count() or 1
            for t in pending:
                t["shared_cpus"] = min(local_workers, len(pending)) > 1
            _run_local(pending, local_workers, rows, bar)
    finally:
        bar.finish()
        # Every run has a row, also those an interruption left undone (status from their
        # run.json: interrupted, running, ... or missing).
        have = {r["index"] for r in rows}
        for t in tasks:
            if t["index"] not in have:
                rj = _read_run_json(Path(t["dir"]))
                rows.append(_row(t, rj, None, "" if rj else "not run", reused=False))
        table = _table(rows, list(sweep.grid), out_dir)
    return table


def _validate_points(tasks, cli: str, out_dir: Path) -> None:
    """`swarmsim validate` on each grid point's scenario: a typo fails the sweep before any run."""
    seen = set()
    for t in tasks:
        key = json.dumps(t["params"], sort_keys=True, default=str)
        if key in seen:
            continue
        seen.add(key)
        path = out_dir / ".validate.yaml"
        with open(path, "w") as f:
            yaml.safe_dump(t["scenario"], f, sort_keys=False)
        proc = subprocess.run([cli, "validate", str(path)], capture_output=True, text=True)
        path.unlink()
        if proc.returncode != 0:
            raise ValueError(f"sweep point {t['params']}: invalid scenario:\n"
                             + proc.stderr.strip().replace(str(path), "scenario"))


def _ignore_sigint() -> None:
    # Ctrl-C reaches the runs themselves (same process group) and the sweep's main
    # process, which stops handing out runs; the workers just report how their runs ended.
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _run_local(tasks, workers: int, rows, bar) -> None:
    if not tasks:
        return
    ctx = multiprocessing.get_context("spawn")  # no fork of a process that may hold threads
    with cf.ProcessPoolExecutor(max_workers=min(workers, len(tasks)), mp_context=ctx,
                                initializer=_ignore_sigint) as pool:
        futures = [pool.submit(run_task, t) for t in tasks]
        try:
            for fut in cf.as_completed(futures):
                rows.append(fut.result())
                bar.update(rows[-1])
        except BaseException:
            pool.shutdown(wait=True, cancel_futures=True)  # the runs under way end by themselves
            for fut in futures:
                if fut.done() and not fut.cancelled() and fut.exception() is None and \
                        fut.result()["index"] not in {r["index"] for r in rows}:
                    rows.append(fut.result())
            raise


def _run_dask(tasks, scheduler, rows, bar) -> None:
    """Runs `tasks` on a Dask cluster: `scheduler` is its address or a connected Client
    (which stays open: it belongs to the caller)."""
    if not tasks:
        return
    from dask.distributed import Client
    if isinstance(scheduler, str):
        with Client(scheduler) as client:
            _gather_dask(client, tasks, rows, bar)
    else:
        _gather_dask(scheduler, tasks, rows, bar)


def _gather_dask(client, tasks, rows, bar) -> None:
    from dask.distributed import as_completed
    futures = client.map(run_task, tasks, pure=False)
    try:
        for fut in as_completed(futures):
            rows.append(fut.result())
            bar.update(rows[-1])
    except BaseException:
        client.cancel(futures)
        raise
