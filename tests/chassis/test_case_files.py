"""Chassis case files and the CLI: exact keys, numbers as numbers, clear errors."""

import json
import math
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from truckdyn.chassis.case import load_case
from truckdyn.cli import app, shipped_chassis
from truckdyn.describe.files import SpecError, read_yaml

GOOD = """\
schema_version: 1
chassis:
  length: 13.6
  segments: 200
  EI_vertical: 2.0e7
  EI_lateral: 6.0e7
  GJ: 2.0e5
  mass_per_length: 0.0
  neutral_axis_height: 0.0
gravity: 0.0
loads:
  - {kind: point, x: 5.0, fz: -10000.0}
  - {kind: uniform, x_start: 0.0, x_end: 13.6, qz: -2000.0}
supports:
  - {x: 0.5, kz: rigid, ky: rigid, k_roll: 1.0e6}
  - {x: 12.0, kz: 3.0e6, ky: rigid}
"""

runner = CliRunner()


def write(tmp_path: Path, text: str, name="case.yaml") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def test_the_issue_example_runs_and_reads_exponents_as_numbers(tmp_path):
    assert yaml.safe_load("a: 2.0e7")["a"] == "2.0e7"  # the YAML 1.1 pitfall we handle
    assert read_yaml(write(tmp_path, "a: 2.0e7\nb: 1e6\nc: -3.5E-2\nd: 7\ne: yes\nf: true\n")) == {
        "a": 2.0e7,
        "b": 1e6,
        "c": -0.035,
        "d": 7,
        "e": "yes",
        "f": True,
    }  # YAML 1.2
    chassis, loads, options = load_case(write(tmp_path, GOOD))
    assert chassis.EI_vertical[0] == 2.0e7 and chassis.lengths.size == 200
    d = chassis.solve(loads, **options)
    total = 10000.0 + 2000.0 * 13.6
    assert sum(r.fz for r in d.support_reactions) == pytest.approx(total, rel=1e-12)


BAD = [
    ("EI_vertical: 2.0e7", "EI_vertical: -2.0e7", r"chassis\.EI_vertical: must be positive"),
    ("kz: 3.0e6", "kz: 0.0", r"supports\[1\]\.kz: stiffness must be positive"),
    ("kz: 3.0e6", "kz: .nan", r"supports\[1\]\.kz: expected a finite number"),
    ("x: 5.0, fz", "x: 15.0, fz", r"loads\[0\]\.x: 15.0 m is outside the chassis"),
    ("x_end: 13.6", "x_end: 14.0", r"loads\[1\]: \[x_start, x_end\]"),
    ("  - {x: 12.0, kz: 3.0e6, ky: rigid}\n", "", r"supports: kz is given at 1 distinct"),
    ("gravity: 0.0", "gravity: 0.0\ngravty: 9.81", r"gravty: unknown key"),
    ("fz: -10000.0}", "fz: -10000.0, x_start: 1.0}", r"loads\[0\]: .*does not take x_start"),
    ("segments: 200", "segments: two", r"chassis\.segments"),
    ("schema_version: 1", "schema_version: 2", r"schema_version: unsupported"),
    ("GJ: 2.0e5", "GJ: [[0.0, 2.0e5], [20.0, 1.0e5]]", r"chassis\.GJ: x_from must increase"),
    ("ky: rigid}", "ky: rigid, psi: 0.1, psi: 0.2}", r"duplicate key 'psi'"),
]


@pytest.mark.parametrize(("old", "new", "message"), BAD, ids=[b[2][:30] for b in BAD])
def test_bad_input_names_file_and_key(tmp_path, old, new, message):
    assert old in GOOD
    path = write(tmp_path, GOOD.replace(old, new, 1), name="bad_case.yaml")
    with pytest.raises(SpecError, match=r"bad_case\.yaml.*" + message):
        load_case(path)
    result = runner.invoke(app, ["chassis", "solve", str(path)])
    assert result.exit_code == 2
    assert "bad_case.yaml" in result.output and "Traceback" not in result.output


def test_missing_file_and_broken_yaml(tmp_path):
    with pytest.raises(SpecError, match=r"nope\.yaml: cannot read"):
        load_case(tmp_path / "nope.yaml")
    with pytest.raises(SpecError, match=r"broken.yaml \(line 2.*not valid YAML"):
        load_case(write(tmp_path, "a: [1, 2\nb: 3\n", "broken.yaml"))


def test_cli_solve_writes_exactly_the_documented_keys(tmp_path):
    out = tmp_path / "r" / "out.json"
    png = tmp_path / "r" / "out.png"
    result = runner.invoke(
        app,
        [
            "chassis",
            "solve",
            str(write(tmp_path, GOOD)),
            "--stations",
            "0.5,5.0,12.0",
            "--json",
            str(out),
            "--plot",
            str(png),
        ],
    )
    assert result.exit_code == 0, result.output
    data = json.loads(out.read_text())
    assert set(data) == {
        "stations",
        "vertical_deflection",
        "lateral_deflection",
        "twist",
        "vertical_slope",
        "bending_moment_vertical",
        "bending_moment_lateral",
        "torque",
        "support_reactions",
        "residuals",
    }
    assert data["stations"] == [0.5, 5.0, 12.0]
    assert [set(r) for r in data["support_reactions"]] == [{"x", "fz", "fy", "mx"}] * 2
    assert set(data["residuals"]) == {"force", "moment"}
    assert abs(data["vertical_deflection"][0]) < 1e-15  # rigid support at 0.5 m
    assert png.stat().st_size > 10_000
    assert not [p for p in out.parent.iterdir() if p.name.startswith(".")]  # no temp files


def test_cli_bad_stations():
    result = runner.invoke(
        app, ["chassis", "solve", str(shipped_chassis("flatbed")), "--stations", "1.0,abc"]
    )
    assert result.exit_code == 2 and "--stations" in result.output
    result = runner.invoke(
        app, ["chassis", "solve", str(shipped_chassis("flatbed")), "--stations", "20.0"]
    )
    assert result.exit_code == 2 and "stations: must lie on the chassis" in result.output


def test_shipped_flatbed_is_plausible():
    """The reference flatbed: weights balance, the tridem shares, the stops are not hit."""
    chassis, loads, options = load_case(shipped_chassis("flatbed"))
    d = chassis.solve(loads, **options)
    weight = 2 * 98100.0 + 305.0 * 13.6 * 9.81
    fz = [r.fz for r in d.support_reactions]
    assert sum(fz) == pytest.approx(weight, rel=1e-12)
    assert 0.15 * weight < fz[0] < 0.4 * weight  # kingpin
    assert sum(fy.fy for fy in d.support_reactions) == pytest.approx(
        2 * 19620.0 + 305.0 * 13.6 * 1.962, rel=1e-12
    )
    # the payload calibrated to an SRT of 0.31 g: at 0.2 g the whole-vehicle steady model
    # (truckdyn steady flatbed --ay 0.2) rolls the trailer 4.2° at the front, 9.7° at the rear
    assert 0.0 < max(abs(d.twist)) < math.radians(9.7)
    assert d.iterations["roll_feedback"] > 1
