"""Exact assignment against scipy.optimize.linear_sum_assignment on small instances of
every family of bench/assignment_vs_scipy.py (ground uniform, clustered, duplicate x
slots matrix, circle, linear, duplicate), with every start of the solver."""
import pathlib
import sys

import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment

from swarmsim.core import assignment

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[3] / "bench"))
from assignment_vs_scipy import GROUNDS, SLOTS, instance  # noqa: E402

INITS = ["automatic", "auction", "jonker_volgenant", "zero"]


@pytest.mark.parametrize("ground_kind", GROUNDS)
@pytest.mark.parametrize("slots", SLOTS)
def test_every_start_finds_scipys_optimum(ground_kind, slots):
    rng = np.random.default_rng(7)
    for n in (1, 2, 10, 41, 120):
        ground, air = instance(ground_kind, slots, n, rng)
        cost = assignment.distance_matrix(ground, air)
        rows, cols = linear_sum_assignment(cost)
        best = cost[rows, cols].sum()
        for init in INITS:
            col_of_row, total = assignment.solve_lap(cost, init=init)
            assert sorted(col_of_row.tolist()) == list(range(n))
            assert total == pytest.approx(best, rel=1e-12, abs=1e-9), (n, init)
            assert cost[np.arange(n), col_of_row].sum() == pytest.approx(best, rel=1e-12, abs=1e-9)
        # Where several assignments are optimal (duplicate positions or slots), the one
        # returned is the same on every call, and assign() returns the default start's.
        again, _ = assignment.solve_lap(cost)
        assert again.tolist() == assignment.solve_lap(cost)[0].tolist()
        assert assignment.assign(ground, air, count_collisions=False).slot_of_uav.tolist() == again.tolist()
