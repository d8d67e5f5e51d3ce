"""Plots from a run's outputs."""
import subprocess


import swarmsim
from swarmsim import plot

PNG = b"\x89PNG\r\n\x1a\n"


def test_plot_run_writes_every_plot_as_png(waypoints_run, tmp_path):
    paths = plot.plot_run(waypoints_run, tmp_path)
    assert sorted(p.name for p in paths) == sorted(
        ["trajectories.png", "altitude.png", "delivery.png", "delay.png", "timeline.png"])
    for p in paths:
        data = p.read_bytes()
        assert data[:8] == PNG and len(data) > 10_000, p


def test_svg_and_single_plots(waypoints_run, tmp_path):
    svg = plot.trajectories_xy(waypoints_run, tmp_path / "t.svg").read_text()
    assert svg.lstrip().startswith("<?xml") and svg.count("<path") > 4
    tl = plot.timeline(waypoints_run, tmp_path / "tl.png", kinds=["command_completed", "waypoint_reached", "touchdown"])
    assert tl.stat().st_size > 5_000
    d = plot.link_distances(waypoints_run)
    assert len(d) == 12 and (d["distance_m"] > 0).all()  # 4 UAVs: 12 directed links


def test_swarmsim_plot_command(waypoints_run, tmp_path):
    # Through the C++ CLI's delegation to `python -m swarmsim plot`.
    proc = subprocess.run([swarmsim.find_cli(), "plot", str(waypoints_run.dir), "--out", str(tmp_path),
                           "--format", "svg"], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert len(list(tmp_path.glob("*.svg"))) == 5


def test_swarmsim_plot_kinds_picks_the_timeline_events(waypoints_run, tmp_path):
    cli = swarmsim.find_cli()
    proc = subprocess.run([cli, "plot", str(waypoints_run.dir), "--out", str(tmp_path), "--kinds",
                           "waypoint_reached, touchdown"], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "timeline.png").stat().st_size > 5_000
    proc = subprocess.run([cli, "plot", str(waypoints_run.dir), "--out", str(tmp_path), "--kinds", "takeof"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2
    assert proc.stderr.startswith(f"swarmsim plot: {waypoints_run.dir}: no events of kind takeof (the run has: ")
    assert "waypoint_reached" in proc.stderr
