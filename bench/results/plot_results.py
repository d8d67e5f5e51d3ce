"""Plots of the thesis's chapter 4–5 experiments (docs/results-takeoff.md).

    .venv/bin/python bench/results/plot_results.py [--csv docs/results] [--sweep DIR] [--out docs/results]

Reads the CSV tables written by bench/results/run.sh (bench-results-planning) and,
if given, the table of the take-off sweep (`<DIR>/results.csv` of
`swarmsim sweep scenarios/results/takeoff_sweep.yaml`), and writes one PNG per
thesis figure (fig4_2.png, ...) with matplotlib's Agg backend; for the sweep also
takeoff.csv (its main columns, one row per run) and its table on stdout.
"""
from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from figures import finish  # noqa: E402

SHAPES = ["circle", "linear", "matrix"]


def assignment(df: pd.DataFrame, out: Path) -> None:
    m = df.groupby(["formation", "n"]).mean(numeric_only=True).reset_index()
    # Fig. 4.2: mean over the formations.
    a = m.groupby("n").mean(numeric_only=True).reset_index()
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(a["n"], a["heuristic_ms"], "o-", label="heuristic")
    ax.plot(a["n"], a["kma_ms"], "s-", label="KMA (Jonker-Volgenant)")
    finish(fig, ax, out, "fig4_2.png", xlabel="UAVs", ylabel="CPU time [ms]", yscale="log",
           title="Fig. 4.2: calculation time, mean over formations")
    # Figs. 4.3, 4.4: per formation.
    for col, name, fig_no in (("kma_ms", "KMA", "4_3"), ("heuristic_ms", "heuristic", "4_4")):
        fig, ax = plt.subplots(figsize=(6, 4))
        for s in SHAPES:
            g = m[m.formation == s]
            ax.plot(g["n"], g[col], "o-", label=s)
        finish(fig, ax, out, f"fig{fig_no}.png", xlabel="UAVs", ylabel="CPU time [ms]",
               yscale="log", title=f"Fig. {fig_no.replace('_', '.')}: {name} time per formation")
    # Figs. 4.5–4.7: total distance.
    for s, fig_no in zip(SHAPES, ("4_5", "4_6", "4_7")):
        g = m[m.formation == s]
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.plot(g["n"], g["heuristic_distance_m"] / 1e3, "o-", label="heuristic")
        ax.plot(g["n"], g["kma_distance_m"] / 1e3, "s-", label="KMA")
        ax2 = ax.twinx()
        ax2.bar(g["n"], (g["heuristic_distance_m"] - g["kma_distance_m"]) / 1e3,
                width=g["n"].max() / 40, color="grey", alpha=0.4, label="extra (right axis)")
        ax2.set_ylabel("heuristic - KMA [km]")
        finish(fig, ax, out, f"fig{fig_no}.png", legend={"loc": "upper left"}, xlabel="UAVs",
               ylabel="total distance [km]",
               title=f"Fig. {fig_no.replace('_', '.')}: total distance, {s}")
    # Figs. 4.8, 4.9: potential collisions.
    for shapes, fig_no in ((["circle", "matrix"], "4_8"), (["linear"], "4_9")):
        fig, ax = plt.subplots(figsize=(6, 4))
        for s in shapes:
            g = m[m.formation == s]
            ax.plot(g["n"], g["heuristic_collisions"], "o-", label=f"{s} heuristic")
            ax.plot(g["n"], g["kma_collisions"], "s--", label=f"{s} KMA")
        finish(fig, ax, out, f"fig{fig_no}.png", xlabel="UAVs",
               ylabel="potential collisions (< 5 m)", yscale="symlog",
               title=f"Fig. {fig_no.replace('_', '.')}: potential collisions")


def granularity(df: pd.DataFrame, out: Path) -> None:
    m = df.groupby(["formation", "granularity_m"]).mean(numeric_only=True).reset_index()
    # Figs. 5.8 (time), 5.9 (undetected conflicts): the thesis rule against the conservative one.
    for col, conservative, name, labels in (
            ("ms", "conservative+boxes", "fig5_8.png",
             dict(ylabel="CPU time [ms]", yscale="log",
                  title="Fig. 5.8: CSTH time vs granularity, 200 UAVs")),
            ("missed", "conservative", "fig5_9.png",
             dict(ylabel="undetected conflicts (vs ED-CST)",
                  title="Fig. 5.9: undetected conflicts vs granularity"))):
        fig, ax = plt.subplots(figsize=(6, 4))
        for s in SHAPES:
            g = m[m.formation == s]
            ax.plot(g["granularity_m"], g[f"csth_{col}"], "o-", label=f"{s} (thesis rule)")
            ax.plot(g["granularity_m"], g[f"conservative_{col}"], "x:", label=f"{s} ({conservative})")
        finish(fig, ax, out, name, legend={"fontsize": 7}, xlabel="granularity G [m]", **labels)


def search_range(df: pd.DataFrame, out: Path) -> None:
    m = df.groupby(["formation", "search_range_m"]).mean(numeric_only=True).reset_index()
    fig, ax = plt.subplots(figsize=(6, 4))
    for s in SHAPES:
        g = m[m.formation == s]
        ax.plot(g["search_range_m"], g["rsr_missed"], "o-", label=f"{s} (thesis rule)")
    finish(fig, ax, out, "fig5_10.png", xlabel="search range [m]",
           ylabel="undetected conflicts (vs ED-CST)",
           title="Fig. 5.10: CSTH+RSR, G = 2 m, 200 UAVs")


def variants(df: pd.DataFrame, out: Path) -> None:
    for s, fig_no in (("linear", "5_11"), ("circle", "5_12"), ("matrix", "5_13")):
        g = df[(df.formation == s) & (df.detector != "ed_cst")]
        fig, ax = plt.subplots(figsize=(6, 4))
        for d, h in g.groupby("detector"):
            ax.plot(h["n"], h["ms"], "o-", label=d)
        finish(fig, ax, out, f"fig{fig_no}.png", xlabel="UAVs", ylabel="CPU time [ms]",
               yscale="log", title=f"Fig. {fig_no.replace('_', '.')}: CSTH variants, {s}")
    for s, fig_no in (("circle", "5_14"), ("matrix", "5_15"), ("linear", "5_16")):
        g = df[(df.formation == s) & df.detector.isin(["csth_rsr_dtd", "ed_cst"])]
        fig, ax = plt.subplots(figsize=(6, 4))
        for d, h in g.groupby("detector"):
            ax.plot(h["n"], h["ms"], "o-", label=d)
        finish(fig, ax, out, f"fig{fig_no}.png", xlabel="UAVs", ylabel="CPU time [ms]",
               yscale="log", title=f"Fig. {fig_no.replace('_', '.')}: ED-CST vs CSTH+RSR+DTD, {s}")


def takeoff(table: pd.DataFrame, out: Path) -> None:
    shape_col = "modules.0.params.air_shape"
    proc_col = "modules.0.params.procedure"
    t = table[table.status == "completed"]
    for s, fig_no in (("matrix", "5_17"), ("circle", "5_18"), ("linear", "5_19")):
        fig, ax = plt.subplots(figsize=(6, 4))
        for p in ("sequential", "fast_sequential", "semi_simultaneous"):
            g = t[(t[shape_col] == s) & (t[proc_col] == p)].sort_values("uavs.count")
            ax.plot(g["uavs.count"], g["metrics.takeoff.plan.takeoff_time_s"] / 60, "o-", label=p)
        finish(fig, ax, out, f"fig{fig_no}.png", xlabel="UAVs", ylabel="take-off time [min]",
               title=f"Fig. {fig_no.replace('_', '.')}: take-off time, {s} (co-simulation)")
    # The main columns, one row per run, in the order of the figures: takeoff.csv.
    columns = {shape_col: "formation", proc_col: "procedure", "uavs.count": "uavs", "seed": "seed",
               "metrics.takeoff.plan.takeoff_time_s": "takeoff_time_s", "metrics.takeoff.plan.steps": "steps",
               "metrics.takeoff.plan.conflicts": "conflicts",
               "metrics.takeoff.plan.total_distance_m": "total_distance_m",
               "metrics.takeoff.plan.planning_cpu_s": "planning_cpu_s",
               "metrics.takeoff.uavs_in_slot": "uavs_in_slot", "metrics.engine.near_misses": "near_misses_8m",
               "metrics.engine.min_separation_m": "min_separation_m", "metrics.engine.crashes": "crashes",
               "sim_time_s": "sim_time_s", "wall_time_s": "wall_time_s"}
    order = {"matrix": 0, "circle": 1, "linear": 2, "sequential": 0, "fast_sequential": 1, "semi_simultaneous": 2}
    rows = t.reindex(columns=list(columns)).rename(columns=columns)
    rows = rows.sort_values(["formation", "procedure", "uavs", "seed"],
                            key=lambda c: c.map(order) if c.name in ("formation", "procedure") else c)
    rows.to_csv(out / "takeoff.csv", index=False)
    # The numbers of the figures, as a Markdown table on stdout.
    print("| formation | UAVs | sequential [min] | fast-sequential [min] | semi-simultaneous [min] "
          "| batches (conflicts) | crashes (seq, fast, semi) | near misses < 8 m | wall [s] |")
    print("|---|---|---|---|---|---|---|---|---|")
    for s in ("matrix", "circle", "linear"):
        for n in sorted(t["uavs.count"].unique()):
            g = t[(t[shape_col] == s) & (t["uavs.count"] == n)].set_index(proc_col)
            cell = lambda p: (f"{g.loc[p, 'metrics.takeoff.plan.takeoff_time_s'] / 60:.1f}"
                              if p in g.index else "-")
            semi = g.loc["semi_simultaneous"] if "semi_simultaneous" in g.index else None
            batches = (f'{int(semi["metrics.takeoff.plan.steps"])} '
                       f'({int(semi["metrics.takeoff.plan.conflicts"])})' if semi is not None else "-")
            order = [p for p in ("sequential", "fast_sequential", "semi_simultaneous") if p in g.index]
            slot = ", ".join(str(int(g.loc[p, "metrics.engine.crashes"])) for p in order)
            near = sum(int(g.loc[p, "metrics.engine.near_misses"]) for p in order)
            print(f"| {s} | {n} | {cell('sequential')} | {cell('fast_sequential')} | "
                  f"{cell('semi_simultaneous')} | {batches} | {slot} | {near} | "
                  f"{g['wall_time_s'].sum():.0f} |")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--csv", default="docs/results", type=Path)
    ap.add_argument("--sweep", type=Path, default=None)
    ap.add_argument("--out", default="docs/results", type=Path)
    a = ap.parse_args()
    for name, fn in (("assignment", assignment), ("granularity", granularity),
                     ("range", search_range), ("variants", variants)):
        path = a.csv / f"{name}.csv"
        if path.exists():
            fn(pd.read_csv(path), a.out)
    if a.sweep is not None:
        takeoff(pd.read_csv(a.sweep / "results.csv"), a.out)


if __name__ == "__main__":
    main()
