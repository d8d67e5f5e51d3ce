"""`python -m swarmsim.module SCRIPT <participant flags>`: a Python module as a participant.

`swarmsim run` starts this for every `module: python` entry of a scenario, with
the same flags as the C++ module programs (docs/cosim.md):

    (--shm-bus NAME | --lcm-url URL) --run-id ID --id N --name NAME --scenario FILE --out DIR
    [--module-index I] [--bus-loss P] [--bus-chunk-bytes N] [--coordinator-timeout S]

The participant is the C++ one (`swarmsim.core.cosim.participant_main`): the
same lockstep, transports and error reporting as every C++ participant.

SCRIPT is a .py file or a dotted module name (the scenario's `params.script`,
made absolute by the coordinator). It defines one of, looked up in this order:

- `make_model(context)` -> a `swarmsim.cosim.Model` (a raw participant);
- `make_agents(context)` -> a list of `swarmsim.agent.Agent`, one per UAV;
- a class `Agent`, built once per UAV as `Agent(uav_id, context)`;

and optionally `summarise(metrics, context)` to add module-wide metrics to
`{"agents": [...]}`: it may change `metrics` in place or return a dict, whose keys are
added to (or replace those of) the module's metrics. `context` is a `Context`.
"""
from __future__ import annotations

import importlib
import importlib.util
import os
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict

from swarmsim.agent import AgentHost
from swarmsim.core.cosim import participant_main
from swarmsim.core.random import RandomStream, StreamComponent
from swarmsim.runs import load_yaml

PROGRAM = "swarmsim.module"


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

    def rng(self, uav: int, purpose: int = 0) -> RandomStream:
        """The random stream of (this module, `uav`, `purpose`): the core stream family
        (component MODULE, entity = module index << 32 | uav), derived from the run's seed."""
        entity = (self.module_index << 32) | int(uav)
        return RandomStream(RandomStream.key(self.seed, StreamComponent.MODULE, purpose, entity))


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


def build_model(script_module, context: Context, scenario_text: str = None):
    """The participant model a script defines (see the module docstring): the script's
    raw model, or an `AgentHost` of its agents. `scenario_text`: the resolved scenario's
    YAML, to check the commands the agents send against."""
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
                     summarise=_summariser(summarise, context) if summarise else None,
                     scenario=scenario_text)


def _summariser(summarise, context: Context):
    """The script's `summarise(metrics, context)` as the host calls it: a returned dict is
    merged into `metrics`; anything else but None is an error naming the script."""
    def call(metrics: Dict[str, Any]) -> None:
        extra = summarise(metrics, context)
        if extra is None:
            return
        if not isinstance(extra, dict):
            raise TypeError(f"summarise() returned {type(extra).__name__}: return a dict of metrics "
                            f"(or None after changing `metrics` in place)")
        metrics.update(extra)
    return call


def main(argv=None) -> int:
    """Runs SCRIPT as a participant with the flags that follow it; returns the exit code."""
    args = list(sys.argv[1:] if argv is None else argv)
    if not args or args[0].startswith("-"):
        print(f"usage: python -m {PROGRAM} SCRIPT (--shm-bus NAME | --lcm-url URL) --run-id ID "
              f"--id N --name NAME --scenario FILE --out DIR [--module-index I] [--bus-loss P] "
              f"[--bus-chunk-bytes N] [--coordinator-timeout S]", file=sys.stderr)
        return 2
    script, flags = args[0], args[1:]

    def make_model(participant):
        # Said before the slow part, so that a module that misses the join deadline
        # has a log that says how far it got.
        print(f"{PROGRAM}: {participant.name}: loading {participant.scenario_path} and {script}",
              file=sys.stderr, flush=True)
        text = Path(participant.scenario_path).read_text()
        context = Context(participant.name, participant.id, participant.run_id, load_yaml(text),
                          participant.out_dir, participant.module_index)
        return build_model(load_script(script), context, text)

    return participant_main(flags, PROGRAM, make_model)


if __name__ == "__main__":
    sys.exit(main())
