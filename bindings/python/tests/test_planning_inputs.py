"""Every public planning function of swarmsim.core (assignment, formation, takeoff)
under hostile input: non-finite, huge (1e155, 1e300, -1e300: their squares
overflow), denormal and degenerate values (empty, n = 1, all positions identical,
mismatched sizes). None may abort the interpreter: each call either returns finite
numbers or raises a ValueError that names the parameter."""
import math

import numpy as np
import pytest

from swarmsim.core import assignment, formation, takeoff, terrain

NONFINITE = [math.nan, math.inf, -math.inf]
HUGE = [1e155, 1e300, -1e300]
DENORMAL = 5e-324

GROUND = formation.make_random_ground(6, 10.0, seed=3)
AIR = formation.make_formation("matrix", 6, 20.0, centre=formation.centroid(GROUND), altitude_m=30.0)
SLOTS = np.arange(6)
PATHS = takeoff.make_flight_paths(GROUND, AIR, SLOTS)


def _with(a, value, index=(0, 0)):
    a = np.array(a, dtype=float)
    a[index] = value
    return a


# name -> (function, valid keyword arguments, names of its (n, 3) point arrays, names of its lengths)
CALLS = {
    "assign": (assignment.assign, dict(ground=GROUND, air=AIR), ["ground", "air"], ["collision_distance_m"]),
    "assign_heuristic": (lambda **k: assignment.assign(method="heuristic", **k), dict(ground=GROUND, air=AIR),
                         ["ground", "air"], ["collision_distance_m"]),
    "evaluate": (assignment.evaluate, dict(ground=GROUND, air=AIR, slot_of_uav=SLOTS), ["ground", "air"],
                 ["collision_distance_m"]),
    "distance_matrix": (assignment.distance_matrix, dict(ground=GROUND, air=AIR), ["ground", "air"], []),
    "make_formation": (formation.make_formation, dict(shape="circle", count=6, min_distance_m=10.0),
                       ["centre"], ["min_distance_m", "altitude_m", "heading_rad"]),
    "make_formation_random": (formation.make_formation, dict(shape="random", count=6, min_distance_m=10.0),
                              ["centre"], ["min_distance_m"]),
    "formation_offsets": (formation.formation_offsets, dict(shape="mesh", count=6, min_distance_m=10.0), [],
                          ["min_distance_m"]),
    "make_two_clusters": (formation.make_two_clusters, dict(large_count=4, small_count=2), ["centre"],
                          ["min_distance_m", "separation_m", "altitude_m", "heading_rad"]),
    "make_random_ground": (formation.make_random_ground, dict(count=6, min_distance_m=10.0), ["centre"],
                           ["min_distance_m"]),
    "make_shifted_air": (formation.make_shifted_air,
                         dict(ground=GROUND, shift=[5.0, 0.0, 0.0], shape="matrix", count=6, min_distance_m=10.0),
                         ["ground", "shift"], ["min_distance_m", "altitude_m", "heading_rad"]),
    "centroid": (formation.centroid, dict(positions=GROUND), ["positions"], []),
    "make_flight_paths": (takeoff.make_flight_paths, dict(ground=GROUND, air=AIR, slot_of_uav=SLOTS),
                          ["ground", "air"], ["sa1_height_m", "sa2_below_slot_m"]),
    "plan_takeoff": (takeoff.plan_takeoff, dict(ground=GROUND, air=AIR, slot_of_uav=SLOTS), ["ground", "air"],
                     ["sa1_height_m", "sa2_below_slot_m", "safety_m", "granularity_m", "search_range_m"]),
    "plan_takeoff_csth": (lambda **k: takeoff.plan_takeoff(detector="csth_rsr_dtd", **k),
                          dict(ground=GROUND, air=AIR, slot_of_uav=SLOTS), ["ground", "air"],
                          ["safety_m", "granularity_m", "search_range_m"]),
    "plan_takeoff_sequential": (lambda **k: takeoff.plan_takeoff(procedure="sequential", **k),
                                dict(ground=GROUND, air=AIR, slot_of_uav=SLOTS), ["ground", "air"], []),
    "master_uav": (takeoff.master_uav, dict(ground=GROUND), ["ground"], []),
    "master_candidates": (takeoff.master_candidates, dict(ground=GROUND), ["ground"], []),
    "detect_conflicts": (takeoff.detect_conflicts, dict(paths=PATHS), ["paths"],
                         ["safety_m"]),
    "detect_conflicts_csth": (lambda **k: takeoff.detect_conflicts(detector="csth_rsr", **k), dict(paths=PATHS),
                              ["paths"], ["safety_m", "granularity_m", "search_range_m"]),
    "path_length": (takeoff.path_length, dict(path=PATHS[0]), ["path"], []),
    "path_distance": (takeoff.path_distance, dict(a=PATHS[0], b=PATHS[1]), ["a", "b"], []),
    "sample_path": (takeoff.sample_path, dict(path=PATHS[0]), ["path"], ["granularity_m"]),
}


def _finite_numbers(result):
    """Every float in the result (arrays, tuples, Report/Assignment/Plan fields) is finite."""
    if isinstance(result, np.ndarray):
        return result.dtype.kind != "f" or bool(np.all(np.isfinite(result)))
    if isinstance(result, float):
        return math.isfinite(result)
    if isinstance(result, (tuple, list)):
        return all(_finite_numbers(r) for r in result)
    for field in ("total_distance_m", "paths"):
        if hasattr(result, field) and not _finite_numbers(getattr(result, field)):
            return False
    return True


def _survives(fn, kwargs, must_fail_naming=None):
    """Calls fn: a ValueError (naming must_fail_naming if given) or finite results; nothing else."""
    try:
        result = fn(**kwargs)
    except ValueError as e:
        if must_fail_naming is not None:
            assert must_fail_naming in str(e), f"{e} does not name {must_fail_naming}"
        return None
    assert must_fail_naming is None, f"accepted bad {must_fail_naming}: {kwargs}"
    assert _finite_numbers(result), f"non-finite result for {kwargs}"
    return result


@pytest.mark.parametrize("name", CALLS)
def test_non_finite_and_huge_values_are_value_errors_naming_the_parameter(name):
    fn, valid, arrays, lengths = CALLS[name]
    assert _survives(fn, valid) is not None
    for param in arrays:
        for value in NONFINITE + HUGE:
            for index in ([(0, 0), (0, 2)] if np.ndim(valid.get(param, [0, 0, 0])) == 2 else [0, 2]):
                bad = _with(valid.get(param, [0.0, 0.0, 0.0]), value, index)
                _survives(fn, {**valid, param: bad}, must_fail_naming=param)
    for param in lengths:
        for value in NONFINITE + HUGE + [-1.0]:
            if param == "heading_rad" and math.isfinite(value):
                continue  # any finite angle is a heading
            if param == "altitude_m" and -1e9 <= value <= 1e9:
                continue  # a negative altitude is a position below the origin
            _survives(fn, {**valid, param: value}, must_fail_naming=param)


@pytest.mark.parametrize("name", CALLS)
def test_denormal_and_degenerate_inputs_never_abort(name):
    fn, valid, arrays, lengths = CALLS[name]
    for param in arrays:
        base = np.asarray(valid.get(param, [0.0, 0.0, 0.0]), dtype=float)
        variants = [np.full_like(base, DENORMAL), np.full_like(base, -DENORMAL)]
        if base.ndim == 2:
            variants += [base[:0], base[:1], np.repeat(base[:1], len(base), axis=0), base[:-1]]
        elif base.ndim == 3:
            variants += [base[:0], base[:1], np.repeat(base[:1], len(base), axis=0)]
        for v in variants:
            _survives(fn, {**valid, param: v})
    for param in lengths:
        for value in [DENORMAL, 0.0, 1e9]:
            _survives(fn, {**valid, param: value})
    if "slot_of_uav" in valid:
        for slots in [SLOTS[:-1], np.zeros(6, dtype=int), np.full(6, 6), np.full(6, -1)]:
            _survives(fn, {**valid, "slot_of_uav": slots})
    if "count" in valid or "large_count" in valid:
        key = "count" if "count" in valid else "large_count"
        for count in [-1, 0, 1]:
            _survives(fn, {**valid, key: count})


def test_every_position_identical():
    same = np.zeros((5, 3))
    up = np.tile([0.0, 0.0, 30.0], (5, 1))
    r = assignment.assign(same, up)
    assert r.total_distance_m == 150.0 and r.potential_collisions == 10  # every pair shares its path
    assert assignment.solve_lap(np.zeros((5, 5)))[1] == 0.0
    plan = takeoff.plan_takeoff(same, up, np.arange(5))
    assert sorted(u for batch in plan.steps for u in batch) == list(range(5)) and len(plan.steps) == 5


def test_lap_costs_that_would_overflow_are_value_errors():
    # 1e155 coordinates: the squared distances overflow to infinite costs, on which the
    # solver used to abort the interpreter ("SolveLap: no augmenting path").
    ground = [[0.0, 0.0, 0.0], [1e155, 0.0, 0.0], [0.0, 1e155, 0.0]]
    air = [[0.0, 0.0, 30.0], [1e155, 1e155, 0.0], [-1e155, 0.0, 0.0]]
    with pytest.raises(ValueError, match=r"^ground: position 1 has a coordinate beyond ±1e\+09 m \(1e\+155\)$"):
        assignment.assign(ground, air)
    with pytest.raises(ValueError, match=r"^cost: entry \[1, 0\] = 1e\+300 is beyond ±1e\+250$"):
        assignment.solve_lap([[0.0, 1.0], [1e300, 0.0]])
    for init in ["automatic", "auction", "jonker_volgenant", "zero"]:
        with pytest.raises(ValueError, match=r"^cost: every entry must be finite$"):
            assignment.solve_lap([[0.0, math.nan], [1.0, 0.0]], init=init)
        assert assignment.solve_lap([[1e250, -1e250], [-1e250, 1e250]], init=init)[1] == -2e250


def test_collision_distance_must_be_a_positive_distance():
    # Two straight paths that cross: one collision at any positive distance.
    ground = [[0.0, 0.0, 0.0], [10.0, 0.0, 0.0]]
    air = [[0.0, 0.0, 30.0], [10.0, 0.0, 30.0]]
    assert assignment.evaluate(ground, air, [1, 0], collision_distance_m=1.0).potential_collisions == 1
    for bad in [-1.0, 0.0, math.nan]:
        with pytest.raises(ValueError, match=r"^collision_distance_m: .* is not allowed, need a finite distance > 0 m$"):
            assignment.evaluate(ground, air, [1, 0], collision_distance_m=bad)
        with pytest.raises(ValueError, match=r"^collision_distance_m: "):
            assignment.assign(ground, air, collision_distance_m=bad)


def test_sample_path_step_finer_than_a_millionth_is_rejected():
    with pytest.raises(ValueError, match=r"^takeoff: granularity_m: 1e-05 m samples a .* path at more than 1e\+06 points"):
        takeoff.sample_path(PATHS[0], 1e-5)


def test_synthetic_dem_windows_that_would_not_fit_are_value_errors():
    with pytest.raises(ValueError, match=r"cell_size_m: 1e-300 is outside the DEM spacings"):
        terrain.synthetic_dem(cell_size_m=1e-300)
    with pytest.raises(ValueError, match=r"window: every bound must be finite"):
        terrain.synthetic_dem(x_max_m=float("inf"))
    with pytest.raises(ValueError, match=r"more than the maximum 33554432 of a DEM"):
        terrain.synthetic_dem(x_min_m=-5e6, x_max_m=5e6, cell_size_m=1.0)
