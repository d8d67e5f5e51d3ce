"""The participant protocol's parts, without a bus: inbox, outbox, header, URLs."""
import pytest

from swarmsim import cosim
from swarmsim.lcmtypes import cosim_count_t, metrics_t, sim_event_batch_t


class FakeTransport:
    def __init__(self):
        self.sent = []
        self.handler = None

    def publish(self, channel, data):
        self.sent.append((channel, data))

    def set_handler(self, handler):
        self.handler = handler

    def poll(self, timeout_s):
        return 0


def message(channel, t_ns, sender, step, seq):
    batch = sim_event_batch_t()
    batch.header.t_ns, batch.header.sender, batch.header.step, batch.header.seq = t_ns, sender, step, seq
    data = batch.encode()
    return cosim.Message(channel, cosim.decode_header(data), data)


def count(sender, channel, n):
    c = cosim_count_t()
    c.sender, c.channel, c.count = sender, channel, n
    return c


def test_header_is_read_from_the_encoding():
    m = message("EVENTS", 123456789012, 7, 42, 3)
    assert m.header == cosim.Header(123456789012, 7, 42, 3)
    assert cosim.decode_header(b"\0" * 10) is None


def test_inbox_orders_by_time_sender_seq_not_arrival_and_drops_duplicates():
    inbox = cosim.Inbox(self_id=3)
    inbox.watch("EVENTS")
    arrivals = [message("EVENTS", 20, 1, 5, 0), message("EVENTS", 10, 2, 5, 1), message("EVENTS", 10, 2, 5, 0),
                message("EVENTS", 10, 1, 5, 2)]
    assert [inbox.add(m) for m in arrivals] == [True, True, True, True]
    assert not inbox.add(message("EVENTS", 20, 1, 5, 0))  # duplicate (step, sender, channel, seq)
    assert not inbox.add(message("EVENTS", 1, 3, 5, 9))   # its own
    assert not inbox.add(message("RADIO_RX", 1, 1, 5, 0))  # unwatched
    got = [(m.header.t_ns, m.header.sender, m.header.seq) for m in inbox.take(5).on("EVENTS")]
    assert got == [(10, 1, 2), (10, 2, 0), (10, 2, 1), (20, 1, 0)]
    assert not inbox.add(message("EVENTS", 1, 1, 4, 0))  # older than the oldest step wanted


def test_inbox_reports_what_the_manifest_announces_and_is_missing():
    inbox = cosim.Inbox(self_id=3)
    inbox.watch("EVENTS")
    inbox.add(message("EVENTS", 0, 1, 8, 1))
    manifest = [count(1, "EVENTS", 3), count(2, "RADIO_RX", 4), count(3, "EVENTS", 2)]
    missing = inbox.missing_for(8, manifest)
    assert [(m.sender, m.channel, m.seqs) for m in missing] == [(1, "EVENTS", [0, 2])]


def test_outbox_stamps_counts_and_resends_32_steps_back():
    t = FakeTransport()
    out = cosim.Outbox(t, "abc", sender=4)
    for step in range(40):
        out.begin_step(step)
        m = metrics_t()
        out.publish("METRICS", 1000 * step, m)
        out.publish("METRICS", 1000 * step + 1, metrics_t())
    assert out.counts() == {"METRICS": 2}
    h = cosim.decode_header(t.sent[-1][1])
    assert (h.t_ns, h.sender, h.step, h.seq) == (39001, 4, 39, 1)
    assert all(ch == "SWARMSIM/abc/METRICS" for ch, _ in t.sent)
    n = len(t.sent)
    assert out.resend(8, "METRICS", [1])      # 39 - 8 < 32: kept
    assert cosim.decode_header(t.sent[n][1]).step == 8 and cosim.decode_header(t.sent[n][1]).seq == 1
    assert not out.resend(7, "METRICS", [0])  # 33 steps back: gone
    assert len(t.sent) == n + 1


def test_upstream_url_is_the_next_port():
    assert cosim.upstream_url("udpm://239.255.76.67:7667?ttl=0") == "udpm://239.255.76.67:7668?ttl=0"
    with pytest.raises(ValueError):
        cosim.upstream_url("memq://")
