"""Commands to other modules on the bus (swarmsim.commands, Actions.module_command)."""
import json

import pytest

from swarmsim import cosim
from swarmsim.agent import Agent, AgentHost
from swarmsim.commands import check_command
from swarmsim.lcmtypes import sim_event_batch_t, swarm_command_t

SCENARIO = {"modules": [
    {"module": "takeoff", "name": "takeoff", "params": {}},
    {"module": "muscop", "name": "muscop", "params": {"reconfigure_module": "reconfig"}},
    {"module": "reconfig", "name": "reconfig", "params": {"trigger": "command"}},
    {"module": "reconfig", "name": "timed", "params": {"trigger": "time"}},
    {"module": "muscop", "name": "lonely", "params": {"reconfigure_module": "nobody"}},
    {"module": "python", "name": "station", "params": {"script": "s.py"}},
]}


class FakeTransport:
    def __init__(self):
        self.sent = []

    def publish(self, channel, data):
        self.sent.append((channel, data))


class Station(Agent):
    def __init__(self, module, command):
        self.module, self.command = module, command

    def step(self, tick, act):
        act.module_command(tick.t_begin_ns - 5, self.module, self.command, speed=2)


def test_the_modules_that_take_reconfigure_pass():
    check_command(SCENARIO, "muscop", "reconfigure")
    check_command(SCENARIO, "reconfig", "reconfigure")


@pytest.mark.parametrize("module, command, error", [
    ("muscop", "dance", "module_command: unknown command 'dance', allowed: reconfigure"),
    ("recon", "reconfigure", "module_command: no module named 'recon' in the scenario, "
                             "modules: takeoff, muscop, reconfig, timed, lonely, station"),
    ("timed", "reconfigure", "module_command: module 'timed' cannot take 'reconfigure': "
                             "its params.trigger is 'time': set trigger: command"),
    ("lonely", "reconfigure", "module_command: module 'lonely' cannot take 'reconfigure': "
                              "its params.reconfigure_module 'nobody' is not a module of the scenario"),
    ("takeoff", "reconfigure", "module_command: module 'takeoff' cannot take 'reconfigure': module: takeoff "
                               "takes no commands; 'reconfigure' goes to a muscop module or a reconfig module "
                               "with trigger: command"),
])
def test_bad_commands_are_refused_with_what_is_allowed(module, command, error):
    with pytest.raises(ValueError) as e:
        check_command(SCENARIO, module, command)
    assert str(e.value) == error


def test_the_host_publishes_the_command_inside_the_window_and_logs_it():
    t = FakeTransport()
    out = cosim.Outbox(t, "run", sender=6)
    out.begin_step(100)
    host = AgentHost("station", [Station("reconfig", "reconfigure")], scenario=SCENARIO)
    host.step(cosim.Window(100, 1_000_000_000, 1_010_000_000, False), cosim.Inputs(), out)
    channels = [ch for ch, _ in t.sent]
    assert channels == ["SWARMSIM/run/SWARM_COMMAND", "SWARMSIM/run/EVENTS"]
    c = swarm_command_t.decode(t.sent[0][1])
    assert (c.header.t_ns, c.module, c.command, json.loads(c.params)) == (1_000_000_000, "reconfig", "reconfigure",
                                                                         {"speed": 2})
    e = sim_event_batch_t.decode(t.sent[1][1]).events[0]
    assert (e.t_ns, e.uav, e.kind) == (1_000_000_000, -1, "command_sent")


def test_the_host_refuses_a_command_the_scenario_cannot_take():
    out = cosim.Outbox(FakeTransport(), "run", sender=6)
    out.begin_step(0)
    host = AgentHost("station", [Station("timed", "reconfigure")], scenario=SCENARIO)
    with pytest.raises(ValueError, match="its params.trigger is 'time'"):
        host.step(cosim.Window(0, 0, 10_000_000, False), cosim.Inputs(), out)
