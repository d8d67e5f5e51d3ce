"""`python -m swarmsim` / `swarmsim-py`: sweeps and plots (the C++ `swarmsim` delegates to it).

    swarmsim sweep SWEEP.yaml [--out DIR] [--workers N] [--scheduler ADDR] [--no-progress]
    swarmsim plot RUN_DIR [--out DIR] [--format png|svg|pdf]
    swarmsim-py run SCENARIO [--seed S] [--out DIR]      (the same as the C++ `swarmsim run`)
"""
from __future__ import annotations

import argparse
import sys


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="swarmsim", description="swarmsim sweeps and plots (Python)")
    sub = p.add_subparsers(dest="command", required=True)
    s = sub.add_parser("sweep", help="run a parameter sweep and aggregate its results")
    s.add_argument("sweep", help="sweep YAML file")
    s.add_argument("--out", help="sweep folder (default: the file's `out:`, else runs/<file stem>)")
    s.add_argument("--workers", type=int, help="local runs at a time (default: CPU count)")
    s.add_argument("--scheduler", help="Dask scheduler address: run there instead of locally")
    s.add_argument("--no-progress", action="store_true", help="no progress bar")
    pl = sub.add_parser("plot", help="plot a run's outputs")
    pl.add_argument("run_dir")
    pl.add_argument("--out", help="folder for the plots (default: RUN_DIR/plots)")
    pl.add_argument("--format", default="png", choices=["png", "svg", "pdf"])
    r = sub.add_parser("run", help="run a scenario with the C++ CLI")
    r.add_argument("scenario")
    r.add_argument("--seed", type=int)
    r.add_argument("--out")
    a = p.parse_args(argv)

    if a.command == "sweep":
        from swarmsim.sweep import run_sweep, Sweep
        sweep = Sweep.from_yaml(a.sweep)
        out = a.out or sweep.out
        try:
            table = run_sweep(sweep, out=a.out, workers=a.workers, scheduler=a.scheduler,
                              progress=False if a.no_progress else None)
        except KeyboardInterrupt:
            print(f"swarmsim sweep: interrupted; finished runs are kept in {out}/runs, and the same "
                  f"command resumes", file=sys.stderr)
            return 130
        ok = int((table["status"] == "completed").sum()) if len(table) else 0
        print(f"swarmsim sweep: {ok}/{len(table)} runs completed; table in {out}/results.csv and results.parquet")
        return 0 if ok == len(table) else 1
    if a.command == "plot":
        from swarmsim.plot import plot_run
        from swarmsim.runs import load
        paths = plot_run(load(a.run_dir), a.out, a.format)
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
