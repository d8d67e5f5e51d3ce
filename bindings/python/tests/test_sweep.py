"""Sweeps: 20 runs locally, the same on a Dask LocalCluster, resuming after a kill, relative
paths of real scenarios, the wide and long tables, and plots of a metric against a parameter."""
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
import yaml

import swarmsim
from conftest import DATA, ROOT

PERIODS = [50, 100, 200, 400]
SEEDS = [1, 2, 3, 4, 5]


def tiny_sweep(out) -> swarmsim.Sweep:
    return swarmsim.Sweep(base=str(DATA / "heartbeat_tiny.yaml"), grid={"modules.0.params.period_ms": PERIODS},
                          seeds=SEEDS, out=out, workers=2)


@pytest.fixture(scope="module")
def local_table(tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep") / "local"
    return out, swarmsim.run_sweep(tiny_sweep(out), progress=False)


def test_local_sweep_runs_every_point_and_seed(local_table):
    out, table = local_table
    assert len(table) == 20
    assert (table["status"] == "completed").all(), table[["run", "status", "error"]]
    assert sorted(zip(table["modules.0.params.period_ms"], table["seed"])) == \
        sorted((p, s) for p in PERIODS for s in SEEDS)
    # The metrics follow the parameter: 1 s of heartbeats from 3 UAVs at each period.
    sent = table.groupby("modules.0.params.period_ms")["metrics.heartbeat.heartbeats_sent"].unique()
    # 3 UAVs beat for 1 s, their phases spread by period/3: at 400 ms they send 3 + 3 + 2.
    assert {p: list(v) for p, v in sent.items()} == {50: [60.0], 100: [30.0], 200: [15.0], 400: [8.0]}
    assert (table["metrics.heartbeat.delivery_ratio"] == 1.0).all()
    # Each run isolated: its own folder and its own run id.
    run_ids = {json.loads((Path(d) / "run.json").read_text())["run_id"] for d in table["dir"]}
    assert len(run_ids) == 20 and table["dir"].nunique() == 20
    # Two runs at a time: each leaves CPU placement to the scheduler (docs/cosim.md).
    resolved = yaml.safe_load((Path(table["dir"][0]) / "scenario.resolved.yaml").read_text())
    assert resolved["cosim"]["cpu_affinity"] == "none"
    # The aggregated table, in both formats.
    csv, parquet = pd.read_csv(out / "results.csv"), pd.read_parquet(out / "results.parquet")
    assert len(csv) == len(parquet) == 20
    assert list(parquet["metrics.heartbeat.heartbeats_sent"]) == list(table["metrics.heartbeat.heartbeats_sent"])


def test_the_wide_table_holds_scalars_and_the_long_table_every_number(local_table):
    out, table = local_table
    wide = pd.read_parquet(out / "results.parquet")
    # Per-UAV lists are not flattened into columns (3 UAVs: 3 columns per list before).
    assert not [c for c in wide.columns if c.startswith("metrics.engine.distance_flown_m")]
    assert len(wide.columns) < 40, list(wide.columns)
    long = pd.read_parquet(out / "results_long.parquet")
    assert list(long.columns) == ["run", "index", "seed", "modules.0.params.period_ms", "metric", "value"]
    row = long[(long["metric"] == "engine.distance_flown_m.2") & (long["index"] == 0)]
    run_json = json.loads((Path(table["dir"][0]) / "run.json").read_text())
    assert list(row["value"]) == [run_json["metrics"]["engine"]["distance_flown_m"][2]]
    sent = long[long["metric"] == "heartbeat.heartbeats_sent"].sort_values("index")
    assert list(sent["value"]) == list(table["metrics.heartbeat.heartbeats_sent"])


def test_run_folders_are_named_by_their_parameter_values(local_table):
    _, table = local_table
    assert table["run"][0] == "0000-period_ms=50,seed=1"
    assert table["run"][19] == "0019-period_ms=400,seed=5"
    assert [Path(d).name for d in table["dir"]] == list(table["run"])


def test_plot_a_metric_against_a_parameter_with_the_spread_over_seeds(local_table, tmp_path):
    from swarmsim.sweep_plot import SweepPlotError, plot_sweep
    out, _ = local_table
    png = plot_sweep(out, x="period_ms", y="heartbeat.heartbeats_sent", out=tmp_path)
    assert png == tmp_path / "heartbeat.heartbeats_sent_vs_period_ms.png" and png.stat().st_size > 10000
    with pytest.raises(SweepPlotError, match=r"^--x colour: not a grid key of this sweep "
                                             r"\(grid keys: modules.0.params.period_ms\)$"):
        plot_sweep(out, x="colour", y="heartbeat.heartbeats_sent")
    with pytest.raises(SweepPlotError, match=r"^--y heartbeat.sent: no such metric in this sweep's runs "
                                             r"\(metrics: .*engine.distance_flown_m.N, "):
        plot_sweep(out, x="period_ms", y="heartbeat.sent")
    # Through the C++ CLI's delegation, and the one-line errors.
    svg = subprocess.run([swarmsim.find_cli(), "plot", str(out), "--x", "params.period_ms", "--y",
                          "metrics.heartbeat.delivery_ratio", "--format", "svg", "--out", str(tmp_path)],
                         capture_output=True, text=True, timeout=120)
    assert svg.returncode == 0, svg.stderr
    assert svg.stdout.strip() == str(tmp_path / "heartbeat.delivery_ratio_vs_period_ms.svg")
    bare = subprocess.run([swarmsim.find_cli(), "plot", str(out)], capture_output=True, text=True, timeout=120)
    assert bare.returncode == 2
    assert bare.stderr.strip() == f"swarmsim plot: {out}: a sweep folder needs --x PARAM and --y METRIC"


def test_the_same_sweep_on_a_dask_local_cluster(local_table, tmp_path):
    from dask.distributed import Client, LocalCluster
    _, local = local_table
    # A real TCP scheduler address, on loopback only.
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=False, protocol="tcp", host="127.0.0.1",
                      dashboard_address=None) as cluster:
        assert cluster.scheduler_address.startswith("tcp://127.0.0.1:")
        # A connected Client (the caller's, left open) ...
        with Client(cluster) as client:
            table = swarmsim.run_sweep(tiny_sweep(tmp_path / "dask"), scheduler=client, progress=False)
            assert client.status == "running"
        # ... or the scheduler's address.
        by_address = swarmsim.run_sweep(tiny_sweep(tmp_path / "by_address"), scheduler=cluster.scheduler_address,
                                        progress=False, limit=2)
    assert len(by_address) == 2 and (by_address["status"] == "completed").all()
    assert len(table) == 20 and (table["status"] == "completed").all()
    assert not table["reused"].any()
    metrics = [c for c in table.columns if c.startswith("metrics.")]
    # Deterministic runs: the cluster's table holds exactly the local one's metrics.
    pd.testing.assert_frame_equal(table[["run"] + metrics], local[["run"] + metrics])


def test_an_interrupted_sweep_resumes_without_redoing_finished_runs(tmp_path):
    spec = {"base": str(DATA / "heartbeat_tiny.yaml"), "grid": {"modules.0.params.hover_s": [15]},
            "seeds": {"from": 1, "count": 8}, "out": str(tmp_path / "resume"), "workers": 2}
    sweep_file = tmp_path / "resume.yaml"
    sweep_file.write_text(yaml.safe_dump(spec))
    runs = tmp_path / "resume" / "runs"

    def finished():
        return {p.parent.name: p.stat().st_mtime_ns for p in runs.glob("*/run.json")
                if json.loads(p.read_text() or "{}").get("status") == "completed"}

    # Through the C++ CLI's delegation: `swarmsim sweep` runs `python -m swarmsim sweep`.
    proc = subprocess.Popen([swarmsim.find_cli(), "sweep", str(sweep_file), "--no-progress"],
                            start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    deadline = time.monotonic() + 60
    while len(finished()) < 2 and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)  # the sweep, its workers and their runs
    proc.wait()
    time.sleep(0.3)
    done_before = finished()
    assert 2 <= len(done_before) < 8, "the sweep was not interrupted midway"

    table = swarmsim.run_sweep(sweep_file, progress=False)
    assert len(table) == 8 and (table["status"] == "completed").all(), table[["run", "status", "error"]]
    reused = set(table.loc[table["reused"], "run"])
    assert reused == set(done_before)
    after = finished()
    assert all(after[name] == mtime for name, mtime in done_before.items())  # not redone

    # A third pass redoes nothing at all.
    again = swarmsim.run_sweep(sweep_file, progress=False)
    assert again["reused"].all()


def test_sweep_cli_and_errors(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("grid: {}\n")
    with pytest.raises(ValueError, match="base: required"):
        swarmsim.Sweep.from_yaml(bad)
    typo = swarmsim.Sweep(base=str(DATA / "heartbeat_tiny.yaml"), grid={"uavs.colour": ["red"]}, out=tmp_path / "t")
    with pytest.raises(ValueError, match="uavs.colour: unknown key"):
        swarmsim.run_sweep(typo, progress=False)
    assert not (tmp_path / "t" / "runs").exists()  # nothing was started
    spec = tmp_path / "two.yaml"
    spec.write_text(yaml.safe_dump({"base": str(DATA / "heartbeat_tiny.yaml"), "seeds": [1, 2],
                                    "grid": {"uavs.count": [2]}}))
    proc = subprocess.run([sys.executable, "-m", "swarmsim", "sweep", str(spec), "--out", str(tmp_path / "o"),
                           "--no-progress"], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "2/2 runs completed" in proc.stdout
    table = pd.read_csv(tmp_path / "o" / "results.csv")
    assert list(table["uavs.count"]) == [2, 2] and list(table["seed"]) == [1, 2]


def test_ctrl_c_stops_a_sweep_with_a_full_table_and_status_130(tmp_path):
    spec = {"base": str(DATA / "heartbeat_tiny.yaml"), "grid": {"modules.0.params.hover_s": [15]},
            "seeds": {"from": 1, "count": 8}, "out": str(tmp_path / "int"), "workers": 2}
    sweep_file = tmp_path / "int.yaml"
    sweep_file.write_text(yaml.safe_dump(spec))
    # SIGINT as a terminal gives it, also when this test runs in the background of a
    # script (which starts it ignored, and Python then keeps it ignored).
    proc = subprocess.Popen([sys.executable, "-m", "swarmsim", "sweep", str(sweep_file), "--no-progress"],
                            start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 60
    while not list((tmp_path / "int" / "runs").glob("*/run.json")) and time.monotonic() < deadline:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGINT)  # what Ctrl-C does: the whole foreground group
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert "interrupted" in err and "the same command resumes" in err
    table = pd.read_csv(tmp_path / "int" / "results.csv")
    assert len(table) == 8  # one row per run, done or not
    assert (table["status"] != "completed").any()
    again = swarmsim.run_sweep(sweep_file, progress=False)
    assert (again["status"] == "completed").all()
    assert set(again.loc[again["reused"], "run"]) == set(table.loc[table["status"] == "completed", "run"])


def _copy(src: Path, dst: Path) -> Path:
    dst.parent.mkdir(parents=True, exist_ok=True)
    dst.write_bytes(src.read_bytes())
    return dst


def test_relative_paths_of_the_base_and_of_the_grid_resolve_wherever_the_run_is(tmp_path):
    # The base scenario names its buildings relative to its own folder; the sweep file,
    # in another folder, sweeps over a second buildings file relative to itself.
    buildings = ROOT / "scenarios" / "comms_stress" / "canyon_buildings.geojson"
    base = yaml.safe_load((DATA / "heartbeat_tiny.yaml").read_text())
    base["uavs"]["center_m"] = [0, -140, 0]  # south of the canyon's blocks
    base["world"] = {"buildings": "data/blocks.geojson"}
    _copy(buildings, tmp_path / "base" / "data" / "blocks.geojson")
    (tmp_path / "base" / "scenario.yaml").write_text(yaml.safe_dump(base))
    _copy(buildings, tmp_path / "sweeps" / "other_blocks.geojson")
    spec = {"base": "../base/scenario.yaml", "out": "out", "seeds": [1],
            "grid": {"world.buildings": ["../base/data/blocks.geojson", "other_blocks.geojson"]}}
    sweep_file = tmp_path / "sweeps" / "paths.yaml"
    sweep_file.write_text(yaml.safe_dump(spec))
    proc = subprocess.run([swarmsim.find_cli(), "sweep", str(sweep_file), "--no-progress"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    table = pd.read_csv(tmp_path / "sweeps" / "out" / "results.csv")  # `out` is relative to the sweep file
    assert (table["status"] == "completed").all(), table[["run", "error"]]
    used = [yaml.safe_load((Path(d) / "scenario.resolved.yaml").read_text())["world"]["buildings"]
            for d in table["dir"]]
    assert used == [str(tmp_path / "base" / "data" / "blocks.geojson"),
                    str(tmp_path / "sweeps" / "other_blocks.geojson")]


@pytest.mark.parametrize("scenario, key", [("muscop/qgc_control.yaml", "mission_file"),
                                           ("comms_stress/canyon_jammer.yaml", "buildings")])
def test_a_sweep_of_a_shipped_scenario_with_relative_data_validates(tmp_path, scenario, key):
    # Every grid point's scenario is validated by the CLI from the sweep's folder.
    sweep = swarmsim.Sweep(base=str(ROOT / "scenarios" / scenario), grid={"seed": [1, 2]}, out=tmp_path / "o")
    (tmp_path / "o").mkdir()
    tasks = sweep.tasks(tmp_path / "o")
    from swarmsim.sweep import _validate_points
    _validate_points(tasks, swarmsim.find_cli(), tmp_path / "o")
    text = yaml.safe_dump(tasks[0]["scenario"])
    path = next(line.split(": ", 1)[1] for line in text.splitlines() if line.strip().startswith(key + ":"))
    assert Path(path).is_absolute() and Path(path).is_file()
