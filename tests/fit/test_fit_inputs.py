"""``truckdyn fit`` with bad input: each error names the file and the column (exit 2), and
the report's parts that need no simulation."""

from __future__ import annotations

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
