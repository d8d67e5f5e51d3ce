"""Plots of a run's outputs (docs/outputs.md), with matplotlib's Agg backend.

Each function takes a Result (or a run folder) and a path; the suffix picks
the format (.png, .svg, .pdf). They only use the generic output columns, so
they work for every module:

- trajectories_xy: top-down truth tracks per UAV (start o, end x);
- altitude: z over time per UAV;
- delivery: delivery ratio per directed link against the links' mean distance;
- delay: distribution of per-link mean delays (radio.csv);
- timeline: events over time per UAV, one marker row per event kind.

`plot_run(run_dir, out_dir)` writes all that the run's files allow and returns the paths.
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import List, Optional, Union

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from swarmsim.runs import Result  # noqa: E402

PathLike = Union[str, os.PathLike]


def _result(run) -> Result:
    return run if isinstance(run, Result) else Result(run)


def save_figure(fig, path: PathLike, dpi: int = 110) -> Path:
    """Lays out `fig`, writes it to `path` (folders made as needed; the suffix picks the
    format) at `dpi`, closes it and returns the path. Also used by the bench/ result scripts."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path


def _title(r: Result, what: str) -> str:
    try:
        rj = r.run_json
        return f"{rj.get('name') or r.dir.name} (seed {rj.get('seed')}): {what}"
    except (OSError, ValueError):
        return what


def _finish(fig, ax, r: Result, what: str, path: PathLike, **labels) -> Path:
    """The end of every plot of run `r`: `labels` on `ax` (as Axes.set: xlabel, ylabel, ...),
    a light grid, the title `what` (with the run's name and seed), and `fig` saved to `path`."""
    ax.set(**labels)
    ax.grid(alpha=0.3)
    ax.set_title(_title(r, what), fontsize=9)
    return save_figure(fig, path)


def trajectories_xy(run, path: PathLike) -> Path:
    """Top-down view of every UAV's true track (x east, y north)."""
    r = _result(run)
    tr = r.trajectories
    fig, ax = plt.subplots(figsize=(6, 6))
    for uav, g in tr.groupby("uav"):
        line, = ax.plot(g["x_m"], g["y_m"], lw=1, label=f"UAV {uav}")
        ax.plot(g["x_m"].iloc[0], g["y_m"].iloc[0], "o", color=line.get_color(), ms=4)
        ax.plot(g["x_m"].iloc[-1], g["y_m"].iloc[-1], "x", color=line.get_color(), ms=5)
    ax.set_aspect("equal", adjustable="datalim")
    if tr["uav"].nunique() <= 12:
        ax.legend(fontsize=7, loc="best")
    return _finish(fig, ax, r, "trajectories", path, xlabel="x east [m]", ylabel="y north [m]")


def altitude(run, path: PathLike) -> Path:
    """True altitude z over time per UAV."""
    r = _result(run)
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for uav, g in r.trajectories.groupby("uav"):
        ax.plot(g["t_s"], g["z_m"], lw=1, label=f"UAV {uav}")
    return _finish(fig, ax, r, "altitude", path, xlabel="time [s]", ylabel="altitude z [m]")


def link_distances(r: Result) -> pd.DataFrame:
    """The links of radio.csv (Result.links) with `distance_m`: mean true distance between src and dst."""
    radio, tr = r.links.copy(), r.trajectories
    if radio.empty:
        return radio
    pos = {u: g.sort_values("t_s")[["x_m", "y_m", "z_m"]].to_numpy() for u, g in tr.groupby("uav")}
    dist = []
    for s, d in zip(radio["src"], radio["dst"]):
        a, b = pos.get(s), pos.get(d)
        if a is None or b is None:
            dist.append(np.nan)
            continue
        n = min(len(a), len(b))
        dist.append(float(np.linalg.norm(a[:n] - b[:n], axis=1).mean()))
    radio["distance_m"] = dist
    return radio


def delivery(run, path: PathLike) -> Path:
    """Delivery ratio of each directed link against its mean distance."""
    r = _result(run)
    radio = link_distances(r)
    fig, ax = plt.subplots(figsize=(6, 4))
    if not radio.empty:
        ax.scatter(radio["distance_m"], radio["delivery_ratio"], s=12, alpha=0.7)
    return _finish(fig, ax, r, "delivery ratio per link", path, xlabel="mean link distance [m]",
                   ylabel="delivery ratio", ylim=(-0.05, 1.05))


def delay(run, path: PathLike) -> Path:
    """Histogram of the per-link mean delays [ms]."""
    r = _result(run)
    radio = r.links
    fig, ax = plt.subplots(figsize=(6, 4))
    if not radio.empty:
        values = radio["mean_delay_ms"].dropna().to_numpy()
        ax.hist(values, bins=min(30, max(5, len(values) // 3)), color="tab:blue", alpha=0.8)
    return _finish(fig, ax, r, "delay distribution", path, xlabel="mean delay per link [ms]",
                   ylabel="links")


def timeline(run, path: PathLike, kinds: Optional[List[str]] = None) -> Path:
    """Events over time: one row per UAV, one marker per event kind (take-off, waypoints, landing...).

    `kinds` keeps only those kinds (ValueError naming the run's kinds if one is not among them).
    Kinds with many events (more than 20 per UAV row) are drawn as thin ticks so that they do not
    hide the rare ones; the figure grows with the number of UAVs up to 12 inches.
    """
    r = _result(run)
    ev = r.events
    ev = ev[ev["uav"] >= 0] if not ev.empty else ev
    if kinds is not None:
        present = sorted(ev["kind"].unique()) if not ev.empty else []
        unknown = [k for k in kinds if k not in present]
        if unknown:
            raise ValueError(f"{r.dir}: no events of kind {', '.join(unknown)} "
                             f"(the run has: {', '.join(present) or 'none'})")
        ev = ev[ev["kind"].isin(kinds)]
    rows = ev["uav"].nunique() if not ev.empty else 4
    fig, ax = plt.subplots(figsize=(9, min(12.0, 0.8 + 0.3 * max(4, rows))))
    markers = "o^sDv<>phX*"
    for i, (kind, g) in enumerate(ev.groupby("kind") if not ev.empty else []):
        if len(g) > 20 * rows:  # frequent: thin ticks
            ax.scatter(g["t_s"], g["uav"], marker="|", s=30, linewidths=0.5, alpha=0.5, label=kind)
        else:
            ax.scatter(g["t_s"], g["uav"], marker=markers[i % len(markers)], s=18 if rows <= 40 else 8,
                       label=kind)
    if not ev.empty:
        ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.0, 0.5), markerscale=1.5)
    return _finish(fig, ax, r, "event timeline", path, xlabel="time [s]", ylabel="UAV")


def plot_run(run, out_dir: Optional[PathLike] = None, fmt: str = "png",
             kinds: Optional[List[str]] = None) -> List[Path]:
    """Every plot the run's files allow, into `out_dir` (default `<run>/plots`); `kinds`: the
    event kinds of the timeline (default: all)."""
    r = _result(run)
    out = Path(out_dir) if out_dir is not None else r.dir / "plots"
    written = []
    if not r.trajectories.empty:
        written.append(trajectories_xy(r, out / f"trajectories.{fmt}"))
        written.append(altitude(r, out / f"altitude.{fmt}"))
    if not r.radio.empty:
        written.append(delivery(r, out / f"delivery.{fmt}"))
        written.append(delay(r, out / f"delay.{fmt}"))
    if not r.events.empty:
        written.append(timeline(r, out / f"timeline.{fmt}", kinds))
    return written
