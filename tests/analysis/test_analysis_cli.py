"""``truckdyn channels`` and ``truckdyn compare`` through Typer's runner (the functions
registered on a small app, as cli.py registers them)."""

from __future__ import annotations

import json

import numpy as np
import typer
from typer.testing import CliRunner

from truckdyn.analysis.cli import channels, compare
from truckdyn.io.result import Result, RunInfo

app = typer.Typer()
app.command("channels")(channels)
app.command("compare")(compare)
runner = CliRunner()

CORNERS = [f"tractor.axle{a}.{s}.dz" for a in (1, 2) for s in ("left", "right")]


def run_files(tmp_path):
    t = np.arange(0.0, 4.0 + 1e-9, 1e-3)
    data = {
        "tractor.chassis.cg.yaw_rate": 0.1 * np.sin(2 * np.pi * 0.5 * t),
        **{c: 0.01 * k * np.sin(2 * np.pi * 1.5 * t) for k, c in enumerate(CORNERS, 1)},
    }
    units = {"tractor.chassis.cg.yaw_rate": "rad/s", **dict.fromkeys(CORNERS, "m")}
    info = RunInfo(status="rollover", message="semitrailer rolled over at t = 3.9 s")
    results = Result(t, data, units, info).write_parquet(tmp_path / "run.parquet")
    tm = np.arange(0.2, 3.8, 5e-3)
    measured = Result(tm, {n: 1.05 * np.interp(tm, t, v) for n, v in data.items()}, units)
    return results, measured.write_csv(tmp_path / "measured.csv")


def test_channels_lists_names_units_and_status(tmp_path):
    results, _ = run_files(tmp_path)
    r = runner.invoke(app, ["channels", str(results)])
    assert r.exit_code == 0, r.output
    lines = r.output.splitlines()
    assert (
        "4001 samples, 0..4 s, 5 channels; truckdyn 0.1.0; status rollover: semitrailer "
        "rolled over" in lines[0]
    )
    assert lines[1].split() == ["time", "s"]
    assert lines[2].split() == ["tractor.chassis.cg.yaw_rate", "rad/s"]
    assert [ln.split()[1] for ln in lines[3:]] == ["m"] * 4


def test_channels_of_a_bad_file_is_one_error_line(tmp_path):
    bad = tmp_path / "x.parquet"
    bad.write_text("not parquet")
    r = runner.invoke(app, ["channels", str(bad)])
    assert r.exit_code == 2
    assert r.output.startswith("error: ") and "x.parquet: not a readable Parquet file" in r.output
    assert len(r.output.strip().splitlines()) == 1
    r = runner.invoke(app, ["channels", str(tmp_path / "missing.parquet")])
    assert r.exit_code == 2 and "missing.parquet: no such file" in r.output


def test_compare_prints_metrics_and_writes_json_and_plots(tmp_path):
    results, measured = run_files(tmp_path)
    out, png, grid = tmp_path / "cmp.json", tmp_path / "cmp.png", tmp_path / "grid.png"
    r = runner.invoke(
        app, ["compare", str(results), str(measured), "--json", str(out), "--plot", str(png)]
    )
    assert r.exit_code == 0, r.output
    assert "both filtered at 45 Hz (zero phase)" in r.output and "-4.8%" in r.output
    data = json.loads(out.read_text())
    assert data["cutoff_hz"] == 45.0 and set(data["channels"]) == {
        "tractor.chassis.cg.yaw_rate",
        *CORNERS,
    }
    yaw = data["channels"]["tractor.chassis.cg.yaw_rate"]
    assert abs(yaw["relative_peak_error"] - (1 / 1.05 - 1)) < 1e-9
    assert png.stat().st_size > 20_000
    r = runner.invoke(
        app,
        [
            "compare",
            str(results),
            str(measured),
            "--cutoff-hz",
            "20",
            "--channels",
            ",".join(CORNERS),
            "--normalise",
            "*.dz",
            "--reference-window",
            "0.2,1.0",
            "--plot",
            str(grid),
            "--corners",
            ",".join(CORNERS),
        ],
    )
    assert r.exit_code == 0, r.output
    assert "both filtered at 20 Hz" in r.output and "yaw_rate" not in r.output
    assert grid.stat().st_size > 20_000


def test_compare_errors_are_one_line_and_exit_2(tmp_path):
    results, measured = run_files(tmp_path)
    text = measured.read_text().replace("tractor.axle2.left.dz", "tractor.axle2.lft.dz", 1)
    misnamed = tmp_path / "misnamed.csv"
    misnamed.write_text(text)
    cases = [
        (
            ["compare", str(results), str(misnamed)],
            "misnamed.csv:1: column(s) not among the result's channels: 'tractor.axle2.lft.dz' "
            "(did you mean tractor.axle2.left.dz",
        ),
        (
            ["compare", str(results), str(measured), "--cutoff-hz", "150"],
            "measured.csv: cutoff 150 Hz must be positive and below the Nyquist frequency 100 Hz",
        ),
        (
            ["compare", str(results), str(measured), "--corners", "a.b,c.d"],
            "--corners: expected four channels",
        ),
        (
            ["compare", str(results), str(measured), "--reference-window", "2,1"],
            "--reference-window: T_START must be before T_END",
        ),
        (
            ["compare", str(results), str(measured), "--channels", "tractor.axle1.left.dzz"],
            "column(s) missing: 'tractor.axle1.left.dzz' (did you mean tractor.axle1.left.dz",
        ),
        (["compare", str(tmp_path / "none.parquet"), str(measured)], "none.parquet: no such file"),
    ]
    for args, message in cases:
        r = runner.invoke(app, args)
        assert r.exit_code == 2, (args, r.output)
        assert r.output.startswith("error: ") and message in r.output, r.output
        assert len(r.output.strip().splitlines()) == 1, r.output
