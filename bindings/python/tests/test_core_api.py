"""swarmsim.core as a NumPy API: shapes and dtypes out, any real/integer array-like
in (lists, int arrays, non-contiguous views), and a ValueError naming the parameter
for every wrong shape or dtype."""
import re
import shutil
import subprocess

import numpy as np
import pytest

from swarmsim.core import assignment, formation, netsim, takeoff, terrain

GROUND = formation.make_random_ground(12, 10.0, seed=5)
AIR = formation.make_formation("mesh", 12, 15.0, centre=formation.centroid(GROUND), altitude_m=30.0)


def test_formations_are_float64_point_arrays():
    for shape in formation.SHAPES:
        pts = formation.make_formation(shape, 7, 10.0, centre=[1, 2, 99], altitude_m=20.0, seed=3)
        assert pts.shape == (7, 3) and pts.dtype == np.float64
        assert np.all(pts[:, 2] == 20.0)  # the centre's z is ignored
        gaps = np.linalg.norm(pts[:, None, :] - pts[None, :, :], axis=2)[np.triu_indices(7, 1)]
        assert gaps.min() >= 10.0 - 1e-9, shape
    assert formation.make_formation("linear", 3, 5.0).tolist() == [[0, 0, 0], [-5, 0, 0], [5, 0, 0]]
    assert formation.make_two_clusters().shape == (25, 3)
    assert formation.centroid([[0, 0, 0], [2, 4, 6]]).tolist() == [1, 2, 3]


def test_assignment_outputs_and_exactness():
    r = assignment.assign(GROUND, AIR)
    assert r.slot_of_uav.dtype == np.int64 and sorted(r.slot_of_uav.tolist()) == list(range(12))
    # Kuhn-Munkres is the optimum of the distance matrix, as the plain solver finds it.
    cost = assignment.distance_matrix(GROUND, AIR)
    assert cost.shape == (12, 12) and cost[3, 5] == pytest.approx(np.linalg.norm(GROUND[3] - AIR[5]), rel=1e-15)
    cols, total = assignment.solve_lap(cost)
    assert cols.tolist() == r.slot_of_uav.tolist()
    assert total == pytest.approx(r.total_distance_m, rel=1e-12)
    assert assignment.assign(GROUND, AIR, "heuristic").total_distance_m >= r.total_distance_m
    assert assignment.assign(GROUND[:8], AIR[:8], "brute_force").total_distance_m == \
        pytest.approx(assignment.assign(GROUND[:8], AIR[:8]).total_distance_m, rel=1e-12)
    assert assignment.assign([], []).slot_of_uav.shape == (0,)


def test_any_array_like_gives_the_same_result():
    want = assignment.assign(GROUND, AIR, "heuristic").slot_of_uav.tolist()
    as_lists = assignment.assign(GROUND.tolist(), AIR.tolist(), "heuristic")
    fortran = assignment.assign(np.asfortranarray(GROUND), np.asfortranarray(AIR), "heuristic")
    strided = np.zeros((12, 6))
    strided[:, ::2] = GROUND
    view = assignment.assign(strided[:, ::2], AIR[::-1][::-1], "heuristic")
    assert as_lists.slot_of_uav.tolist() == fortran.slot_of_uav.tolist() == view.slot_of_uav.tolist() == want
    ints = np.array([[0, 0, 0], [4, 0, 0], [8, 0, 0]], dtype=np.int32)
    singles = np.array([[5, 0, 0], [-2, 0, 0], [6, 0, 0]], dtype=np.float32)
    assert assignment.assign(ints, singles, "heuristic").slot_of_uav.tolist() == [1, 2, 0]


def test_takeoff_outputs():
    slots = assignment.assign(GROUND, AIR).slot_of_uav
    paths = takeoff.make_flight_paths(GROUND, AIR, slots.astype(np.uint8))
    assert paths.shape == (12, 4, 3) and paths.dtype == np.float64
    assert np.array_equal(paths[:, 0], GROUND) and np.array_equal(paths[:, 3], AIR[slots])
    assert np.all(np.diff(paths[:, :, 2], axis=1) >= 0)
    exact = takeoff.detect_conflicts(paths)
    assert exact.dtype == np.int64 and exact.ndim == 2 and exact.shape[1] == 2
    conservative = {tuple(p) for p in takeoff.detect_conflicts(paths, "csth").tolist()}
    assert {tuple(p) for p in exact.tolist()} <= conservative  # conservative CSTH misses nothing
    far = takeoff.make_flight_paths([[0, 0, 0], [500, 0, 0]], [[0, 0, 30], [500, 0, 30]], [0, 1])
    assert takeoff.detect_conflicts(far).shape == (0, 2)
    assert takeoff.path_distance(far[0], far[1]) == pytest.approx(500.0, rel=1e-15)
    assert takeoff.path_length(far[0]) == pytest.approx(30.0, rel=1e-15)
    assert takeoff.sample_path(far[0], 2.0).shape == (14, 3)  # 2, 4, ..., 28 m (Algorithm 5.1)
    plan = takeoff.plan_takeoff(GROUND, AIR, slots)
    assert sorted(u for step in plan.steps for u in step) == list(range(12))
    assert plan.procedure == "semi_simultaneous" and plan.release == "previous_arrived"
    assert plan.conflicts.tolist() == exact.tolist() and plan.paths.shape == (12, 4, 3)
    seq = takeoff.plan_takeoff(GROUND, AIR, slots, procedure="fast_sequential", master_uav=takeoff.master_uav(GROUND))
    assert seq.release == "previous_at_sa1" and seq.steps[-1] == [takeoff.master_uav(GROUND)]
    assert takeoff.master_candidates(GROUND)[0] == takeoff.master_uav(GROUND)


def test_channel_outputs_follow_the_input_shape():
    assert isinstance(netsim.frame_duration_ns("80211a", 6_000_000, 136), int)
    grid = netsim.frame_duration_ns("80211a", 6_000_000, np.array([[0, 136], [1500, 2000]], dtype=np.uint16))
    assert grid.dtype == np.int64 and grid.shape == (2, 2) and grid[0, 1] == 208_000
    per = netsim.packet_error_rate("80211a", 6_000_000, 136, 10 ** (np.linspace(-5, 25, 31) / 10))
    assert per.shape == (31,) and per.dtype == np.float64
    assert np.all(np.diff(per) <= 0) and per[0] > 0.999 and per[-1] < 1e-12  # falls with the SNR
    assert isinstance(netsim.uncoded_ber("qam64", 100.0), float)
    params = netsim.PropagationParams(model="friis", frequency_hz=5.9e9)
    assert (params.model, params.frequency_hz, params.exponent) == ("friis", 5.9e9, 3.0)
    tx = np.zeros((3, 3))
    rx = np.array([[10.0, 0, 0], [0, 100.0, 0], [0, 0, 1000.0]])
    loss = netsim.path_loss_db(params, tx, rx)
    np.testing.assert_allclose(loss, netsim.path_loss_at_distance_db(params, [10, 100, 1000]), rtol=1e-15)
    np.testing.assert_allclose(np.diff(loss), [20.0, 20.0], rtol=1e-12)  # Friis: 20 dB a decade
    assert netsim.path_loss_at_distance_db(params, 1000.0) == pytest.approx(loss[2], rel=1e-15)
    assert netsim.noise_dbm(20e6, 7.0) == pytest.approx(-174 + 73.0103 + 7, abs=1e-4)
    assert netsim.timing("80211a")["slot_ns"] == 9_000 and netsim.eifs_ns("80211a") == 94_000
    assert netsim.mode("80211p", 4_500_000) == {"rate_bps": 4_500_000, "data_bits_per_symbol": 36,
                                                "modulation": "bpsk", "code_rate": "3/4"}


def test_dem_grid_sampling_and_files(tmp_path):
    heights = np.array([[3.0, 4.0, 5.0], [1.0, 2.0, 3.0]])  # row 0 north: y = 10; row 1: y = 0
    dem = terrain.Dem(heights, xll_m=-10.0, yll_m=0.0, cell_size_m=10.0)
    assert (dem.nrows, dem.ncols, dem.min_height_m) == (2, 3, 1.0)
    assert dem.heights_m.tolist() == heights.tolist() and dem.heights_m.dtype == np.float64
    assert dem.height_at(-10.0, 0.0) == 1.0 and dem.height_at(10.0, 10.0) == 5.0  # the corners
    assert isinstance(dem.height_at(0.0, 5.0), float) and dem.height_at(-5.0, 5.0) == 2.5
    xs, ys = np.meshgrid(np.linspace(-10, 10, 5), [0.0, 5.0, 10.0])
    grid = dem.height_at(xs, ys)
    assert grid.shape == (3, 5)
    np.testing.assert_allclose(grid, 2.0 + xs / 10.0 + ys / 5.0, rtol=1e-15)  # a plane stays a plane
    assert dem.height_at([0.0, 500.0], 5.0).tolist() == [3.0, 1.0]  # outside: the lowest sample
    assert dem.contains(10.0, [0.0, 10.0, 10.5]).tolist() == [True, True, False]
    dem.save(str(tmp_path / "g.asc"))
    again = terrain.Dem.load(str(tmp_path / "g.asc"))
    assert again.heights_m.tolist() == heights.tolist()
    assert (again.xll_m, again.yll_m, again.cell_size_m) == (-10.0, 0.0, 10.0)
    with pytest.raises(RuntimeError, match=r"missing\.asc:0: cannot open DEM$"):
        terrain.Dem.load(str(tmp_path / "missing.asc"))


def test_dem_load_refuses_bad_files_with_file_and_line(tmp_path):
    binary = tmp_path / "binary.bin"
    binary.write_bytes(bytes([0x00, 0xFF, 0xFE, 0x80, 0x1B]) + b"[2J" + bytes(range(256)))
    with pytest.raises(ValueError, match=re.escape(
            f"{binary}:0: not a DEM: neither an ESRI ASCII grid (it opens with a header key: "
            "ncols, nrows, xllcorner, ...) nor a raster GDAL reads")):
        terrain.Dem.load(str(binary))
    bad_key = tmp_path / "bad_key.asc"
    bad_key.write_bytes(b"ncols 2\nnr\xff\xfeows 2\n")
    with pytest.raises(ValueError, match=re.escape(f"{bad_key}:2: (header): unknown key 'nr??ows'")):
        terrain.Dem.load(str(bad_key))
    fraction = tmp_path / "fraction.asc"
    fraction.write_text("ncols 4.9\nnrows 2\nxllcenter 0\nyllcenter 0\ncellsize 1\n1 2\n")
    with pytest.raises(ValueError, match=re.escape(
            f"{fraction}:1: ncols: 4.9 is not a whole number >= 2")):
        terrain.Dem.load(str(fraction))


@pytest.mark.skipif(shutil.which("gdal_translate") is None,
                    reason="gdal_translate (gdal-bin, scripts/setup-deps.sh) is not installed")
def test_dem_load_reads_a_geotiff_as_its_esri_grid(tmp_path):
    for corner in ("xllcorner 0\nyllcorner 0", "xllcenter 25\nyllcenter 25"):
        asc = tmp_path / "g.asc"
        asc.write_text(f"ncols 3\nnrows 2\n{corner}\ncellsize 50\n5 6 7\n1 2 3\n")
        tif = tmp_path / "g.tif"
        tif.unlink(missing_ok=True)
        subprocess.run(["gdal_translate", "-q", str(asc), str(tif)], check=True)
        grid, copy = terrain.Dem.load(str(asc)), terrain.Dem.load(str(tif))
        assert (copy.xll_m, copy.yll_m, copy.cell_size_m) == (25.0, 25.0, 50.0)  # cell centres
        assert (grid.xll_m, grid.yll_m) == (25.0, 25.0)
        assert copy.heights_m.tolist() == grid.heights_m.tolist() == [[5, 6, 7], [1, 2, 3]]


def test_synthetic_dems_are_seeded_windows():
    dem = terrain.synthetic_dem("rural-hills", seed=4, x_min_m=0.0, x_max_m=100.0, y_min_m=-20.0,
                                y_max_m=20.0, cell_size_m=2.0)
    assert (dem.nrows, dem.ncols) == (21, 51)
    x = dem.xll_m + 2.0 * np.arange(dem.ncols)
    y = dem.yll_m + 2.0 * np.arange(dem.nrows)[::-1]  # row 0 the northernmost
    xs, ys = np.meshgrid(x, y)
    np.testing.assert_array_equal(dem.heights_m, terrain.synthetic_height_m("rural-hills", 4, xs, ys))
    assert not np.array_equal(dem.heights_m, terrain.synthetic_height_m("rural-hills", 5, xs, ys))


POINTS = "an (n, 3) array of real numbers (x, y, z in m)"


@pytest.mark.parametrize("call, message", [
    (lambda: assignment.assign(np.zeros((3, 2)), AIR), f"ground: expected {POINTS}, got shape (3, 2)"),
    (lambda: assignment.assign(GROUND, AIR[:, 0]), f"air: expected {POINTS}, got shape (12,)"),
    (lambda: assignment.assign(GROUND, np.full((12, 3), "a")), f"air: expected {POINTS}, got dtype <U1"),
    (lambda: assignment.assign(GROUND.astype(complex), AIR), f"ground: expected {POINTS}, got dtype complex128"),
    (lambda: assignment.assign(GROUND > 0, AIR), f"ground: expected {POINTS}, got dtype bool"),
    (lambda: assignment.assign([[0, 0, 0], [1, 2]], AIR),
     f"ground: expected {POINTS}, got a list that is not a rectangular array"),
    (lambda: assignment.assign(GROUND, AIR[:5]), "assignment: 12 ground positions but 5 air slots; the counts must be equal"),
    (lambda: assignment.assign(GROUND, AIR, method="hungarian"),
     "assignment: method: 'hungarian' is not one of: brute_force, heuristic, kuhn_munkres, random"),
    (lambda: assignment.evaluate(GROUND, AIR, np.arange(12.0)),
     "slot_of_uav: expected a 1-D array of integers, got dtype float64"),
    (lambda: assignment.distance_matrix(GROUND, AIR[:3]), "air: 3 slots for 12 ground positions, need as many"),
    (lambda: assignment.solve_lap(np.ones((2, 3))), "cost: expected an (n, n) array of real numbers, got shape (2, 3)"),
    (lambda: assignment.solve_lap([[1.0, np.inf], [0.0, 1.0]]), "cost: every entry must be finite"),
    (lambda: assignment.solve_lap([[1, 2], [3, 4]], init="greedy"),
     "init: 'greedy' is not one of: automatic, auction, jonker_volgenant, zero"),
    (lambda: formation.make_formation("square", 4, 10.0),
     "formation: shape: 'square' is not one of: linear, circle, matrix, mesh, random"),
    (lambda: formation.make_formation("matrix", 4, 10.0, centre=[0, 0]),
     "centre: expected 3 real numbers (x, y, z in m), got shape (2,)"),
    (lambda: takeoff.make_flight_paths(GROUND, AIR, np.arange(12).reshape(3, 4)),
     "slot_of_uav: expected a 1-D array of integers, got shape (3, 4)"),
    (lambda: takeoff.detect_conflicts(np.zeros((2, 3, 3))),
     "paths: expected an (n, 4, 3) array of path vertices (ground, SA1, SA2, slot; x, y, z in m), got shape (2, 3, 3)"),
    (lambda: takeoff.detect_conflicts(np.array([[[0, 0, 0], [0, 0, 10], [0, 0, 5], [0, 0, 30]]])),
     "paths: path 0 descends from vertex 1 to 2 (a take-off path only climbs)"),
    (lambda: takeoff.path_distance(np.zeros((4, 3)), np.zeros((3, 3))),
     "b: expected a (4, 3) array of path vertices (ground, SA1, SA2, slot; x, y, z in m), got shape (3, 3)"),
    (lambda: takeoff.make_batches(3, [0, 1]), "conflicts: expected a (k, 2) array of integers, got shape (2,)"),
    (lambda: takeoff.make_batches(3, [[0.0, 1.0]]), "conflicts: expected a (k, 2) array of integers, got dtype float64"),
    (lambda: takeoff.make_batches(3, [[0, 3]]), "takeoff: conflict (0, 3) is not a pair of distinct UAVs in 0..2"),
    (lambda: takeoff.make_batches(-1, []), "n: -1 UAVs, need n >= 0"),
    (lambda: netsim.frame_duration_ns("80211b", 6_000_000, 100), "standard: '80211b' is not one of: 80211a, 80211p"),
    (lambda: netsim.frame_duration_ns("80211a", 6_000_000, 100.5), "psdu_bytes: expected integers, got dtype float64"),
    (lambda: netsim.frame_duration_ns("80211a", 6_000_000, [100, -1]), "psdu_bytes: -1 bytes, need >= 0"),
    (lambda: netsim.packet_error_rate("80211a", 6_000_000, 100, [1.0, -0.5]), "sinr: -0.500000 is not a linear SINR >= 0"),
    (lambda: netsim.uncoded_ber("8psk", 1.0), "modulation: '8psk' is not one of bpsk, qpsk, qam16, qam64"),
    (lambda: netsim.path_loss_db(netsim.PropagationParams(), np.zeros((2, 3)), np.zeros((3, 3))),
     "rx: 3 positions for 2 in tx, need as many"),
    (lambda: netsim.max_range_m(netsim.PropagationParams(frequency_hz=-1.0), 100.0),
     "radio.propagation.frequency_hz: must be > 0"),
    (lambda: terrain.Dem(np.zeros(5)),
     "heights_m: expected an (nrows, ncols) array of heights in m with at least 2 x 2 samples, got shape (5,)"),
    (lambda: terrain.Dem([[0, 1], [2, np.nan]]), "heights_m: every height must be finite"),
    (lambda: terrain.Dem(np.zeros((2, 2)), cell_size_m=0.0), "cell_size_m: must be a finite spacing > 0 m"),
    (lambda: terrain.Dem(np.zeros((2, 2))).height_at(np.zeros(3), np.zeros(2)),
     "y_m: shape (2,) does not broadcast against x_m's (3,)"),
    (lambda: terrain.Dem(np.zeros((2, 2))).height_at("a", 0.0), "x_m: expected real numbers, got dtype <U1"),
    (lambda: terrain.synthetic_height_m("alps", 1, 0.0, 0.0), "terrain: 'alps' is not one of: rural-hills, mountain"),
])
def test_bad_input_is_a_value_error_naming_the_parameter(call, message):
    with pytest.raises(ValueError, match=f"^{re.escape(message)}$"):
        call()


def test_unknown_propagation_field_is_a_type_error():
    with pytest.raises(TypeError, match=r"^PropagationParams: unknown field 'exponant'$"):
        netsim.PropagationParams(exponant=2.0)
    with pytest.raises(ValueError, match=r"^radio\.propagation\.model: 'free' is not one of: friis, log_distance, "):
        netsim.PropagationParams(model="free")
