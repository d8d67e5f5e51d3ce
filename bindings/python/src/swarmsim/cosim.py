"""Raw participants: a Python model stepped by the C++ co-simulation participant.

The lockstep itself (STEP/READY, resends, the transports: shared memory and
LCM, bus loss) is the C++ participant of interface/include/swarmsim/cosim/,
bound in `swarmsim.core.cosim`; `python -m swarmsim.module` runs it
(docs/cosim.md, docs/python.md). A script's `make_model(context)` returns a
`Model`: on every step it gets the window, the messages the others published
in the previous step on its channels (`Inputs`, in (t_ns, sender, seq) order)
and an `Outbox` to publish on.

Channel names are the short names of interface/include/swarmsim/interface/channels.h.
"""
from __future__ import annotations

from typing import List

from swarmsim.core.cosim import (CAMERA, CAMERA_CONTROL, COMMANDS, DATA_CHANNELS, EVENTS, FAULTS,  # noqa: F401
                                 METRICS, PHASE, RADIO_RX, RADIO_TX, SWARM_COMMAND, SWARM_STATE,
                                 Header, Inputs, Message, Outbox, Window)


class Model:
    """What a raw participant simulates. Subclasses hold their own state."""

    def subscriptions(self) -> List[str]:
        """Short names of the data channels the model reads."""
        return []

    def step(self, window: Window, inputs: Inputs, out: Outbox) -> None:
        """Advances through `window`, given what others published in the previous step.
        `inputs` and `out` are valid during the call only."""

    def done(self) -> bool:
        """True once the model has nothing more to do (lets a run end early)."""
        return False

    def metrics(self) -> dict:
        """Summary metrics (a JSON-able dict), published once after the final window."""
        return {}
