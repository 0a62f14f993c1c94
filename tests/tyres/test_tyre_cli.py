"""``truckdyn tyre check | curves | eval`` through Typer's runner (the sub-app alone)."""

from __future__ import annotations

import numpy as np
import typer
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from truckdyn.tyres import TyreFileError, load_tyre, shipped_tyre_path, steady_state
from truckdyn.tyres.cli import tyre_app

app = typer.Typer()
app.add_typer(tyre_app, name="tyre")
runner = CliRunner()


def test_check_summarises_a_shipped_file():
    r = runner.invoke(app, ["tyre", "check", str(shipped_tyre_path("335_65R22_5_G275MSA_60psi"))])
    assert r.exit_code == 0, r.output
    assert "MF 5.2 / PAC2002 (FITTYP 5" in r.output
    assert "friction ellipse" in r.output
    assert "given again" in r.output and "file OK" in r.output


def test_check_reports_a_bad_file_with_line_and_key(tmp_path):
    bad = tmp_path / "bad.tir"
    text = shipped_tyre_path("CityBus_Pac02Tire").read_text()
    bad.write_text(text.replace("FNOMIN                     = 35000", "FNOMIN = 3x5"))
    r = runner.invoke(app, ["tyre", "check", str(bad)])
    assert r.exit_code == 2
    assert f"{bad}:" in r.output and "[VERTICAL] FNOMIN" in r.output and "3x5" in r.output


def test_curves_writes_a_plot(tmp_path):
    out = tmp_path / "curves.png"
    r = runner.invoke(
        app, ["tyre", "curves", "CityBus_Pac02Tire", "--fz", "20000,40000", "--plot", str(out)]
    )
    assert r.exit_code == 0, r.output
    assert out.stat().st_size > 20000
    assert "20.00" in r.output and "40.00" in r.output
    r = runner.invoke(
        app, ["tyre", "curves", "CityBus_Pac02Tire", "--fz", "20000", "--fz", "30000,40000"]
    )
    assert r.exit_code == 0, r.output
    assert all(f"{v:.2f}" in r.output for v in (20.0, 30.0, 40.0))
    r = runner.invoke(app, ["tyre", "curves", "CityBus_Pac02Tire", "--fz", "-3"])
    assert r.exit_code == 2 and "--fz" in r.output


def test_eval_csv_round_trip(tmp_path):
    rng = np.random.default_rng(2)
    n = 50
    cols = {
        "fz": rng.uniform(1e4, 6e4, n),
        "kappa": rng.uniform(-0.5, 0.5, n),
        "alpha": rng.uniform(-0.3, 0.3, n),
        "gamma": rng.uniform(-0.05, 0.05, n),
        "vx": rng.uniform(1, 30, n),
    }
    src = tmp_path / "in.csv"
    src.write_text(
        "fz,kappa,alpha,gamma,vx\n"
        + "\n".join(",".join(repr(float(cols[c][i])) for c in cols) for i in range(n))
        + "\n"
    )
    dst = tmp_path / "out.csv"
    for extra, limits in (([], True), (["--no-limits"], False)):
        r = runner.invoke(
            app,
            [
                "tyre",
                "eval",
                "335_65R22_5_G275MSA_95psi",
                "--input",
                str(src),
                "--output",
                str(dst),
                *extra,
            ],
        )
        assert r.exit_code == 0, r.output
        d = np.genfromtxt(dst, delimiter=",", names=True)
        assert d.dtype.names == (
            "fz",
            "kappa",
            "alpha",
            "gamma",
            "vx",
            "fx",
            "fy",
            "fz_used",
            "mx",
            "my",
            "mz",
        )
        tyre = load_tyre("335_65R22_5_G275MSA_95psi")
        ref = steady_state(
            tyre, cols["fz"], cols["kappa"], cols["alpha"], cols["gamma"], cols["vx"], limits=limits
        )
        for c in ("fx", "fy", "mz", "mx", "my", "fz_used"):
            np.testing.assert_array_equal(d[c], ref[c])
        np.testing.assert_array_equal(d["kappa"], cols["kappa"])  # inputs echoed unclipped
        clipped = d["fz_used"] < d["fz"]  # FZMAX = 42.2 kN
        assert np.any(clipped) if limits else not np.any(clipped)


def test_eval_with_pressure_and_bad_input(tmp_path):
    mf61 = tmp_path / "in.csv"
    mf61.write_text(
        "fz,kappa,alpha,gamma,vx,pressure\n4000,0.0,0.05,0,10,200000\n4000,0.0,0.05,0,10,300000\n"
    )
    dst = tmp_path / "out.csv"
    r = runner.invoke(
        app, ["tyre", "eval", "CityBus_Pac02Tire", "--input", str(mf61), "--output", str(dst)]
    )
    assert r.exit_code == 0, r.output
    assert "pressure" in dst.read_text().splitlines()[0]
    bad = tmp_path / "bad.csv"
    bad.write_text("fz,kappa,alpha,vx\n1,2,3,4\n")
    r = runner.invoke(
        app, ["tyre", "eval", "CityBus_Pac02Tire", "--input", str(bad), "--output", str(dst)]
    )
    assert r.exit_code == 2 and f"{bad}:1: missing column(s) gamma" in r.output
    bad.write_text("fz,kappa,alpha,gamma,vx\n1,2,3,4,5\n1,2,x,4,5\n")
    r = runner.invoke(
        app, ["tyre", "eval", "CityBus_Pac02Tire", "--input", str(bad), "--output", str(dst)]
    )
    assert r.exit_code == 2 and f"{bad}:3: column alpha: not a number" in r.output


@settings(max_examples=150, deadline=None)
@given(st.lists(st.text(alphabet='0123456789.,-e+xnaif \t"', max_size=30), min_size=0, max_size=5))
def test_random_csv_raises_only_tyre_file_errors(tmp_path_factory, rows):
    from truckdyn.tyres.cli import read_points

    path = tmp_path_factory.mktemp("csv") / "in.csv"
    path.write_text("fz,kappa,alpha,gamma,vx\n" + "\n".join(rows) + "\n")
    try:
        pts = read_points(path)
    except TyreFileError as err:
        assert str(err).startswith(f"{path}:")
    else:
        assert set(pts) == {"fz", "kappa", "alpha", "gamma", "vx"}
        assert all(np.all(np.isfinite(v)) for v in pts.values())
