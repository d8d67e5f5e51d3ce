"""A ground station in Python: sends one "reconfigure" command on the bus.

At sim time `args.at_s` the module sends `reconfigure` to module `args.module`
(a reconfig module with `trigger: command`, or a MUSCOP mission with a
reconfiguration module, docs/reconfig.md). The command travels through the
lockstep like every other message, so a repeat of the run is bit-identical.
Run by scenarios/reconfig/command_linear_to_mesh_d.yaml and
scenarios/reconfig/muscop_command.yaml.
"""
from swarmsim.agent import Agent


class CommandSender(Agent):
    """Sends the command once, at `at_s`; commands no UAV."""

    def __init__(self, context):
        self.module = context.args["module"]
        self.at_ns = round(float(context.args["at_s"]) * 1e9)
        self.sent_ns = -1

    @property
    def done(self):
        return self.sent_ns >= 0

    def step(self, tick, act):
        if self.sent_ns < 0 and tick.t_end_ns > self.at_ns:
            self.sent_ns = max(tick.t_begin_ns, self.at_ns)
            act.module_command(self.sent_ns, self.module, "reconfigure")

    def metrics(self):
        return {"command_sent_s": self.sent_ns * 1e-9 if self.sent_ns >= 0 else -1.0}


def make_agents(context):
    """One sender: the host gives it UAV 0's view, which it does not use."""
    return [CommandSender(context)]
