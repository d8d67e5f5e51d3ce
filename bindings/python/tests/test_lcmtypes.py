"""The Python LCM types are the C++ ones: same fingerprints (the interface version)."""
from swarmsim import lcmtypes


def test_fingerprints_match_the_cpp_build(waypoints_run):
    interface = waypoints_run.run_json["versions"]["interface"]
    assert len(interface) >= 10
    for name, hex_hash in interface.items():
        t = getattr(lcmtypes, name)
        assert t._get_packed_fingerprint().hex() == hex_hash, name


def test_python_agents_commands_and_packets_reach_cpp(waypoints_run):
    # The Python agents' commands, packets and events, batched by the agent host, were
    # decoded by the C++ engine, netsim and coordinator: every command accepted, every
    # packet delivered to 3 peers. (A raw model's own encodings: test_protocol.py.)
    m = waypoints_run.metrics
    assert m["engine"]["commands_rejected_not_owner"] == 0
    accepted = waypoints_run.events.query("kind == 'command_accepted'")
    assert len(accepted) >= 4 * 7  # arm, takeoff, 4 gotos, land per UAV
    assert m["netsim"]["frames_sent"] > 0
    assert m["netsim"]["receptions"] == 3 * m["netsim"]["frames_sent"]
