"""Figures and tables of the thesis's §7.1.2 reconfiguration experiments (docs/results-ch7.md).

    .venv/bin/python bench/results/plot_reconfig.py [--csv docs/results] [--out docs/results]

Reads the CSV tables of bench/results/run_reconfig.sh (bench-results-reconfig and
bench/results/reconfig_cosim.py) and writes fig7_3.png .. fig7_6.png with
matplotlib's Agg backend; prints Tables 7.1 and 7.2 as Markdown.
"""
from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from figures import finish  # noqa: E402

NONE = 65  # "no number of sectors up to 64 separates the UAVs", drawn above the axis limit


def read_if_present(csv: Path, name: str) -> pd.DataFrame | None:
    """csv/name as a table, or None if reconfig_cosim.py has not written it."""
    path = csv / name
    return pd.read_csv(path) if path.exists() else None


def table7_1(csv: Path) -> None:
    df = pd.read_csv(csv / "reconfig_table7_1.csv")
    print("\nTable 7.1 (ideal motion): mean [min, max] potential collisions, Move_XY minimum distance [m]")
    print("| GNSS σ [m] | approach | collisions | min. distance |")
    print("|---|---|---|---|")
    for (sigma, a), g in df.groupby(["gnss_sigma_m", "approach"]):
        print(f"| {sigma} | {a} | {g.collisions.mean():.2f} [{g.collisions.min()}, {g.collisions.max()}] "
              f"| {g.min_distance_xy_m.mean():.2f} [{g.min_distance_xy_m.min():.2f}] |")


def fig7_3(csv: Path, out: Path) -> None:
    df = pd.read_csv(csv / "reconfig_sectors.csv")
    fig, ax = plt.subplots(figsize=(6, 4))
    for to, g in df.groupby("to"):
        y = g.min_sectors.where(g.min_sectors > 0, NONE)
        ax.plot(g.n, y, "o-", label=f"linear → {to}")
    ax.axhline(64.5, color="grey", lw=0.8, ls="--")
    ax.text(9, 62, "above: none up to 64", fontsize=8, color="grey")
    finish(fig, ax, out, "fig7_3.png", xlabel="UAVs", ylabel="minimum sectors", ylim=(0, 67),
           title="Fig. 7.3: minimum sectors for a collision-free reconfiguration")


def fig7_4(csv: Path, out: Path) -> None:
    df = pd.read_csv(csv / "reconfig_transitions.csv")
    labels = [f"{a}→{b}" for a, b in zip(df["from"], df["to"])]
    y = df.min_sectors.where(df.min_sectors > 0, NONE)
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.bar(labels, y, color=["tab:red" if s < 0 else "tab:blue" for s in df.min_sectors])
    ax.tick_params(axis="x", rotation=60)
    finish(fig, ax, out, "fig7_4.png", legend=False, grid_axis="y", ylabel="minimum sectors",
           title="Fig. 7.4: minimum sectors per transition, 15 UAVs, 10 m")


def fig7_5(csv: Path, out: Path) -> None:
    df = read_if_present(csv, "reconfig_cosim_transitions.csv")
    if df is None:
        return
    labels = [f"{a}→{b} ({s})" for a, b, s in zip(df["from"], df["to"], df.sectors)]
    fig, ax = plt.subplots(figsize=(9, 5))
    ax.bar(labels, df.move_z_s + df.move_z_initial_s, label="vertical (states 1 + 3)")
    ax.bar(labels, df.move_xy_s, bottom=df.move_z_s + df.move_z_initial_s, label="horizontal (state 2)")
    ax.tick_params(axis="x", labelsize=8, rotation=60)
    finish(fig, ax, out, "fig7_5.png", grid_axis="y", ylabel="time [s]",
           title="Fig. 7.5: time per state, 15 UAVs, minimum sectors (in brackets)")


def fig7_6(csv: Path, out: Path) -> None:
    df = read_if_present(csv, "reconfig_overhead.csv")
    if df is None:
        return
    estimate = 2 * df.sectors * 5.0 / 2.0  # two ways, D = sectors x 5 m at 2 m/s (eq. 7.2 without eps)
    real = df.move_z_s + df.move_z_initial_s
    eps = (real - estimate).mean() / 2
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(df.sectors, estimate, "s--", label="estimate 2·D/v̂")
    ax.plot(df.sectors, real, "o-", label="measured Move_Z + Move_Z_Initial")
    finish(fig, ax, out, "fig7_6.png", xlabel="sectors", ylabel="two-way vertical time [s]",
           title=f"Fig. 7.6: estimated vs real overhead (mean ε = {eps:.2f} s one way)")


def table7_2(csv: Path) -> None:
    df = read_if_present(csv, "reconfig_table7_2.csv")
    if df is None:
        return
    print("\nTable 7.2 (co-simulation): time per state [s], pairs < 5 m, crashes")
    print(df.to_string(index=False))


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--csv", type=Path, default=Path("docs/results"))
    ap.add_argument("--out", type=Path, default=Path("docs/results"))
    a = ap.parse_args()
    table7_1(a.csv)
    fig7_3(a.csv, a.out)
    fig7_4(a.csv, a.out)
    fig7_5(a.csv, a.out)
    fig7_6(a.csv, a.out)
    table7_2(a.csv)
