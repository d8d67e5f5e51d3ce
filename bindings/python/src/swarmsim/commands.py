"""Commands to other modules on the bus (SWARM_COMMAND, `swarm_command_t`).

A `module: python` participant sends them with `Actions.module_command` (an
agent) or `command_message` + `Outbox.publish` (a raw model). Every agent of
the receiving module sees a command at the same simulation time, one step
after it was sent, like every other message of the lockstep.

`check_command` checks a command against the scenario before it is sent, so
that a typo fails the run with a clear error instead of a silent no-op.
"""
from __future__ import annotations

import json
from typing import Any, Dict

from swarmsim.lcmtypes import swarm_command_t

# Commands modules take, and which modules take them (docs/reconfig.md).
COMMANDS = {
    "reconfigure": "reconfig (params.trigger: command): plan the new formation now; "
                   "muscop: hand the swarm to its reconfigure_module at once, hovering",
}


def _why_not(module: Dict[str, Any], names, command: str) -> str:
    """Why `module` (a resolved scenario entry) cannot take `command`; "" if it can."""
    kind, params = module["module"], module.get("params") or {}
    if kind == "reconfig":
        if params.get("trigger", "time") != "command":
            return "its params.trigger is 'time': set trigger: command"
        return ""
    if kind == "muscop":
        target = params.get("reconfigure_module", "reconfig")
        if target not in names:
            return f"its params.reconfigure_module '{target}' is not a module of the scenario"
        return ""
    return f"module: {kind} takes no commands; '{command}' goes to a muscop module or a reconfig module with trigger: command"


def check_command(scenario: Dict[str, Any], module: str, command: str) -> None:
    """Raises ValueError unless module `module` of `scenario` (a resolved scenario dict)
    takes `command`."""
    if command not in COMMANDS:
        raise ValueError(f"module_command: unknown command '{command}', allowed: {', '.join(sorted(COMMANDS))}")
    modules = scenario.get("modules") or []
    names = [m.get("name", m["module"]) for m in modules]
    if module not in names:
        raise ValueError(f"module_command: no module named '{module}' in the scenario, modules: {', '.join(names)}")
    reason = _why_not(modules[names.index(module)], names, command)
    if reason:
        raise ValueError(f"module_command: module '{module}' cannot take '{command}': {reason}")


def command_message(module: str, command: str, params: Dict[str, Any] = None) -> swarm_command_t:
    """A `swarm_command_t` for `module` (its header is filled in by `Outbox.publish`)."""
    c = swarm_command_t()
    c.module = str(module)
    c.command = str(command)
    c.params = json.dumps(params or {}, separators=(",", ":"), sort_keys=True, allow_nan=False)
    return c
