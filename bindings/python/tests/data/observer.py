"""A raw Python participant for the protocol tests: it commands nothing and
logs, once per simulated second, how many messages it received on each
channel and a digest of their bytes in input order. Any lost, duplicated or
reordered input changes its events."""
import hashlib
import json

from swarmsim import cosim
from swarmsim.lcmtypes import sim_event_batch_t, sim_event_t


class Observer(cosim.Model):
    def __init__(self, name):
        self.name = name
        self.counts = {cosim.SWARM_STATE: 0, cosim.RADIO_TX: 0, cosim.COMMANDS: 0}
        self.digest = hashlib.sha256()
        self.steps = 0

    def subscriptions(self):
        return sorted(self.counts)

    def step(self, window, inputs, out):
        self.steps += 1
        for channel in sorted(self.counts):
            for m in inputs.on(channel):
                self.counts[channel] += 1
                self.digest.update(m.data)
        if window.t_begin_ns % 1_000_000_000 == 0 and window.step > 0:
            batch = sim_event_batch_t()
            batch.source = self.name
            e = sim_event_t()
            e.t_ns, e.uav, e.kind = window.t_begin_ns, -1, "observed"
            e.detail = json.dumps({"counts": self.counts, "digest": self.digest.hexdigest()[:16]})
            batch.events = [e]
            batch.n_events = 1
            out.publish(cosim.EVENTS, window.t_begin_ns, batch)

    def done(self):
        return True  # the heartbeat module decides when the run ends

    def metrics(self):
        return {"steps": self.steps, "digest": self.digest.hexdigest(), **self.counts}


def make_model(context):
    return Observer(context.name)
