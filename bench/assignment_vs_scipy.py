#!/usr/bin/env python3
"""Exact assignment: swarmsim's solver against
scipy.optimize.linear_sum_assignment on the same instances, one table.

usage: bench/assignment_vs_scipy.py [--bench build/bin/bench-assignment]
       [--sizes 100 500 1000 2000] [--grounds uniform clustered duplicate]
       [--slots matrix circle linear duplicate] [--inits automatic ...]
       [--repeats 3] [--seed 1] [--no-scipy]

Instance families (thesis setup, ch. 4-5), ground layout x air slots:
  ground uniform:   random with >= 10 m spacing (jittered cells of 14 m);
  ground clustered: five take-off areas of n/5 UAVs each (the uniform layout,
                    shrunk), their centres 2 km apart on a circle;
  ground duplicate: ceil(n/2) uniform positions, each held by two UAVs;
  slots matrix, circle, linear: the formation 20 m apart at 30 m altitude,
                    centred on the ground layout's origin;
  slots duplicate:  a matrix of ceil(n/2) slots, each given twice.
Both solvers get the same float64 arrays; the script checks that the totals
agree to 1e-9 (relative). Times are process CPU time, best of --repeats (the
build machine is shared, so wall time would measure the neighbours).
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.optimize import linear_sum_assignment
from scipy.spatial.distance import cdist

GROUNDS = ["uniform", "clustered", "duplicate"]
SLOTS = ["matrix", "circle", "linear", "duplicate"]


def random_ground(n, d, rng):
    side = math.ceil(math.sqrt(2 * n))
    cells = rng.permutation(side * side)[:n]
    i, j = cells // side, cells % side
    cell = 1.4 * d
    x = (i - (side - 1) / 2) * cell + rng.uniform(-0.2 * d, 0.2 * d, n)
    y = (j - (side - 1) / 2) * cell + rng.uniform(-0.2 * d, 0.2 * d, n)
    return np.stack([x, y, np.zeros(n)], axis=1)


def ground_layout(kind, n, d, rng):
    if kind == "uniform":
        return random_ground(n, d, rng)
    if kind == "clustered":
        k = min(5, n)
        sizes = [n // k + (c < n % k) for c in range(k)]
        parts = []
        for c, m in enumerate(sizes):
            a = 2 * math.pi * c / k
            centre = np.array([1000.0 * math.cos(a), 1000.0 * math.sin(a), 0.0])
            parts.append(random_ground(m, d, rng) + centre)
        return np.concatenate(parts)
    if kind == "duplicate":
        return np.repeat(random_ground((n + 1) // 2, d, rng), 2, axis=0)[:n]
    raise ValueError(f"ground: unknown layout {kind!r}")


def air_formation(shape, n, d, alt):
    if shape == "linear":
        k = (np.arange(n) + 1) // 2
        x = np.where(np.arange(n) % 2 == 1, -k * d, k * d)
        y = np.zeros(n)
    elif shape == "circle":
        r = d if n <= 7 else d / (2 * math.sin(math.pi / (n - 1)))
        a = (np.arange(n - 1)) * 2 * math.pi / (n - 1)
        x = np.concatenate([[0.0], r * np.cos(a)])
        y = np.concatenate([[0.0], r * np.sin(a)])
    elif shape == "duplicate":
        return np.repeat(air_formation("matrix", (n + 1) // 2, d, alt), 2, axis=0)[:n]
    else:  # matrix: nearest grid points to the centre
        k = math.ceil(math.sqrt(n))
        g = np.arange(-k, k + 1)
        gi, gj = np.meshgrid(g, g, indexing="ij")
        gi, gj = gi.ravel(), gj.ravel()
        order = np.lexsort((np.arctan2(gj, gi) % (2 * math.pi), gi * gi + gj * gj))[:n]
        x, y = gi[order] * d, gj[order] * d
    return np.stack([x, y, np.full(n, alt)], axis=1).astype(np.float64)


def instance(ground_kind, slots, n, rng):
    """(ground, air): (n, 3) float64 arrays [m] of one family."""
    return ground_layout(ground_kind, n, 10.0, rng), air_formation(slots, n, 20.0, 30.0)


def write_instance(path, ground, air):
    with open(path, "wb") as f:
        f.write(np.int32(len(ground)).tobytes())
        f.write(np.ascontiguousarray(ground, dtype="<f8").tobytes())
        f.write(np.ascontiguousarray(air, dtype="<f8").tobytes())


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bench", default="build/bin/bench-assignment")
    ap.add_argument("--sizes", type=int, nargs="+", default=[100, 500, 1000, 2000])
    ap.add_argument("--grounds", nargs="+", default=GROUNDS, choices=GROUNDS)
    ap.add_argument("--slots", nargs="+", default=SLOTS, choices=SLOTS)
    ap.add_argument("--inits", nargs="+", default=["automatic"],
                    help="starting prices to time: automatic auction jonker_volgenant zero")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--no-scipy", action="store_true", help="time swarmsim only")
    args = ap.parse_args()

    rng = np.random.default_rng(args.seed)
    tmp = tempfile.mkdtemp(prefix="swarmsim_lap_")
    cases = []
    for g in args.grounds:
        for s in args.slots:
            for n in args.sizes:
                ground, air = instance(g, s, n, rng)
                path = os.path.join(tmp, f"{g}_{s}_{n}.bin")
                write_instance(path, ground, air)
                cases.append((g, s, n, ground, air, path))

    head = (["ground", "slots", "n", "swarmsim matrix [ms]"] +
            [f"solve {i} [ms]" for i in args.inits] +
            ([] if args.no_scipy else
             ["scipy cdist [ms]", "scipy LSA [ms]", "speed-up", "same total"]))
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    ok = True
    for g, s, n, ground, air, path in cases:
        out = subprocess.run([args.bench, str(args.repeats), ",".join(args.inits), path],
                             check=True, capture_output=True, text=True).stdout
        o = json.loads(out)
        row = [g, s, str(n), f"{o['build_ms']:.2f}"] + [f"{t:.2f}" for t in o["solve_ms"]]
        if not args.no_scipy:
            best_b = best_s = math.inf
            for _ in range(args.repeats):
                t0 = time.process_time()
                cost = cdist(ground, air)
                t1 = time.process_time()
                r, c = linear_sum_assignment(cost)
                t2 = time.process_time()
                best_b, best_s = min(best_b, t1 - t0), min(best_s, t2 - t1)
            total = float(cost[r, c].sum())
            same = all(abs(total - t) <= 1e-9 * max(1.0, total) for t in o["total_m"])
            ok &= same
            ours_ms = o["build_ms"] + o["solve_ms"][0]
            sp_ms = 1e3 * (best_b + best_s)
            row += [f"{1e3 * best_b:.2f}", f"{1e3 * best_s:.2f}", f"{sp_ms / ours_ms:.1f}x",
                    f"{'yes' if same else 'NO'} ({o['total_m'][0]:.3f} vs {total:.3f})"]
        print("| " + " | ".join(row) + " |", flush=True)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
