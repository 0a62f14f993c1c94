"""`truckdyn steady`, `truckdyn srt` and `truckdyn steady-compare` on every shipped vehicle,
and their answers to bad input."""

import json

import pytest
import typer
from typer.testing import CliRunner

from truckdyn.steady.cli import srt, steady, steady_compare

# registered as the lead registers them in truckdyn.cli
app = typer.Typer()
app.command("steady")(steady)
app.command("srt")(srt)
app.command("steady-compare")(steady_compare)
runner = CliRunner()

SHIPPED = [
    "tractor_semitrailer_4x2",
    "flatbed",
    "tractor_semitrailer_6x4",
    "truck_full_trailer",
    "b_double",
]


@pytest.mark.parametrize("name", SHIPPED)
def test_both_commands_run_on_every_shipped_vehicle(name, tmp_path):
    out = tmp_path / "steady.json"
    result = runner.invoke(app, ["steady", name, "--ay", "0.2", "--json", str(out)])
    assert result.exit_code == 0, result.output
    d = json.loads(out.read_text())
    assert set(d) == {"ay_g", "units", "axles"} and d["ay_g"] == 0.2
    for u in d["units"]:
        assert set(u) == {"name", "stations", "roll_deg", "twist_deg"}
        assert len(u["stations"]) == len(u["roll_deg"]) and u["stations"][0] == 0.0
        assert u["twist_deg"] == pytest.approx(u["roll_deg"][0] - u["roll_deg"][-1])
        assert all(r > 0.0 for r in u["roll_deg"])  # a left turn rolls right side down
    for a in d["axles"]:
        assert set(a) == {"unit", "axle", "fz_left", "fz_right", "ltr"}
        assert 0.0 < a["ltr"] < 1.0 and a["fz_right"] > a["fz_left"]
    out = tmp_path / "srt.json"
    result = runner.invoke(app, ["srt", name, "--json", str(out)])
    assert result.exit_code == 0, result.output
    d = json.loads(out.read_text())
    assert set(d) == {"srt_g", "lift_off", "tilt_table_deg"}
    assert 0.3 < d["srt_g"] < 0.7 and 15.0 < d["tilt_table_deg"] < 35.0
    lifted = [a["ay_g"] for a in d["lift_off"] if a["ay_g"] is not None]
    assert lifted and max(lifted) == pytest.approx(d["srt_g"], abs=1e-9)
    assert all(set(a) == {"unit", "axle", "ay_g"} for a in d["lift_off"])


def test_steady_plot_and_chassis_switch(tmp_path):
    png = tmp_path / "f.png"
    result = runner.invoke(
        app,
        [
            "steady",
            "flatbed",
            "--ay",
            "0.2",
            "--plot",
            str(png),
            "--chassis",
            "trailer=rigid",
            "--chassis",
            "tractor=beam",
        ],
    )
    assert result.exit_code == 0, result.output
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "trailer        rigid" in result.output and "tractor        beam" in result.output


def test_radius_and_speed_instead_of_the_lateral_acceleration(tmp_path):
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    assert (
        runner.invoke(
            app, ["steady", "flatbed", "--radius", "100", "--speed", "14.007", "--json", str(a)]
        ).exit_code
        == 0
    )
    assert (
        runner.invoke(
            app, ["steady", "flatbed", "--ay", str(14.007**2 / 100 / 9.81), "--json", str(b)]
        ).exit_code
        == 0
    )
    assert json.loads(a.read_text()) == json.loads(b.read_text())


def test_comparison_report_of_the_flatbed(tmp_path):
    out, png = tmp_path / "cmp.json", tmp_path / "cmp.png"
    result = runner.invoke(app, ["steady-compare", "--json", str(out), "--plot", str(png)])
    assert result.exit_code == 0, result.output
    d = json.loads(out.read_text())
    assert set(d["models"]) == {"rigid", "lumped", "beam"}
    rigid, beam = d["models"]["rigid"], d["models"]["beam"]
    assert rigid["twist_deg"] == 0.0 and abs(beam["twist_deg"]) > 0.1
    for row in d["errors"]["rigid"]:
        assert row["steer_error_deg"] == pytest.approx(0.1 * row["roll_error_deg"])
    assert png.stat().st_size > 10_000


@pytest.mark.parametrize(
    ("args", "code", "words"),
    [
        (["steady", "no_such.yaml", "--ay", "0.2"], 2, "no_such.yaml: cannot read"),
        (["steady", "flatbed", "--ay", "nan"], 2, "--ay: expected a lateral acceleration"),
        (["steady", "flatbed", "--ay", "0.2", "--chassis", "trailer"], 2, "expected UNIT=KIND"),
        (
            ["steady", "flatbed", "--ay", "0.2", "--chassis", "trailer=soft"],
            2,
            "unknown chassis kind 'soft'",
        ),
        (
            ["steady", "flatbed", "--ay", "0.2", "--chassis", "dolly=rigid"],
            2,
            "unknown unit 'dolly'",
        ),
        (["srt", "b_double", "--chassis", "link=beam"], 2, "chassis kind beam needs"),
        (["steady", "tractor_semitrailer_4x2", "--ay", "0.6"], 1, "no stable equilibrium"),
        (["steady-compare", "flatbed", "--unit", "dolly"], 2, "unknown unit 'dolly'"),
        (["steady", "flatbed"], 2, "give --ay, or --radius and --speed"),
        (["steady", "flatbed", "--radius", "0", "--speed", "10"], 2, "a radius other than 0"),
    ],
)
def test_bad_input_gives_one_clear_message(args, code, words):
    result = runner.invoke(app, args)
    assert result.exit_code == code, result.output
    assert words in result.output
    assert "Traceback" not in result.output


def test_a_damaged_vehicle_file_names_the_file_and_key(shipped_copy):
    part = shipped_copy / "modules" / "trailer_axle.yaml"
    part.write_text(
        part.read_text().replace("roll_centre_height: 0.70", "roll_centre_height: -0.70")
    )
    result = runner.invoke(app, ["srt", str(shipped_copy / "flatbed.yaml")])
    assert result.exit_code == 2
    assert "trailer_axle.yaml: suspension.roll_centre_height" in result.output
