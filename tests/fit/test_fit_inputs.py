"""``truckdyn fit`` with bad input: each error names the file and the column (exit 2), and
the report's parts that need no simulation."""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from truckdyn import cli
from truckdyn.fit.identify import FitError, Parameter, _uncertainty

GJ = "units[trailer].chassis.GJ=3e5..2e6"
CH = "trailer.chassis.cg.roll_rate"


def _csv(path, rows, header=f"time [s],{CH} [rad/s]"):
    path.write_text(header + "\n" + "\n".join(rows) + "\n", encoding="utf-8")
    return path


def _good_rows(n=50):
    return [f"{0.004 * k:.3f},{0.01 * np.sin(k / 5):.6f}" for k in range(n)]


def _fit(tmp_path, meas, *extra):
    args = ["fit", "tractor_semitrailer_4x2", "double_lane_change_60kmh", "--measured"]
    args += [str(meas), "--param", GJ, "-o", str(tmp_path / "fitted.yaml"), *extra]
    return CliRunner().invoke(cli.app, args)


def test_a_missing_column_is_named_with_the_file(tmp_path):
    meas = _csv(tmp_path / "m.csv", _good_rows())
    res = _fit(tmp_path, meas, "--channel", "trailer.chassis.cg.roll")
    assert res.exit_code == 2
    assert "m.csv" in res.output and "trailer.chassis.cg.roll" in res.output
    assert "missing" in res.output


def test_a_misnamed_column_is_named_with_the_file(tmp_path):
    meas = _csv(tmp_path / "m.csv", _good_rows(), header="time,trailer.chassis.roll_rat")
    res = _fit(tmp_path, meas)
    assert res.exit_code == 2
    assert "m.csv" in res.output and "trailer.chassis.roll_rat" in res.output


def test_time_that_goes_back_is_refused(tmp_path):
    rows = _good_rows()
    rows[10], rows[11] = rows[11], rows[10]
    res = _fit(tmp_path, _csv(tmp_path / "m.csv", rows))
    assert res.exit_code == 2
    assert "m.csv:13" in res.output and "time must increase" in res.output


def test_a_nan_row_is_refused(tmp_path):
    rows = _good_rows()
    rows[20] = "0.080,nan"
    res = _fit(tmp_path, _csv(tmp_path / "m.csv", rows))
    assert res.exit_code == 2
    assert "m.csv:22" in res.output and CH in res.output and "not finite" in res.output


def test_a_column_in_degrees_without_a_unit_is_refused_by_its_size(tmp_path):
    """The lane change's trailer roll rate, written in deg/s under a header without a unit."""
    rows = [f"{0.01 * k:.2f},{9.5 * np.sin(k / 40):.6f}" for k in range(700)]
    res = _fit(tmp_path, _csv(tmp_path / "m.csv", rows, header=f"time,{CH}"))
    assert res.exit_code == 2
    assert "m.csv" in res.output and CH in res.output and "units that cannot be right" in res.output


def test_a_unit_unlike_the_channels_is_refused(tmp_path):
    meas = _csv(tmp_path / "m.csv", _good_rows(), header=f"time,{CH} [deg/s]")
    res = _fit(tmp_path, meas)
    assert res.exit_code == 2
    assert "m.csv" in res.output and CH in res.output and "deg/s" in res.output


@pytest.mark.parametrize(
    "text", ["units[trailer].chassis.GJ", "units[trailer].chassis.GJ=2..1", "GJ=a..b", "=1..2"]
)
def test_a_parameter_without_bounds_is_refused(text):
    with pytest.raises(ValueError, match=r"PATH|LOW|key path"):
        Parameter.parse(text)


def test_a_parameter_path_that_leads_nowhere_names_the_step(tmp_path):
    res = _fit(
        tmp_path, _csv(tmp_path / "m.csv", _good_rows()), "--param", "units[trailer].chassis.G=1..2"
    )
    assert res.exit_code == 2
    assert "units[trailer].chassis.G" in res.output


def test_parameters_parse_with_their_bounds():
    p = Parameter.parse("units[trailer].payload[0].cg[2]=-0.5..2.5e0")
    assert (p.path, p.low, p.high) == ("units[trailer].payload[0].cg[2]", -0.5, 2.5)
    assert issubclass(FitError, ValueError)


def test_uncertainty_of_a_linear_model_is_its_closed_form():
    """Residuals a x + b + 2 c x in noise units: a and c act only as a + 2c, so both are
    flagged; without c, (JᵀJ)⁻¹ exactly. At noise 1/10 the relative errors are ~1 %: seen;
    at noise 1 they are ~10 % or more: flagged (MAX_DIRECTION_STD)."""
    x = np.linspace(0.0, 1.0, 200)
    jac = 10.0 * np.column_stack([x, np.ones_like(x), 2.0 * x])
    std, corr, unseen = _uncertainty(jac)
    assert unseen == [0, 2]  # x and 2x: one direction only
    std, corr, unseen = _uncertainty(jac[:, :2])
    cov = np.linalg.inv(jac[:, :2].T @ jac[:, :2])
    np.testing.assert_allclose(std, np.sqrt(np.diag(cov)), rtol=1e-12)
    np.testing.assert_allclose(corr[0, 1], cov[0, 1] / np.sqrt(cov[0, 0] * cov[1, 1]))
    assert unseen == []
    assert _uncertainty(jac[:, :2] / 10.0)[2] == [0, 1]


@pytest.mark.slow  # 12 s: twenty-odd simulations
def test_the_command_fits_one_parameter_and_writes_its_report(tmp_path):
    """A noiseless record of a stiffer trailer frame through 4 s of the lane change; the
    fitted file loads with the value found, the JSON holds exactly the documented keys."""
    from truckdyn.describe.manoeuvre import find_manoeuvre
    from truckdyn.describe.vehicle import load_vehicle
    from truckdyn.run.simulation import simulate

    text = find_manoeuvre("double_lane_change_60kmh").read_text(encoding="utf-8")
    man = tmp_path / "dlc4.yaml"
    man.write_text(text.replace("duration: 10.0", "duration: 4.0"), encoding="utf-8")
    truth = simulate(
        load_vehicle("tractor_semitrailer_4x2", {"units[trailer].chassis.GJ": 7e5}), man
    )
    meas = tmp_path / "m.csv"
    truth.write_csv(meas, channels=[CH, "trailer.chassis.cg.ay"])
    args = ["fit", "tractor_semitrailer_4x2", str(man), "--measured", str(meas), "--param", GJ]
    args += ["-o", str(tmp_path / "fitted.yaml"), "--json", str(tmp_path / "fit.json")]
    args += ["--plot", str(tmp_path / "fit.png")]
    args += ["--weights", f"{CH}=4.4e-4,trailer.chassis.cg.ay=0.1"]
    res = CliRunner().invoke(cli.app, args)
    assert res.exit_code == 0, res.output
    report = json.loads((tmp_path / "fit.json").read_text())
    assert set(report) == {
        "parameters", "cost_initial", "cost_final", "simulations", "unidentifiable", "correlation"
    }  # fmt: skip
    (p,) = report["parameters"]
    assert set(p) == {"path", "initial", "value", "std_error"}
    assert p["initial"] == 1.0e6 and p["value"] == pytest.approx(7e5, rel=1e-3)
    assert report["cost_final"] < report["cost_initial"] and report["simulations"] > 2
    assert report["correlation"] == [[1.0]] and report["unidentifiable"] == []
    fitted = tmp_path / "fitted.yaml"
    assert "units[trailer].chassis.GJ" in fitted.read_text().splitlines()[3]
    assert (tmp_path / "fit.png").stat().st_size > 10_000
    again = load_vehicle(fitted)
    assert again.units[1].chassis.GJ == pytest.approx(p["value"])


def test_an_output_that_cannot_be_written_is_refused_before_the_fit(tmp_path):
    res = _fit(tmp_path, _csv(tmp_path / "m.csv", _good_rows()), "--json", str(tmp_path))
    assert res.exit_code == 2 and "is a folder" in res.output


def test_the_filtered_noise_matches_filtering_white_noise():
    """rms of 200 000 samples of unit white noise at 250 Hz through the 45 Hz filter: the
    closed form to 1 % (the estimate scatters by about 0.3 %)."""
    from truckdyn.analysis.filters import zero_phase_lowpass
    from truckdyn.fit.identify import _filtered_noise

    t = np.arange(200_000) / 250.0
    x = zero_phase_lowpass(t, np.random.default_rng(1).normal(size=t.size), 45.0)
    assert np.sqrt(np.mean(x**2)) == pytest.approx(_filtered_noise(t, 45.0), rel=0.01)
