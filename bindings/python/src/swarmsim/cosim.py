"""The co-simulation participant protocol in Python (docs/cosim.md).

A Python participant is a first-class member of a run: it follows the same
STEP/READY lockstep as the C++ participants (interface/src/cosim/), so a run
with Python modules is as deterministic as one without.

On STEP k the participant makes sure it holds every message that the others
published in step k-1 on the channels it reads (asking with RESEND for what
the manifest announces and it lacks), hands them to its model sorted by
(t_ns, sender, seq), lets the model advance through the window and publish,
then answers READY k with its per-channel counts. In the FINISH step it also
publishes its METRICS; it exits on STOP, and gives up when the coordinator has
been silent for `coordinator_timeout_s`.

Subscribes: STEP, RESEND, the model's data channels. Publishes: HELLO and
READY (on port+1, which only the coordinator reads), the model's data
channels, METRICS.
"""
from __future__ import annotations

import json
import os
import random
import re
import select
import struct
import time
from collections import deque
from dataclasses import dataclass
from typing import Callable, Dict, Iterable, List, Optional, Protocol, Sequence, Tuple

from swarmsim.lcmtypes import (cosim_hello_t, cosim_ready_t, cosim_resend_t, cosim_step_t,
                               metrics_t)

VERSION = "0.1.0"

# Channel short names (interface/include/swarmsim/interface/channels.h).
HELLO = "HELLO"
STEP = "STEP"
READY = "READY"
RESEND = "RESEND"
SWARM_STATE = "SWARM_STATE"
COMMANDS = "COMMANDS"
RADIO_TX = "RADIO_TX"
RADIO_RX = "RADIO_RX"
EVENTS = "EVENTS"
FAULTS = "FAULTS"
PHASE = "PHASE"
CAMERA = "CAMERA"
SWARM_COMMAND = "SWARM_COMMAND"
METRICS = "METRICS"

HISTORY_STEPS = 32  # steps an outbox keeps for resending
_HEADER = struct.Struct(">qiqi")  # cosim_header_t: t_ns, sender, step, seq
_FINGERPRINT_BYTES = 8


def prefix(run_id: str) -> str:
    """Prefix of every channel of run `run_id`: "SWARMSIM/<run_id>/"."""
    return f"SWARMSIM/{run_id}/"


class ParticipantError(RuntimeError):
    """The run cannot go on (coordinator silent, data lost for good)."""


@dataclass(frozen=True)
class Header:
    """The envelope every data message carries first."""
    t_ns: int    # simulation time the message refers to [ns]
    sender: int  # participant id of the publisher
    step: int    # lockstep step in which it was published
    seq: int     # 0-based sequence number per (sender, channel, step)


def decode_header(data: bytes) -> Optional[Header]:
    """The envelope of an encoded data message, or None if it is too short."""
    if len(data) < _FINGERPRINT_BYTES + _HEADER.size:
        return None
    return Header(*_HEADER.unpack_from(data, _FINGERPRINT_BYTES))


@dataclass
class Message:
    """One data message: short channel, envelope, the whole LCM encoding."""
    channel: str
    header: Header
    data: bytes

    def decode(self, lcm_type):
        """Decodes the message as `lcm_type` (a class of swarmsim.lcmtypes)."""
        return lcm_type.decode(self.data)


def input_order(m: Message) -> Tuple[int, int, int]:
    """Inputs are consumed by (t_ns, sender, seq), never by arrival."""
    return (m.header.t_ns, m.header.sender, m.header.seq)


@dataclass(frozen=True)
class Window:
    """The window a step covers."""
    step: int        # step index k, from 0
    t_begin_ns: int  # window start [ns]
    t_end_ns: int    # window end, exclusive [ns]
    final: bool      # the last window of the run


class Inputs:
    """The messages of one step, per channel, in input order."""

    def __init__(self, by_channel: Optional[Dict[str, List[Message]]] = None):
        self._by_channel = by_channel or {}

    def on(self, channel: str) -> List[Message]:
        """Messages on `channel`, sorted by (t_ns, sender, seq); empty if none."""
        return self._by_channel.get(channel, [])

    def all(self) -> Dict[str, List[Message]]:
        """Every channel that has messages, in name order."""
        return dict(sorted(self._by_channel.items()))


@dataclass
class Missing:
    """Sequence numbers missing from one (sender, channel) of a step."""
    sender: int
    channel: str
    seqs: List[int]


class Inbox:
    """Received data, deduplicated by (step, sender, channel, seq)."""

    def __init__(self, self_id: int):
        self._self = self_id
        self._watched: set = set()
        self._oldest_wanted = 0
        self._by_step: Dict[int, Dict[Tuple[int, str, int], Message]] = {}

    def watch(self, channel: str) -> None:
        self._watched.add(channel)

    def watches(self, channel: str) -> bool:
        return channel in self._watched

    def add(self, message: Message) -> bool:
        """Stores a message; False if unwatched, its own, too old, or a duplicate."""
        h = message.header
        if not self.watches(message.channel) or h.sender == self._self or h.step < self._oldest_wanted:
            return False
        step = self._by_step.setdefault(h.step, {})
        key = (h.sender, message.channel, h.seq)
        if key in step:
            return False
        step[key] = message
        return True

    def missing_for(self, step: int, manifest: Iterable) -> List[Missing]:
        """What is missing of `step` against `manifest` (cosim_count_t entries)."""
        have = self._by_step.get(step, {})
        result = []
        for entry in manifest:
            if entry.sender == self._self or not self.watches(entry.channel):
                continue
            seqs = [s for s in range(entry.count) if (entry.sender, entry.channel, s) not in have]
            if seqs:
                result.append(Missing(entry.sender, entry.channel, seqs))
        return result

    def take(self, step: int) -> Inputs:
        """Removes and returns the messages of `step`, forgetting every older step."""
        by_channel: Dict[str, List[Message]] = {}
        for message in self._by_step.get(step, {}).values():
            by_channel.setdefault(message.channel, []).append(message)
        for messages in by_channel.values():
            messages.sort(key=input_order)
        for k in [k for k in self._by_step if k <= step]:
            del self._by_step[k]
        self._oldest_wanted = step + 1
        return Inputs(by_channel)


class Transport(Protocol):
    """What the participant needs of a bus."""

    def publish(self, channel: str, data: bytes) -> None: ...
    def set_handler(self, handler: Callable[[str, bytes], None]) -> None: ...
    def poll(self, timeout_s: float) -> int: ...


class Outbox:
    """Publication side: fills envelopes, counts per channel, keeps 32 steps to resend."""

    def __init__(self, transport: Transport, run_id: str, sender: int):
        self._transport = transport
        self._prefix = prefix(run_id)
        self._sender = sender
        self._step = -1
        self._counts: Dict[str, int] = {}
        self._history: deque = deque(maxlen=HISTORY_STEPS)  # (step, [(channel, seq, bytes)])

    def begin_step(self, step: int) -> None:
        self._step = step
        self._counts = {}
        self._history.append((step, []))

    def publish(self, channel: str, t_ns: int, message) -> None:
        """Publishes LCM data message `message` (its first field is `header`) on `channel`."""
        seq = self._counts.get(channel, 0)
        self._counts[channel] = seq + 1
        h = message.header
        h.t_ns, h.sender, h.step, h.seq = int(t_ns), self._sender, self._step, seq
        data = message.encode()
        self._transport.publish(self._prefix + channel, data)
        self._history[-1][1].append((channel, seq, data))

    def counts(self) -> Dict[str, int]:
        """Messages published on each channel during the current step, by channel name."""
        return dict(sorted(self._counts.items()))

    def resend(self, step: int, channel: str, seqs: Sequence[int]) -> bool:
        """Publishes again messages `seqs` of (`step`, `channel`); False if no longer kept."""
        wanted = set(seqs)
        for kept_step, messages in self._history:
            if kept_step != step:
                continue
            for ch, seq, data in messages:
                if ch == channel and seq in wanted:
                    self._transport.publish(self._prefix + channel, data)
            return True
        return False


class Model:
    """What a participant simulates. Subclasses hold their own state."""

    def subscriptions(self) -> List[str]:
        """Short names of the data channels the model reads."""
        return []

    def step(self, window: Window, inputs: Inputs, out: Outbox) -> None:
        """Advances through `window`, given what others published in the previous step."""

    def done(self) -> bool:
        """True once the model has nothing more to do (lets a run end early)."""
        return False

    def metrics(self) -> dict:
        """Summary metrics (a JSON-able dict), published once after the final window."""
        return {}


def upstream_url(url: str) -> str:
    """The coordinator's own bus (HELLO, READY): the same group on the next port."""
    m = re.match(r"^(udpm://[^:/?]+:)(\d+)(.*)$", url)
    if not m:
        raise ValueError(f"LCM URL {url} is not of the form udpm://GROUP:PORT[?options]")
    return f"{m.group(1)}{int(m.group(2)) + 1}{m.group(3)}"


class LcmTransport:
    """The LCM bus of a run, as a participant sees it (LcmTransport of the C++ library)."""

    def __init__(self, url: str, run_id: str):
        import lcm  # the PyPI package `lcm`
        self._down = lcm.LCM(url)          # STEP, RESEND and data: everyone listens
        self._up = lcm.LCM(upstream_url(url))  # HELLO and READY: only the coordinator listens
        self._handler: Optional[Callable[[str, bytes], None]] = None
        self._down.subscribe(re.escape(prefix(run_id)) + ".*", self._on_message)

    def _on_message(self, channel: str, data: bytes) -> None:
        if self._handler is not None:
            self._handler(channel, data)

    def publish(self, channel: str, data: bytes) -> None:
        bus = self._up if channel.endswith(READY) or channel.endswith(HELLO) else self._down
        bus.publish(channel, data)

    def set_handler(self, handler: Callable[[str, bytes], None]) -> None:
        self._handler = handler

    def poll(self, timeout_s: float) -> int:
        """Handles every message that arrives within `timeout_s`; returns how many."""
        fd = self._down.fileno()
        handled = 0
        wait = max(0.0, timeout_s)
        while select.select([fd], [], [], wait if handled == 0 else 0)[0]:
            self._down.handle()
            handled += 1
        return handled


class LossyTransport:
    """Testing: drops a fraction of the received messages (--bus-loss)."""

    def __init__(self, inner: Transport, drop_fraction: float, seed: int):
        self._inner = inner
        self._drop = drop_fraction
        self._rng = random.Random(seed)
        self.dropped = 0

    def publish(self, channel: str, data: bytes) -> None:
        self._inner.publish(channel, data)

    def set_handler(self, handler: Callable[[str, bytes], None]) -> None:
        def lossy(channel: str, data: bytes) -> None:
            if self._rng.random() < self._drop:
                self.dropped += 1
                return
            handler(channel, data)
        self._inner.set_handler(lossy)

    def poll(self, timeout_s: float) -> int:
        return self._inner.poll(timeout_s)


@dataclass
class ParticipantOptions:
    """Settings of one participant process."""
    name: str
    id: int
    run_id: str
    coordinator_timeout_s: float = 10.0  # silence of the coordinator after which it gives up
    retry_interval_s: float = 0.002      # first delay before a RESEND is repeated (doubles to 0.1 s)


class Participant:
    """Runs one model in lockstep with the coordinator."""

    def __init__(self, options: ParticipantOptions, transport: Transport):
        self.options = options
        self._transport = transport
        self._prefix = prefix(options.run_id)
        self._inbox = Inbox(options.id)
        self._outbox = Outbox(transport, options.run_id, options.id)
        self._completed = -1
        self._stop = False
        self._last_ready: Optional[bytes] = None
        self._steps: deque = deque()
        self._last_heard = time.monotonic()
        self.steps_done = 0
        transport.set_handler(self._on_message)

    def _on_message(self, channel: str, data: bytes) -> None:
        if not channel.startswith(self._prefix):
            return
        name = channel[len(self._prefix):]
        if name == STEP:
            try:
                step = cosim_step_t.decode(data)
            except ValueError:
                return
            self._last_heard = time.monotonic()
            for queued in self._steps:
                if queued.step == step.step and queued.command == step.command:
                    return  # a retry of one already queued
            self._steps.append(step)
        elif name == RESEND:
            try:
                request = cosim_resend_t.decode(data)
            except ValueError:
                return
            if request.sender == self.options.id:
                self._outbox.resend(request.step, request.channel, request.seqs)
        elif name not in (HELLO, READY) and self._inbox.watches(name):
            header = decode_header(data)
            if header is not None:
                self._inbox.add(Message(name, header, bytes(data)))

    def run(self, model: Model) -> None:
        """Runs until the coordinator says STOP. Raises ParticipantError."""
        for channel in model.subscriptions():
            self._inbox.watch(channel)
        self._last_heard = time.monotonic()
        started = False
        next_hello = time.monotonic()
        while not self._stop:
            if not started and time.monotonic() >= next_hello:
                self._publish_hello()
                next_hello = time.monotonic() + 0.2
            self._transport.poll(0.05)
            while self._steps and not self._stop:
                step = self._steps.popleft()
                started = True
                if step.command == cosim_step_t.STOP:
                    self._stop = True
                elif step.step == self._completed and self._last_ready is not None:
                    self._transport.publish(self._prefix + READY, self._last_ready)
                elif step.step == self._completed + 1:
                    self._gather_inputs(step)
                    self._advance(model, step)
                elif step.step > self._completed + 1:
                    raise ParticipantError(
                        f"{self.options.name}: STEP {step.step} arrived before step "
                        f"{self._completed + 1} was done (two coordinators on one run id?)")
            if time.monotonic() - self._last_heard > self.options.coordinator_timeout_s:
                raise ParticipantError(f"{self.options.name}: the coordinator has been silent for "
                                       f"{self.options.coordinator_timeout_s} s")

    def _gather_inputs(self, step) -> None:
        if step.step == 0:
            return
        since = time.monotonic()
        wait = self.options.retry_interval_s
        self._transport.poll(0)
        while True:
            missing = self._inbox.missing_for(step.step - 1, step.counts)
            if not missing:
                return
            if time.monotonic() - since > self.options.coordinator_timeout_s:
                m = missing[0]
                raise ParticipantError(f"{self.options.name}: messages of participant {m.sender} on "
                                       f"{m.channel} in step {step.step - 1} never arrived")
            for m in missing:
                request = cosim_resend_t()
                request.requester = self.options.id
                request.sender = m.sender
                request.step = step.step - 1
                request.channel = m.channel
                request.n_seqs = len(m.seqs)
                request.seqs = list(m.seqs)
                self._transport.publish(self._prefix + RESEND, request.encode())
            self._transport.poll(wait)
            wait = min(2 * wait, 0.1)

    def _advance(self, model: Model, step) -> None:
        window = Window(step.step, step.t_begin_ns, step.t_end_ns, step.command == cosim_step_t.FINISH)
        inputs = self._inbox.take(step.step - 1)
        busy_start = time.perf_counter_ns()
        self._outbox.begin_step(step.step)
        model.step(window, inputs, self._outbox)
        if window.final:
            metrics = metrics_t()
            metrics.name = self.options.name
            metrics.json = json.dumps(model.metrics(), separators=(",", ":"))
            self._outbox.publish(METRICS, window.t_end_ns, metrics)
        ready = cosim_ready_t()
        ready.sender = self.options.id
        ready.step = step.step
        ready.done = bool(model.done())
        ready.busy_ns = time.perf_counter_ns() - busy_start
        counts = self._outbox.counts()
        ready.channels = list(counts.keys())
        ready.counts = list(counts.values())
        ready.n_channels = len(counts)
        self._last_ready = ready.encode()
        self._completed = step.step
        self.steps_done += 1
        self._transport.publish(self._prefix + READY, self._last_ready)

    def _publish_hello(self) -> None:
        hello = cosim_hello_t()
        hello.sender = self.options.id
        hello.name = self.options.name
        hello.pid = os.getpid()
        hello.version = VERSION
        self._transport.publish(self._prefix + HELLO, hello.encode())
