"""Commands to other modules on the bus (swarmsim.commands, Actions.module_command)."""
import json

import pytest

import swarmsim
from swarmsim.commands import check_command, command_message

SCENARIO = {"modules": [
    {"module": "takeoff", "name": "takeoff", "params": {}},
    {"module": "muscop", "name": "muscop", "params": {"reconfigure_module": "reconfig"}},
    {"module": "reconfig", "name": "reconfig", "params": {"trigger": "command"}},
    {"module": "reconfig", "name": "timed", "params": {"trigger": "time"}},
    {"module": "muscop", "name": "lonely", "params": {"reconfigure_module": "nobody"}},
    {"module": "python", "name": "station", "params": {"script": "s.py"}},
]}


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
                               "takes no 'reconfigure'; modules that do: muscop, reconfig"),
])
def test_bad_commands_are_refused_with_what_is_allowed(module, command, error):
    with pytest.raises(ValueError) as e:
        check_command(SCENARIO, module, command)
    assert str(e.value) == error


STATION = """
from swarmsim.agent import Agent


class Station(Agent):
    def __init__(self, context):
        self.to = context.args["to"]
        self.done = False

    def step(self, tick, act):
        if not self.done:
            act.module_command(tick.t_begin_ns - 5, self.to, "reconfigure", speed=2)
            self.done = True


def make_agents(context):
    return [Station(context)]
"""


def station_scenario(tmp_path, to):
    script = tmp_path / "station.py"
    script.write_text(STATION)
    return {"name": "station", "duration_s": 2, "uavs": {"count": 2},
            "modules": [{"module": "python", "name": "station",
                         "params": {"script": str(script), "args": {"to": to}}}]}


@pytest.mark.parametrize("to, reason", [
    ("nobody", "swarmsim.module: error: module_command: no module named 'nobody' in the scenario, "
               "modules: station"),
    ("station", "module_command: module 'station' cannot take 'reconfigure': module: python takes no "
                "'reconfigure'; modules that do: muscop, reconfig"),
], ids=["no_such_module", "module_that_takes_no_command"])
def test_a_command_the_scenario_cannot_take_fails_the_run_with_the_reason(tmp_path, to, reason):
    with pytest.raises(swarmsim.RunError) as err:
        swarmsim.run(station_scenario(tmp_path, to), out=tmp_path / "run")
    log = (err.value.result.dir / "logs" / "station.log").read_text()
    assert reason in log


def test_a_raw_model_builds_the_message_itself():
    c = command_message("reconfig", "reconfigure", {"b": 1, "a": 2})
    assert (c.module, c.command, json.loads(c.params)) == ("reconfig", "reconfigure", {"a": 2, "b": 1})
    assert c.params == '{"a":2,"b":1}'
