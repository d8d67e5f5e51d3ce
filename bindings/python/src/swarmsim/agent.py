"""Agents in Python, one per UAV, hosted by the C++ agent host.

An agent sees only its own UAV's on-board estimate and what its radio
received; it acts through commands to its own autopilot, radio packets, log
events and bus commands to other modules. Agents never share memory: the host
(`AgentHost`, the C++ one of algorithms/common) steps each with its own
inputs, and everything between UAVs crosses netsim.

    class MyAgent(swarmsim.agent.Agent):
        def step(self, tick, act):
            if tick.own.owned and not self.flying:
                act.arm(tick.t_begin_ns); act.takeoff(tick.t_begin_ns, 20.0)
                ...

`tick` is a `Tick` (t_begin_ns, t_end_ns, own: `OwnState`, received: list of
`Received`, commands: list of `BusCommand`); `act` is an `Actions` (send,
command, arm, takeoff, goto, velocity, hold, land, event, module_command),
valid during the step only.

Subscribes: SWARM_STATE, RADIO_RX, PHASE, SWARM_COMMAND. Publishes: COMMANDS,
RADIO_TX, EVENTS, PHASE, SWARM_COMMAND.
"""
from __future__ import annotations

from typing import Any, Dict

from swarmsim.core.agent import Actions, AgentHost, BusCommand, HandOver, OwnState, Received, Tick  # noqa: F401
from swarmsim.lcmtypes import uav_state_t

# uav_state_t modes, for agents' convenience.
MODE_DISARMED = uav_state_t.MODE_DISARMED
MODE_ARMED = uav_state_t.MODE_ARMED
MODE_TAKEOFF = uav_state_t.MODE_TAKEOFF
MODE_HOLD = uav_state_t.MODE_HOLD
MODE_GOTO = uav_state_t.MODE_GOTO
MODE_VELOCITY = uav_state_t.MODE_VELOCITY
MODE_LAND = uav_state_t.MODE_LAND
MODE_FAILED = uav_state_t.MODE_FAILED


class Agent:
    """The behaviour of one UAV. Override step(); set `done` when finished.

    The host calls step(tick, act) once per window, reads `done` (an attribute, a
    property or a method) and, after the final window, metrics(). A script's class
    `Agent` is built as `Agent(uav_id, context)`: a subclass that does not define
    `__init__` gets `self.uav_id` and `self.context` from this one; one that does
    should call `super().__init__(uav_id, context)`."""

    done: bool = False  # True once this agent has finished its part

    def __init__(self, uav_id: int = -1, context: Any = None):
        self.uav_id = uav_id    # the UAV this agent flies (-1: not given)
        self.context = context  # the module's `swarmsim.module.Context` (None: not given)

    def step(self, tick: Tick, act: Actions) -> None:
        raise NotImplementedError

    def metrics(self) -> Dict[str, Any]:
        """This agent's metrics (JSON-able), gathered into the module's metrics as agents[i]."""
        return {}
