"""A metric of a sweep against one of its parameters, with the spread over seeds.

    swarmsim plot SWEEP_DIR --x PARAM --y METRIC [--hue PARAM] [--out DIR] [--format png]
    swarmsim.sweep_plot.plot_sweep("runs/jammer_sweep", x="power_dbm", y="muscop.mission_time_s")

PARAM is a grid key of the sweep (`radio.jammers.0.power_dbm`) or any dotted suffix of
it that names one key (`power_dbm`); METRIC a dotted path of run.json's `metrics`
(`heartbeat.delivery_ratio`, `engine.distance_flown_m.2`; a leading `metrics.` is
accepted). Each point is the mean over the seeds of that grid point, the bar ± one
standard deviation; with `--hue` one line per value of the second parameter. Read from
the sweep's long table (`results_long.parquet`, swarmsim/sweep.py).
"""
from __future__ import annotations

import json
import os
import re
from pathlib import Path
from typing import TYPE_CHECKING, List, Optional, Union

if TYPE_CHECKING:
    import pandas as pd

PathLike = Union[str, os.PathLike]


class SweepPlotError(ValueError):
    """A sweep folder, parameter or metric that cannot be plotted; the message says why."""


def is_sweep_dir(path: PathLike) -> bool:
    """Whether `path` is the output folder of `swarmsim sweep` (it holds sweep.json)."""
    return (Path(path) / "sweep.json").is_file()


def _grid_key(name: str, keys: List[str], option: str) -> str:
    matches = [k for k in keys if k == name or k.endswith("." + name)]
    if len(matches) == 1:
        return matches[0]
    listed = ", ".join(keys) if keys else "none"
    if not matches:
        raise SweepPlotError(f"{option} {name}: not a grid key of this sweep (grid keys: {listed})")
    raise SweepPlotError(f"{option} {name}: names several grid keys ({', '.join(matches)}): write more of it")


def _long_table(sweep_dir: Path) -> "pd.DataFrame":
    import pandas as pd
    path = sweep_dir / "results_long.parquet"
    if not path.is_file():
        raise SweepPlotError(f"{sweep_dir}: no results_long.parquet: not the folder of a finished "
                             f"`swarmsim sweep` (or one written before the long table existed: run the "
                             f"sweep again, finished runs are reused)")
    return pd.read_parquet(path)


def plot_sweep(sweep_dir: PathLike, x: str, y: str, hue: Optional[str] = None,
               out: Optional[PathLike] = None, fmt: str = "png") -> Path:
    """Plots metric `y` of the sweep in `sweep_dir` against grid key `x` (one line per
    value of grid key `hue`); writes `<out>/<y>_vs_<x>.<fmt>` (out: SWEEP_DIR/plots) and
    returns its path. Raises SweepPlotError naming the option that is wrong."""
    from swarmsim.plot import plt, save_figure
    sweep_dir = Path(sweep_dir)
    if not is_sweep_dir(sweep_dir):
        raise SweepPlotError(f"{sweep_dir}: no sweep.json: not the output folder of `swarmsim sweep`")
    keys = list(json.loads((sweep_dir / "sweep.json").read_text()).get("grid", {}))
    x_key = _grid_key(x, keys, "--x")
    hue_key = _grid_key(hue, keys, "--hue") if hue else None
    table = _long_table(sweep_dir)
    metric = y[len("metrics."):] if y.startswith("metrics.") else y
    rows = table[table["metric"] == metric]
    if rows.empty:
        # Per-UAV lists once each: engine.distance_flown_m.N
        names = sorted({re.sub(r"\.\d+(?=\.|$)", ".N", m) for m in table["metric"].unique()})
        shown = ", ".join(names[:40]) + (f", ... ({len(names)} in all)" if len(names) > 40 else "")
        raise SweepPlotError(f"--y {y}: no such metric in this sweep's runs (metrics: {shown or 'none'})")
    groups = [hue_key] if hue_key else []
    stats = rows.groupby(groups + [x_key], dropna=False)["value"].agg(["mean", "std", "count"]).reset_index()
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    for label, part in (stats.groupby(hue_key, dropna=False) if hue_key else [(None, stats)]):
        part = part.sort_values(x_key)
        ax.errorbar(part[x_key].astype(str) if part[x_key].dtype == object else part[x_key], part["mean"],
                    yerr=part["std"].fillna(0.0), marker="o", capsize=3,
                    label=None if label is None else f"{hue_key.split('.')[-1]} = {label}")
    seeds = int(stats["count"].max())
    ax.set_xlabel(x_key)
    ax.set_ylabel(metric)
    ax.set_title(f"{sweep_dir.name}: mean ± sd over {seeds} seed{'s' if seeds != 1 else ''}")
    if hue_key:
        ax.legend()
    ax.grid(alpha=0.3)
    safe = "".join(c if c.isalnum() or c in "._-" else "_" for c in f"{metric}_vs_{x_key.split('.')[-1]}")
    return save_figure(fig, Path(out or sweep_dir / "plots") / f"{safe}.{fmt}")
