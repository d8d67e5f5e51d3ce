"""swarmsim.core gives the C++ libraries' results: the shared cases of
tests/shared_cases/*.json, which tests/shared_cases/*_test.cc assert on the C++
side with the same values (ids and batches exact, floats within the file's
relative tolerance)."""
import json

import numpy as np
import pytest

from conftest import ROOT
from swarmsim.core import assignment, formation, netsim, takeoff, terrain
from swarmsim.core.random import RandomStream, StreamComponent
from swarmsim.module import Context

CASES = ROOT / "tests" / "shared_cases"


def load(name):
    return json.loads((CASES / name).read_text())


def layout(spec):
    """Positions of a layout: explicit points or a formation generator (as shared_cases.h)."""
    ((kind, params),) = spec.items()
    if kind == "points":
        return np.array(params, dtype=float)
    return {"formation": formation.make_formation, "random_ground": formation.make_random_ground,
            "two_clusters": formation.make_two_clusters}[kind](**params)


ASSIGNMENT = load("assignment.json")
CONFLICTS = load("conflicts.json")
CHANNEL = load("channel.json")
DEM = load("dem.json")
RANDOM = load("random.json")


@pytest.mark.parametrize("case", ASSIGNMENT["cases"], ids=lambda c: c["name"])
def test_assignment(case):
    ground, air = layout(case["ground"]), layout(case["air"])
    rel = ASSIGNMENT["relative_tolerance"]
    for want in case["results"]:
        got = assignment.assign(ground, air, method=want["method"], seed=want["seed"],
                                collision_distance_m=case["collision_distance_m"])
        assert got.slot_of_uav.tolist() == want["slot_of_uav"], want["method"]
        assert got.total_distance_m == pytest.approx(want["total_distance_m"], rel=rel, abs=0)
        assert got.potential_collisions == want["potential_collisions"], want["method"]
        report = assignment.evaluate(ground, air, got.slot_of_uav, case["collision_distance_m"])
        assert (report.total_distance_m, report.potential_collisions) == \
            (got.total_distance_m, got.potential_collisions)


def assert_batching(n, conflicts, want):
    got = takeoff.make_batches(n, np.array(conflicts, dtype=np.int64).reshape(-1, 2), want["method"])
    assert (got.batches, got.used, got.recursive_batches, got.dsatur_batches) == \
        (want["batches"], want["used"], want["recursive_batches"], want["dsatur_batches"]), want["method"]


@pytest.mark.parametrize("case", CONFLICTS["path_cases"], ids=lambda c: c["name"])
def test_conflicts_and_batches_of_paths(case):
    ground, air = layout(case["ground"]), layout(case["air"])
    slots = case.get("slot_of_uav")
    if slots is None:
        slots = assignment.assign(ground, air, method=case["assignment"], count_collisions=False).slot_of_uav
    paths = takeoff.make_flight_paths(ground, air, slots, **case["path"])
    assert paths.shape == (len(ground), 4, 3)
    found = {}
    for d in case["detections"]:
        params = {k: v for k, v in d.items() if k != "conflicts"}
        got = takeoff.detect_conflicts(paths, **params)
        assert got.dtype == np.int64 and got.shape == (len(d["conflicts"]), 2)
        assert got.tolist() == d["conflicts"], params
        found.setdefault(d["detector"], got)
    for b in case["batchings"]:
        assert_batching(len(ground), found[b["of"]], b)


@pytest.mark.parametrize("case", CONFLICTS["graph_cases"], ids=lambda c: c["name"])
def test_batches_of_conflict_graphs(case):
    for b in case["batchings"]:
        assert_batching(case["n"], case["conflicts"], b)


def test_frame_durations_and_inter_frame_spaces():
    for c in CHANNEL["frame_durations"]:
        assert netsim.frame_duration_ns(c["standard"], c["rate_bps"], c["psdu_bytes"]) == c["duration_ns"], c
    by_standard = {}
    for c in CHANNEL["frame_durations"]:
        by_standard.setdefault((c["standard"], c["rate_bps"]), []).append(c)
    for (standard, rate), cases in by_standard.items():  # the array form gives the same
        got = netsim.frame_duration_ns(standard, rate, np.array([c["psdu_bytes"] for c in cases]))
        assert got.tolist() == [c["duration_ns"] for c in cases]
    for c in CHANNEL["inter_frame_spaces"]:
        assert netsim.aifs_ns(c["standard"], c["aifsn"]) == c["aifs_ns"]
        assert netsim.eifs_ns(c["standard"]) == c["eifs_ns"]
    airtimes = CHANNEL["ardusim_airtimes"]
    assert netsim.ardusim_airtime_ns([c["payload_bytes"] for c in airtimes]).tolist() == \
        [c["airtime_ns"] for c in airtimes]


@pytest.mark.parametrize("case", CHANNEL["packet_error_rates"], ids=lambda c: f"{c['standard']}-{c['rate_bps']}")
def test_packet_error_rates(case):
    got = netsim.packet_error_rate(case["standard"], case["rate_bps"], case["psdu_bytes"], np.array(case["sinr"]))
    np.testing.assert_allclose(got, case["per"], rtol=CHANNEL["relative_tolerance"], atol=0)


@pytest.mark.parametrize("case", CHANNEL["uncoded_bers"], ids=lambda c: c["modulation"])
def test_uncoded_bers(case):
    got = netsim.uncoded_ber(case["modulation"], case["sinr"])
    np.testing.assert_allclose(got, case["ber"], rtol=CHANNEL["relative_tolerance"], atol=0)


@pytest.mark.parametrize("case", CHANNEL["path_losses"], ids=lambda c: c["params"]["model"])
def test_path_loss_and_maximum_range(case):
    params = netsim.PropagationParams(**case["params"])
    rel = CHANNEL["relative_tolerance"]
    got = netsim.path_loss_at_distance_db(params, case["distance_m"], case["height_tx_m"], case["height_rx_m"])
    np.testing.assert_allclose(got, case["loss_db"], rtol=rel, atol=0)
    assert netsim.max_range_m(params, case["budget_db"]) == pytest.approx(case["max_range_m"], rel=rel, abs=0)


def test_dem_sampling():
    g = DEM["grid"]
    dem = terrain.Dem(g["heights_m"], xll_m=g["xll_m"], yll_m=g["yll_m"], cell_size_m=g["cell_size_m"])
    assert dem.min_height_m == g["min_height_m"]
    x = np.array([s["x_m"] for s in DEM["samples"]])
    y = np.array([s["y_m"] for s in DEM["samples"]])
    rel = DEM["relative_tolerance"]
    np.testing.assert_allclose(dem.height_at(x, y), [s["height_m"] for s in DEM["samples"]], rtol=rel, atol=0)
    assert dem.contains(x, y).tolist() == [s["contains"] for s in DEM["samples"]]
    for c in DEM["synthetic"]:
        got = terrain.synthetic_height_m(c["terrain"], c["seed"], c["x_m"], c["y_m"])
        np.testing.assert_allclose(got, c["height_m"], rtol=rel, atol=0)


@pytest.mark.parametrize("case", RANDOM["cases"], ids=lambda c: f"{c['component']}-{c['seed']}")
def test_random_streams(case):
    key = RandomStream.key(case["seed"], getattr(StreamComponent, case["component"]), case["purpose"],
                           case["entity"], case["counter"])
    assert key == case["key"]
    s = RandomStream(key)
    assert [s.next_u64() for _ in range(3)] == case["next_u64"]
    assert [s.uniform() for _ in range(3)] == case["uniform"]
    assert [s.uniform_int(10) for _ in range(3)] == case["uniform_int_10"]
    assert [s.normal() for _ in range(3)] == case["normal"]
    assert (s.exponential(2.0), s.gamma(0.5), s.gamma(3.0)) == (case["exponential_2"], case["gamma_0_5"],
                                                                 case["gamma_3"])


def test_a_python_modules_stream_is_the_core_module_stream():
    case = RANDOM["cases"][0]  # module 1, UAV 3, seed 1
    context = Context("station", 4, "run", {"seed": 1, "uavs": {"count": 4}, "modules": []}, "/tmp", 1)
    rng = context.rng(3)
    assert [rng.next_u64() for _ in range(3)] == case["next_u64"]
    assert context.rng(2).next_u64() != case["next_u64"][0]
