"""`python -m swarmsim` / `swarmsim-py`: sweeps and plots (the C++ `swarmsim` delegates to it).

    swarmsim sweep SWEEP.yaml [--out DIR] [--workers N] [--scheduler ADDR] [--no-progress]
    swarmsim plot RUN_DIR [--out DIR] [--format png|svg|pdf] [--kinds KIND,...]
    swarmsim plot SWEEP_DIR --x PARAM --y METRIC [--hue PARAM] [--out DIR] [--format ...]
    swarmsim-py run SCENARIO [--seed S] [--out DIR]      (the same as the C++ `swarmsim run`)
"""
from __future__ import annotations

import argparse
import sys

import yaml

# What `swarmsim plot` says of a run that has not ended well, by its status.
_STATUS_SAYS = {"running": "is still running",
                "crashed": "crashed: its process died before it finished run.json"}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="swarmsim", description="swarmsim sweeps and plots (Python)")
    sub = p.add_subparsers(dest="command", required=True)
    s = sub.add_parser("sweep", help="run a parameter sweep and aggregate its results")
    s.add_argument("sweep", help="sweep YAML file")
    s.add_argument("--out", help="sweep folder (default: the file's `out:`, else runs/<file stem>)")
    s.add_argument("--workers", type=int, help="local runs at a time (default: CPU count)")
    s.add_argument("--scheduler", help="Dask scheduler address: run there instead of locally")
    s.add_argument("--no-progress", action="store_true", help="no progress bar")
    pl = sub.add_parser("plot", help="plot a run's outputs, or a metric of a sweep against a parameter")
    pl.add_argument("run_dir", help="a run folder, or a sweep folder (with --x and --y)")
    pl.add_argument("--out", help="folder for the plots (default: <folder>/plots)")
    pl.add_argument("--format", default="png", choices=["png", "svg", "pdf"])
    pl.add_argument("--x", help="sweep: the grid key on the x axis (a unique dotted suffix is enough)")
    pl.add_argument("--y", help="sweep: the metric, a dotted path of run.json's metrics")
    pl.add_argument("--hue", help="sweep: a second grid key, one line per value")
    pl.add_argument("--kinds", help="run: the event kinds of the timeline, comma-separated (default: all)")
    r = sub.add_parser("run", help="run a scenario with the C++ CLI")
    r.add_argument("scenario")
    r.add_argument("--seed", type=int)
    r.add_argument("--out")
    a = p.parse_args(argv)

    if a.command == "sweep":
        from swarmsim.sweep import run_sweep, Sweep
        out = a.out or a.sweep
        try:
            sweep = Sweep.from_yaml(a.sweep)
            out = a.out or sweep.out
            table = run_sweep(sweep, out=a.out, workers=a.workers, scheduler=a.scheduler,
                              progress=False if a.no_progress else None)
        except (OSError, ValueError, KeyError, yaml.YAMLError) as e:
            print(f"swarmsim sweep: {e}", file=sys.stderr)
            return 2
        except KeyboardInterrupt:
            print(f"swarmsim sweep: interrupted; finished runs are kept in {out}/runs, and the same "
                  f"command resumes", file=sys.stderr)
            return 130
        ok = int((table["status"] == "completed").sum()) if len(table) else 0
        print(f"swarmsim sweep: {ok}/{len(table)} runs completed; table in {out}/results.csv and results.parquet")
        return 0 if ok == len(table) else 1
    if a.command == "plot":
        from swarmsim.sweep_plot import SweepPlotError, is_sweep_dir, plot_sweep
        if is_sweep_dir(a.run_dir) or a.x or a.y:
            if not (a.x and a.y):
                print(f"swarmsim plot: {a.run_dir}: a sweep folder needs --x PARAM and --y METRIC",
                      file=sys.stderr)
                return 2
            try:
                print(plot_sweep(a.run_dir, a.x, a.y, a.hue, a.out, a.format))
            except SweepPlotError as e:
                print(f"swarmsim plot: {e}", file=sys.stderr)
                return 2
            return 0
        from swarmsim.plot import plot_run
        from swarmsim.runs import load
        kinds = [k.strip() for k in a.kinds.split(",") if k.strip()] if a.kinds else None
        try:
            result = load(a.run_dir)
            if result.status in _STATUS_SAYS:
                sim_time_s = result.run_json.get("sim_time_s", 0.0)
                print(f"swarmsim plot: {a.run_dir}: the run {_STATUS_SAYS[result.status]} "
                      f"(at {sim_time_s:.1f} s of sim time); plotting what it wrote", file=sys.stderr)
            paths = plot_run(result, a.out, a.format, kinds)
        except ValueError as e:
            print(f"swarmsim plot: {e}", file=sys.stderr)
            return 2
        for path in paths:
            print(path)
        return 0 if paths else 1
    from swarmsim.runs import RunError, run
    try:
        res = run(a.scenario, seed=a.seed, out=a.out, quiet=False)
    except RunError as e:
        print(e, file=sys.stderr)
        return e.returncode or 1
    print(f"swarmsim: outputs in {res.dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
