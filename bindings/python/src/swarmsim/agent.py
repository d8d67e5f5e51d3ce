"""One agent per UAV, hosted as one participant (the C++ agent host, in Python).

An agent sees only its own UAV's on-board estimate and what its radio
received; it acts through commands to its own autopilot, radio packets and
log events. Agents never share memory: the host steps each with its own
inputs, and everything between UAVs crosses netsim.

    class MyAgent(swarmsim.agent.Agent):
        def step(self, tick, act):
            if tick.own.owned and not self.flying:
                act.arm(tick.t_begin_ns); act.takeoff(tick.t_begin_ns, 20.0)
                ...

Subscribes: SWARM_STATE, RADIO_RX. Publishes: COMMANDS, RADIO_TX, EVENTS, SWARM_COMMAND.
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any, Dict, List, Sequence

from swarmsim import cosim
from swarmsim.commands import check_command, command_message
from swarmsim.lcmtypes import (radio_packet_t, radio_rx_batch_t, radio_tx_batch_t, sim_event_batch_t,
                               sim_event_t, swarm_state_t, uav_command_batch_t, uav_command_t, uav_state_t)

# uav_state_t modes, for agents' convenience.
MODE_DISARMED = uav_state_t.MODE_DISARMED
MODE_ARMED = uav_state_t.MODE_ARMED
MODE_TAKEOFF = uav_state_t.MODE_TAKEOFF
MODE_HOLD = uav_state_t.MODE_HOLD
MODE_GOTO = uav_state_t.MODE_GOTO
MODE_VELOCITY = uav_state_t.MODE_VELOCITY
MODE_LAND = uav_state_t.MODE_LAND
MODE_FAILED = uav_state_t.MODE_FAILED


@dataclass
class OwnState:
    """The on-board view of the agent's own UAV at the end of the previous window."""
    id: int = 0                                          # UAV id
    t_ns: int = -1                                       # time of this estimate [ns]; -1 = none yet
    position_m: tuple = (0.0, 0.0, 0.0)                  # GNSS position estimate, ENU [m]
    velocity_mps: tuple = (0.0, 0.0, 0.0)                # velocity estimate, ENU [m/s]
    baro_altitude_m: float = 0.0                         # barometric altitude [m]
    battery_soc: float = 1.0                             # state of charge [0, 1]
    mode: int = 0                                        # uav_state_t.MODE_*
    gnss_valid: bool = True                              # GNSS fix present
    owned: bool = False                                  # this module commands the UAV now


@dataclass(frozen=True)
class Received:
    """A packet the agent's radio received."""
    src: int        # sending UAV id
    t_tx_ns: int    # when the sender enqueued it [ns]
    t_rx_ns: int    # when its reception ended [ns]
    data: bytes     # payload


@dataclass(frozen=True)
class Tick:
    """The window an agent advances through, and its inputs."""
    t_begin_ns: int            # window start [ns]
    t_end_ns: int              # window end, exclusive [ns]
    own: OwnState              # own UAV, as estimated at t_begin_ns
    received: List[Received]   # receptions since the last tick, by (t_rx_ns, src)


class Actions:
    """What an agent does in one window; collected by the host."""

    def __init__(self):
        self.packets: List[tuple] = []    # (t_ns, dst, data)
        self.commands: List[uav_command_t] = []
        self.events: List[tuple] = []     # (t_ns, kind, detail)
        self.module_commands: List[tuple] = []  # (t_ns, module, command, params)

    def send(self, t_ns: int, data: bytes, dst: int = -1) -> None:
        """Broadcasts `data` at `t_ns` (clamped into the window), or to UAV `dst` if >= 0."""
        self.packets.append((int(t_ns), int(dst), bytes(data)))

    def command(self, t_ns: int, kind: int, *, target_m: Sequence[float] = (0.0, 0.0, 0.0),
                speed_mps: float = 0.0, velocity_mps: Sequence[float] = (0.0, 0.0, 0.0),
                altitude_m: float = 0.0, command_id: int = 0) -> None:
        """Sends a command (uav_command_t.<KIND>) to the agent's own autopilot at `t_ns`."""
        c = uav_command_t()
        c.t_ns = int(t_ns)
        c.command_id = int(command_id)
        c.kind = int(kind)
        c.target_m = [float(v) for v in target_m]
        c.speed_mps = float(speed_mps)
        c.velocity_mps = [float(v) for v in velocity_mps]
        c.altitude_m = float(altitude_m)
        self.commands.append(c)

    def arm(self, t_ns: int, **kw) -> None:
        self.command(t_ns, uav_command_t.ARM, **kw)

    def takeoff(self, t_ns: int, altitude_m: float, **kw) -> None:
        self.command(t_ns, uav_command_t.TAKEOFF, altitude_m=altitude_m, **kw)

    def goto(self, t_ns: int, target_m: Sequence[float], speed_mps: float = 0.0, **kw) -> None:
        self.command(t_ns, uav_command_t.GOTO, target_m=target_m, speed_mps=speed_mps, **kw)

    def velocity(self, t_ns: int, velocity_mps: Sequence[float], **kw) -> None:
        self.command(t_ns, uav_command_t.VELOCITY, velocity_mps=velocity_mps, **kw)

    def hold(self, t_ns: int, **kw) -> None:
        self.command(t_ns, uav_command_t.HOLD, **kw)

    def land(self, t_ns: int, **kw) -> None:
        self.command(t_ns, uav_command_t.LAND, **kw)

    def module_command(self, t_ns: int, module: str, command: str, **params: Any) -> None:
        """Sends `command` (e.g. "reconfigure") to module `module` (its scenario name) over the
        bus at `t_ns` (clamped into the window): a ground-station broadcast that every agent
        of that module sees at the same simulation time, one step later. The host checks it
        against the scenario (`swarmsim.commands.check_command`) and logs a `command_sent`
        event. `params`: JSON-able parameters of the command."""
        self.module_commands.append((int(t_ns), str(module), str(command), params))

    def event(self, t_ns: int, kind: str, **detail: Any) -> None:
        """Logs event `kind` with fields `detail` (JSON-able values) at `t_ns`."""
        self.events.append((int(t_ns), str(kind), detail))


class Agent:
    """The behaviour of one UAV. Override step(); set `done` when finished."""

    done: bool = False  # True once this agent has finished its part (may also be a property)

    def step(self, tick: Tick, act: Actions) -> None:
        raise NotImplementedError

    def metrics(self) -> Dict[str, Any]:
        """This agent's metrics, gathered into the module's metrics as agents[i]."""
        return {}


def _is_done(agent) -> bool:
    d = getattr(agent, "done", False)
    return bool(d() if callable(d) else d)


def _dump(detail: Dict[str, Any]) -> str:
    return json.dumps(detail, separators=(",", ":"), sort_keys=True, allow_nan=False)


class AgentHost(cosim.Model):
    """A module's agents as one participant model: `agents[i]` drives UAV i."""

    def __init__(self, module: str, agents: Sequence[Agent], summarise=None, scenario=None):
        self.module = module
        self.agents = list(agents)
        self.own = [OwnState(id=i) for i in range(len(self.agents))]
        self._summarise = summarise  # optional callable(metrics dict) adding module-wide metrics
        self._scenario = scenario    # the resolved scenario, to check module commands against

    def subscriptions(self) -> List[str]:
        return [cosim.SWARM_STATE, cosim.RADIO_RX]

    def _update_own(self, inputs: cosim.Inputs) -> None:
        n = len(self.agents)
        for m in inputs.on(cosim.SWARM_STATE):
            state = m.decode(swarm_state_t)
            for uav in state.uavs:
                if not 0 <= uav.id < n:
                    continue
                own = self.own[uav.id]
                own.t_ns = state.header.t_ns
                own.position_m = tuple(uav.estimate.position_m)
                own.velocity_mps = tuple(uav.estimate.velocity_mps)
                own.baro_altitude_m = uav.baro_altitude_m
                own.battery_soc = uav.battery_soc
                own.mode = uav.mode
                own.gnss_valid = bool(uav.gnss_valid)
                own.owned = uav.owner == self.module

    def step(self, window: cosim.Window, inputs: cosim.Inputs, out: cosim.Outbox) -> None:
        self._update_own(inputs)
        n = len(self.agents)
        received: List[List[Received]] = [[] for _ in range(n)]
        for m in inputs.on(cosim.RADIO_RX):
            for rx in m.decode(radio_rx_batch_t).receptions:
                if 0 <= rx.dst < n:
                    received[rx.dst].append(Received(rx.src, rx.t_tx_ns, rx.t_rx_ns, bytes(rx.data)))
        tx = radio_tx_batch_t()
        commands = uav_command_batch_t()
        events = sim_event_batch_t()
        events.source = self.module
        for i, agent in enumerate(self.agents):
            inbox = sorted(received[i], key=lambda r: (r.t_rx_ns, r.src))  # stable, as in C++
            act = Actions()
            own = OwnState(**vars(self.own[i]))  # a copy: the agent cannot alter the host's view
            agent.step(Tick(window.t_begin_ns, window.t_end_ns, own, inbox), act)
            for t_ns, dst, data in act.packets:
                p = radio_packet_t()
                p.t_ns = min(max(t_ns, window.t_begin_ns), window.t_end_ns - 1)
                p.src = i
                p.dst = dst
                p.size = len(data)
                p.data = data
                tx.packets.append(p)
            for c in act.commands:
                c.uav = i
                c.owner = self.module
                commands.commands.append(c)
            for t_ns, kind, detail in act.events:
                e = sim_event_t()
                e.t_ns, e.uav, e.kind, e.detail = t_ns, i, kind, _dump(detail)
                events.events.append(e)
            for t_ns, module, command, params in act.module_commands:
                if self._scenario is not None:
                    check_command(self._scenario, module, command)
                t_ns = min(max(t_ns, window.t_begin_ns), window.t_end_ns - 1)
                out.publish(cosim.SWARM_COMMAND, t_ns, command_message(module, command, params))
                e = sim_event_t()
                e.t_ns, e.uav, e.kind = t_ns, -1, "command_sent"
                e.detail = _dump({"module": module, "command": command, "params": params})
                events.events.append(e)
        if tx.packets:
            tx.n_packets = len(tx.packets)
            out.publish(cosim.RADIO_TX, window.t_begin_ns, tx)
        if commands.commands:
            commands.n_commands = len(commands.commands)
            out.publish(cosim.COMMANDS, window.t_begin_ns, commands)
        if events.events:
            events.n_events = len(events.events)
            out.publish(cosim.EVENTS, window.t_begin_ns, events)

    def done(self) -> bool:
        return all(_is_done(a) for a in self.agents)

    def metrics(self) -> Dict[str, Any]:
        metrics: Dict[str, Any] = {"agents": [a.metrics() for a in self.agents]}
        if self._summarise is not None:
            self._summarise(metrics)
        return metrics
