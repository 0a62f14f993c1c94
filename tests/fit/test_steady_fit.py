"""Steady roll data: the reading, its bad files, and a synthetic-truth fit of a trailer's
GJ and payload CG height from roll at its two ends against lateral acceleration."""

from __future__ import annotations

import numpy as np
import pytest

from truckdyn.describe.vehicle import load_vehicle
from truckdyn.fit.identify import FitError, Parameter
from truckdyn.fit.steady import SteadyRoll, fit_steady, read_steady_roll, steady_roll

SENSORS = [("trailer", 1.6), ("trailer", 12.0)]
TRUTH = {"units[trailer].chassis.GJ": 6.0e5, "units[trailer].payload[cargo].cg[2]": 2.64}
NOISE = np.radians(0.01)  # rad


def test_reads_a_steady_roll_file(tmp_path):
    f = tmp_path / "roll.csv"
    f.write_text("ay [m/s^2],trailer@1.6 [rad],trailer@12.0\n1.0,0.02,0.01\n2.0,0.04,0.02\n")
    d = read_steady_roll(f)
    np.testing.assert_array_equal(d.ay, [1.0, 2.0])
    np.testing.assert_array_equal(d.roll[("trailer", 12.0)], [0.01, 0.02])


@pytest.mark.parametrize(
    ("text", "says"),
    [
        ("a_y,trailer@1.6\n1,0.1\n", "first column must be 'ay'"),
        ("ay,trailer\n1,0.1\n", "expected UNIT@X"),
        ("ay,trailer@1.6 [deg]\n1,0.1\n", "must be in rad"),
        ("ay,trailer@1.6\n1,nan\n", "column trailer@1.6: not finite"),
        ("ay,trailer@1.6\n1,0.1,3\n", "expected 2 values"),
    ],
)
def test_a_bad_steady_roll_file_names_file_and_column(tmp_path, text, says):
    f = tmp_path / "roll.csv"
    f.write_text(text)
    with pytest.raises(FitError, match=r"roll\.csv") as err:
        read_steady_roll(f)
    assert says in str(err.value)


@pytest.mark.slow
def test_recovers_trailer_gj_and_payload_height_from_steady_roll():
    ay = np.array([0.4, 0.8, 1.2, 1.6, 2.0])  # the hidden vehicle rolls over at 2.5
    truth = steady_roll(load_vehicle("tractor_semitrailer_4x2", TRUTH), ay, SENSORS)
    noisy = truth + np.random.default_rng(3).normal(0.0, NOISE, truth.shape)
    data = SteadyRoll(None, ay, dict(zip(SENSORS, noisy, strict=True)))
    params = [
        Parameter("units[trailer].chassis.GJ", 2.0e5, 3.0e6),
        Parameter("units[trailer].payload[cargo].cg[2]", 1.9, 3.0),
    ]
    out = fit_steady("tractor_semitrailer_4x2", data, params, NOISE)
    print("\n" + out.table())
    for k, p in enumerate(params):
        truth_value, value, se = TRUTH[p.path], out.value[k], out.std_error[k]
        assert abs(value - truth_value) <= 2.0 * se, p.path
        assert abs(value - truth_value) <= 0.05 * truth_value, p.path
    assert out.unidentifiable == []
    # as close to the readings as the hidden vehicle is (within what the robust loss moves)
    assert out.misfit <= 1.02 * np.sqrt(np.mean(((truth - noisy) / NOISE) ** 2))


def test_the_command_refuses_a_bad_steady_roll_file(tmp_path):
    from typer.testing import CliRunner

    from truckdyn import cli

    f = tmp_path / "roll.csv"
    f.write_text("ay,trailer@1.6 [deg]\n1,0.1\n")
    args = ["fit-steady", "tractor_semitrailer_4x2", "--measured", str(f), "--noise-rms", "2e-4"]
    args += ["--param", "units[trailer].chassis.GJ=3e5..2e6", "-o", str(tmp_path / "v.yaml")]
    res = CliRunner().invoke(cli.app, args)
    assert res.exit_code == 2
    assert "roll.csv" in res.output and "trailer@1.6" in res.output
