"""The finish every result figure in bench/results shares: labels, a light grid,
the legend, and the PNG written (its path printed) with matplotlib's Agg backend."""
from __future__ import annotations

from pathlib import Path

from swarmsim.plot import save_figure


def save(fig, out: Path, name: str) -> None:
    """Writes `fig` as out/name at 100 dpi and prints the path."""
    print(save_figure(fig, out / name, dpi=100))


def finish(fig, ax, out: Path, name: str, *, legend: bool | dict = True, grid_axis: str = "both",
           **labels) -> None:
    """Sets `labels` on `ax` (as Axes.set: xlabel, ylabel, title, yscale, ...), draws a light
    grid along `grid_axis`, a legend (`legend`: its keyword arguments, or False for none)
    and saves `fig` as out/name."""
    ax.set(**labels)
    ax.grid(alpha=0.3, axis=grid_axis)
    if legend is not False:
        ax.legend(**(legend if isinstance(legend, dict) else {}))
    save(fig, out, name)
