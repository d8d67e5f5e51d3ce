#!/usr/bin/env python3
"""Exact assignment: swarmsim's Jonker-Volgenant solver against
scipy.optimize.linear_sum_assignment on the same instances, one table.

usage: bench/assignment_vs_scipy.py [--bench build/bin/bench-assignment]
       [--sizes 100 500 1000 2000] [--repeats 3] [--seed 1]

Instances (thesis setup, ch. 4-5): ground positions random with >= 10 m
spacing (jittered cells of 14 m), air slots of a matrix, circle or linear
formation 20 m apart at 30 m altitude, centred on the ground layout. Both
solvers get the same float64 arrays; the script checks that the totals agree.
Times are process CPU time, best of --repeats (the build machine is shared,
so wall time would measure the neighbours).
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


def random_ground(n, d, rng):
    side = math.ceil(math.sqrt(2 * n))
    cells = rng.permutation(side * side)[:n]
    i, j = cells // side, cells % side
    cell = 1.4 * d
    x = (i - (side - 1) / 2) * cell + rng.uniform(-0.2 * d, 0.2 * d, n)
    y = (j - (side - 1) / 2) * cell + rng.uniform(-0.2 * d, 0.2 * d, n)
    return np.stack([x, y, np.zeros(n)], axis=1)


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
    else:  # matrix: nearest grid points to the centre
        k = math.ceil(math.sqrt(n))
        g = np.arange(-k, k + 1)
        gi, gj = np.meshgrid(g, g, indexing="ij")
        gi, gj = gi.ravel(), gj.ravel()
        order = np.lexsort((np.arctan2(gj, gi) % (2 * math.pi), gi * gi + gj * gj))[:n]
        x, y = gi[order] * d, gj[order] * d
    return np.stack([x, y, np.full(n, alt)], axis=1).astype(np.float64)


def write_instance(path, ground, air):
    with open(path, "wb") as f:
        f.write(np.int32(len(ground)).tobytes())
        f.write(np.ascontiguousarray(ground, dtype="<f8").tobytes())
        f.write(np.ascontiguousarray(air, dtype="<f8").tobytes())


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bench", default="build/bin/bench-assignment")
    ap.add_argument("--sizes", type=int, nargs="+", default=[100, 500, 1000, 2000])
    ap.add_argument("--shapes", nargs="+", default=["matrix", "circle", "linear"])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()

    rng = np.random.default_rng(args.seed)
    tmp = tempfile.mkdtemp(prefix="swarmsim_lap_")
    cases = []
    for shape in args.shapes:
        for n in args.sizes:
            ground = random_ground(n, 10.0, rng)
            air = air_formation(shape, n, 20.0, 30.0)
            path = os.path.join(tmp, f"{shape}_{n}.bin")
            write_instance(path, ground, air)
            cases.append((shape, n, ground, air, path))

    out = subprocess.run([args.bench, str(args.repeats)] + [c[4] for c in cases],
                         check=True, capture_output=True, text=True).stdout
    ours = [json.loads(line) for line in out.splitlines() if line.strip()]

    print(f"| formation | n | swarmsim matrix [ms] | swarmsim solve [ms] | swarmsim total [ms] "
          f"| (JV init solve [ms]) | scipy cdist [ms] | scipy LSA [ms] | scipy total [ms] "
          f"| speed-up | same total |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    ok = True
    for (shape, n, ground, air, _), o in zip(cases, ours):
        best_b = best_s = math.inf
        for _ in range(args.repeats):
            t0 = time.process_time()
            cost = cdist(ground, air)
            t1 = time.process_time()
            r, c = linear_sum_assignment(cost)
            t2 = time.process_time()
            best_b, best_s = min(best_b, t1 - t0), min(best_s, t2 - t1)
        total = float(cost[r, c].sum())
        same = (abs(total - o["total_m"]) <= 1e-9 * max(1.0, total) and
                abs(total - o["total_jv_init_m"]) <= 1e-9 * max(1.0, total))
        ok &= same
        ours_ms = o["build_ms"] + o["solve_ms"]
        sp_ms = 1e3 * (best_b + best_s)
        print(f"| {shape} | {n} | {o['build_ms']:.2f} | {o['solve_ms']:.2f} | {ours_ms:.2f} "
              f"| ({o['solve_jv_init_ms']:.2f}) | {1e3 * best_b:.2f} | {1e3 * best_s:.2f} | {sp_ms:.2f} | {sp_ms / ours_ms:.1f}x "
              f"| {'yes' if same else 'NO'} ({o['total_m']:.3f} vs {total:.3f}) |")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
