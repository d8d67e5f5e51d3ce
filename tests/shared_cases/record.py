#!/usr/bin/env python3
"""Re-records the library-computed values of assignment.json and conflicts.json (slots,
distances, collisions, conflicts, batches) from the C++ libraries through swarmsim.core,
keeping every case's inputs. For use on purpose, after a change that moves them (e.g. of
the random streams behind `random_ground` layouts and the `random` method); review the
diff before committing it.

Usage: tests/netns-exec.sh .venv/bin/python tests/shared_cases/record.py   (after make build)
"""
import json
import pathlib
import sys

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent.parent / "bindings" / "python" / "tests"))
from test_core_shared_cases import layout  # noqa: E402  (the layouts the tests build)
from swarmsim.core import assignment, takeoff  # noqa: E402


def record_assignment(doc):
    for case in doc["cases"]:
        ground, air = layout(case["ground"]), layout(case["air"])
        for want in case["results"]:
            got = assignment.assign(ground, air, method=want["method"], seed=want["seed"],
                                    collision_distance_m=case["collision_distance_m"])
            want["slot_of_uav"] = got.slot_of_uav.tolist()
            want["total_distance_m"] = got.total_distance_m
            want["potential_collisions"] = got.potential_collisions


def record_batching(n, conflicts, want):
    got = takeoff.make_batches(n, np.array(conflicts, dtype=np.int64).reshape(-1, 2), want["method"])
    want.update(batches=got.batches, used=got.used, recursive_batches=got.recursive_batches,
                dsatur_batches=got.dsatur_batches)


def record_conflicts(doc):
    for case in doc["path_cases"]:
        ground, air = layout(case["ground"]), layout(case["air"])
        slots = case.get("slot_of_uav")
        if slots is None:
            slots = assignment.assign(ground, air, method=case["assignment"],
                                      count_collisions=False).slot_of_uav
        paths = takeoff.make_flight_paths(ground, air, slots, **case["path"])
        found = {}
        for d in case["detections"]:
            params = {k: v for k, v in d.items() if k != "conflicts"}
            got = takeoff.detect_conflicts(paths, **params)
            d["conflicts"] = got.tolist()
            found.setdefault(d["detector"], d["conflicts"])
        for b in case["batchings"]:
            record_batching(len(ground), found[b["of"]], b)
    for case in doc["graph_cases"]:
        for b in case["batchings"]:
            record_batching(case["n"], case["conflicts"], b)


def dumps(value, depth=0):
    """JSON as the case files write it: one space per level, lists of numbers (or of lists
    of numbers) on one line."""
    pad, inner = " " * depth, " " * (depth + 1)
    flat = lambda v: not isinstance(v, (dict, list)) or (  # noqa: E731
        isinstance(v, list) and all(not isinstance(x, (dict, list)) for x in v))
    if isinstance(value, list) and all(flat(v) for v in value):
        return json.dumps(value)
    if isinstance(value, list):
        return "[\n" + ",\n".join(inner + dumps(v, depth + 1) for v in value) + "\n" + pad + "]"
    if isinstance(value, dict):
        items = (f"{inner}{json.dumps(k)}: {dumps(v, depth + 1)}" for k, v in value.items())
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    return json.dumps(value)


for name, record in (("assignment.json", record_assignment), ("conflicts.json", record_conflicts)):
    path = HERE / name
    doc = json.loads(path.read_text())
    record(doc)
    path.write_text(dumps(doc) + "\n")
    print(f"record.py: wrote {path}")
