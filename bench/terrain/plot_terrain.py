"""Figs. 7.13 and 7.14 of the thesis's §7.3.2 (docs/results-ch7.md, "Terrain following").

    .venv/bin/python bench/terrain/plot_terrain.py [--csv docs/results] [--out docs/results]

Reads terrain_profile_{rural,mountain}.csv of `bench/terrain/results.py profile` and writes
fig7_13.png (scenario A) and fig7_14.png (scenario B) with matplotlib's Agg backend, each
with the thesis's three panels: (a) the UAV's altitude over the terrain's, (b) the
distribution of the error (wanted 20 m minus the true height above the ground),
(c) the vertical speed, with the ±5 m/s limit.
"""
from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from swarmsim.plot import save_figure  # noqa: E402

HEIGHT_AGL_M = 20.0    # the missions' wanted height above the ground
MAX_VERTICAL_MPS = 5.0  # thesis max_v_ver
FIGURES = {"rural": ("fig7_13.png", "Fig. 7.13: scenario A (rural hills), look-ahead 8 m"),
           "mountain": ("fig7_14.png", "Fig. 7.14: scenario B (mountain), look-ahead 4 m")}


def figure(terrain: str, csv: Path, out: Path) -> None:
    df = pd.read_csv(csv / f"terrain_profile_{terrain}.csv")
    name, title = FIGURES[terrain]
    error_m = HEIGHT_AGL_M - df.agl_m
    fig, (a, b, c) = plt.subplots(3, 1, figsize=(7, 8.5))
    a.plot(df.t_s, df.terrain_m, color="saddlebrown", lw=1, label="terrain")
    a.plot(df.t_s, df.z_m, color="tab:blue", lw=1, label="UAV")
    a.set(xlabel="time [s]", ylabel="altitude [m]", title="(a) altitude of the UAV and of the terrain")
    a.legend()
    b.hist(error_m, bins=[x * 0.5 for x in range(-24, 25)], color="tab:blue", edgecolor="white")
    b.set(xlabel="error [m] (wanted minus actual height above the ground)", ylabel="samples (1 Hz)",
          title=f"(b) error: mean {error_m.mean():.2f} m, σ {error_m.std():.2f} m, "
                f"{100 * (error_m.abs() < 5).mean():.1f} % within 5 m")
    c.plot(df.t_s, df.vz_mps, color="tab:green", lw=0.8)
    for limit in (-MAX_VERTICAL_MPS, MAX_VERTICAL_MPS):
        c.axhline(limit, color="grey", lw=0.8, ls="--")
    c.set(xlabel="time [s]", ylabel="vertical speed [m/s]", ylim=(-6, 6), title="(c) vertical speed")
    for ax in (a, b, c):
        ax.grid(alpha=0.3)
    fig.suptitle(title)
    print(save_figure(fig, out / name, dpi=100))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--csv", type=Path, default=Path("docs/results"))
    p.add_argument("--out", type=Path, default=Path("docs/results"))
    a = p.parse_args()
    for terrain in FIGURES:
        figure(terrain, a.csv, a.out)


if __name__ == "__main__":
    main()
