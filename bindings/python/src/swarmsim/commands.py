"""Commands to other modules on the bus (SWARM_COMMAND, `swarm_command_t`).

A `module: python` participant sends them with `Actions.module_command` (an
agent) or `command_message` + `Outbox.publish` (a raw model). Every agent of
the receiving module sees a command at the same simulation time, one step
after it was sent, like every other message of the lockstep.

Which module takes which command comes from the modules' descriptors (the C++
scenario catalogue, `swarmsim schema --json` lists them): `check_command`
asks it before a command is sent, so that a typo fails the run with a clear
error instead of a silent no-op. The agent host checks every command its
agents send the same way.
"""
from __future__ import annotations

import json
from typing import Any, Dict

import yaml

from swarmsim.core.agent import command_refusal
from swarmsim.lcmtypes import swarm_command_t


def check_command(scenario: Dict[str, Any], module: str, command: str) -> None:
    """Raises ValueError unless the module named `module` of `scenario` (a resolved
    scenario dict) takes `command`."""
    refusal = command_refusal(yaml.safe_dump(scenario), module, command)
    if refusal:
        raise ValueError(f"module_command: {refusal}")


def command_message(module: str, command: str, params: Dict[str, Any] = None) -> swarm_command_t:
    """A `swarm_command_t` for `module` (its header is filled in by `Outbox.publish`)."""
    c = swarm_command_t()
    c.module = str(module)
    c.command = str(command)
    c.params = json.dumps(params or {}, separators=(",", ":"), sort_keys=True, allow_nan=False)
    return c
