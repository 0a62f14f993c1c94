"""`make demo` runs `truckdyn demo`: it must keep working at every commit."""

from typer.testing import CliRunner

from truckdyn.cli import app


def test_the_demo_writes_its_results_and_figures(tmp_path):
    res = CliRunner().invoke(app, ["demo", "--out", str(tmp_path)])
    assert res.exit_code == 0, res.output
    assert "double lane change, 60 km/h, beam chassis: reached the end" in res.output
    for name in (
        "flatbed.json",
        "flatbed.png",
        "double_lane_change_60kmh.parquet",
        "double_lane_change_60kmh/lateral.png",
        "double_lane_change_60kmh/trajectory.png",
        "double_lane_change_60kmh.html",
    ):
        assert (tmp_path / name).stat().st_size > 0, name
