"""swarmsim from Python: LCM types, agents in Python, runs, sweeps and plots.

    import swarmsim
    r = swarmsim.run("scenarios/quickstart.yaml", seed=3, out="runs/qs3")
    r.metrics, r.events, r.trajectories, r.radio, r.run_json
    r = swarmsim.load("runs/qs3")
    table = swarmsim.run_sweep("sweep.yaml")          # local process pool
    table = swarmsim.run_sweep("sweep.yaml", scheduler="tcp://host:8786")  # Dask

Submodules: `swarmsim.lcmtypes` (the bus types), `swarmsim.cosim` (raw
participant models), `swarmsim.agent` (agents, one per UAV),
`swarmsim.module` (the `module: python` entry point), `swarmsim.plot`.
See docs/python.md.
"""
import importlib

__version__ = "0.1.0"
__all__ = ["Result", "RunError", "Sweep", "find_cli", "flatten", "load", "run", "run_sweep"]

# Imported on first use, so that a participant (`python -m swarmsim.module`) does not
# pay for pandas and dask when it starts.
_LAZY = {"Result": ("swarmsim.runs", "Result"), "RunError": ("swarmsim.runs", "RunError"),
         "find_cli": ("swarmsim.runs", "find_cli"), "flatten": ("swarmsim.runs", "flatten"),
         "load": ("swarmsim.runs", "load"), "run": ("swarmsim.runs", "run"),
         "Sweep": ("swarmsim.sweep", "Sweep"), "run_sweep": ("swarmsim.sweep", "run_sweep")}


def __getattr__(name):
    if name in _LAZY:
        module, attr = _LAZY[name]
        return getattr(importlib.import_module(module), attr)
    raise AttributeError(f"module 'swarmsim' has no attribute {name!r}")
