"""`python -m swarmsim.module SCRIPT <participant flags>`: a Python module as a participant.

`swarmsim run` starts this for every `module: python` entry of a scenario, with
the same flags as the C++ participants:

    --lcm-url URL --run-id ID --id N --name NAME --scenario FILE --out DIR
    [--module-index I] [--bus-loss P] [--coordinator-timeout S]

SCRIPT is a .py file or a dotted module name (the scenario's `params.script`,
made absolute by the coordinator). It defines one of, looked up in this order:

- `make_model(context)` -> a `swarmsim.cosim.Model` (a raw participant);
- `make_agents(context)` -> a list of `swarmsim.agent.Agent`, one per UAV;
- a class `Agent`, built once per UAV as `Agent(uav_id, context)`;

and optionally `summarise(metrics, context)` to add module-wide metrics to
`{"agents": [...]}`. `context` is a `Context`.
"""
from __future__ import annotations

import argparse
import ctypes
import importlib
import importlib.util
import os
import signal
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict

import numpy as np
import yaml

from swarmsim import cosim
from swarmsim.agent import AgentHost


@dataclass
class Context:
    """What a Python module knows when it builds its agents."""
    name: str                  # participant name (the command owner)
    id: int                    # participant id
    run_id: str                # run id of the bus
    scenario: Dict[str, Any]   # the resolved scenario (scenario.resolved.yaml)
    out_dir: str               # the run's output folder
    module_index: int          # index in `modules:`

    @property
    def params(self) -> Dict[str, Any]:
        """This module's `params` (`script`, `args`)."""
        return self.scenario["modules"][self.module_index]["params"]

    @property
    def args(self) -> Dict[str, Any]:
        """The free-form `params.args` map of the scenario."""
        return self.params.get("args") or {}

    @property
    def uav_count(self) -> int:
        return int(self.scenario["uavs"]["count"])

    @property
    def seed(self) -> int:
        return int(self.scenario["seed"])

    def rng(self, uav: int) -> np.random.Generator:
        """An independent random stream for (this module, `uav`), derived from the run's seed."""
        return np.random.default_rng([self.seed, 1000 + self.module_index, uav])


def load_script(script: str):
    """Imports `script`: a path to a .py file, or a dotted module name."""
    if script.endswith(".py") or os.sep in script:
        path = Path(script)
        if not path.is_file():
            raise FileNotFoundError(f"python module script {script} does not exist")
        spec = importlib.util.spec_from_file_location(f"swarmsim_user_{path.stem}", path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[spec.name] = module
        spec.loader.exec_module(module)
        return module
    return importlib.import_module(script)


def build_model(script_module, context: Context) -> cosim.Model:
    """The participant model a script defines (see the module docstring)."""
    if hasattr(script_module, "make_model"):
        return script_module.make_model(context)
    if hasattr(script_module, "make_agents"):
        agents = list(script_module.make_agents(context))
    elif hasattr(script_module, "Agent"):
        agents = [script_module.Agent(i, context) for i in range(context.uav_count)]
    else:
        raise AttributeError(f"{script_module.__name__} defines none of make_model, make_agents, Agent")
    summarise = getattr(script_module, "summarise", None)
    return AgentHost(context.name, agents,
                     summarise=(lambda m: summarise(m, context)) if summarise else None,
                     scenario=context.scenario)


def parse_args(argv):
    p = argparse.ArgumentParser(prog="python -m swarmsim.module",
                                description="a swarmsim co-simulation participant written in Python, "
                                            "started by `swarmsim run`")
    p.add_argument("script", help=".py file or dotted module name")
    p.add_argument("--lcm-url", required=True)
    p.add_argument("--run-id", required=True)
    p.add_argument("--id", type=int, required=True)
    p.add_argument("--name", required=True)
    p.add_argument("--scenario", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--module-index", type=int, default=-1)
    p.add_argument("--bus-loss", type=float, default=0.0)
    p.add_argument("--coordinator-timeout", type=float, default=10.0)
    a = p.parse_args(argv)
    if a.id < 1:
        p.error("--id must be >= 1")
    if not 0.0 <= a.bus_loss <= 0.9:
        p.error("--bus-loss must be in [0, 0.9]")
    return a


def _die_with_parent() -> None:
    """A participant never outlives its coordinator (PR_SET_PDEATHSIG, as the C++ ones)."""
    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGTERM))  # PR_SET_PDEATHSIG = 1
    except (OSError, AttributeError):
        pass


def main(argv=None) -> int:
    _die_with_parent()
    a = parse_args(sys.argv[1:] if argv is None else argv)
    prog = f"swarmsim.module[{a.name}]"
    try:
        with open(a.scenario) as f:
            scenario = yaml.safe_load(f)
        context = Context(a.name, a.id, a.run_id, scenario, a.out, a.module_index)
        model = build_model(load_script(a.script), context)
        transport = cosim.LcmTransport(a.lcm_url, a.run_id)
        if a.bus_loss > 0:
            transport = cosim.LossyTransport(transport, a.bus_loss, a.id * 7919)
        options = cosim.ParticipantOptions(a.name, a.id, a.run_id, coordinator_timeout_s=a.coordinator_timeout)
        participant = cosim.Participant(options, transport)
        participant.run(model)
        print(f"{prog}: STOP after {participant.steps_done} steps", file=sys.stderr, flush=True)
        return 0
    except Exception as e:  # reported like the C++ participants: "<program>: error: <what>"
        import traceback
        traceback.print_exc()
        print(f"{prog}: error: {e}", file=sys.stderr, flush=True)
        return 1


if __name__ == "__main__":
    sys.exit(main())
