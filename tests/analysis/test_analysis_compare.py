"""Simulated vs measured: the measurement CSV reader's errors, the error metrics on signals
with known differences, and the comparison figure."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from truckdyn.analysis.compare import (
    ComparisonError,
    compare,
    plot_comparison,
    read_measurement,
    time_shift,
)
from truckdyn.analysis.filters import zero_phase_lowpass
from truckdyn.io.result import Result, RunInfo

AY, ROLL, DZ = ("tractor.cabin.front_centre.ay", "tractor.cabin.roll_rate", "tractor.axle1.left.dz")
UNITS = {AY: "m/s^2", ROLL: "rad/s", DZ: "m"}
T_SIM = np.arange(0.0, 8.0 + 1e-9, 1e-3)  # simulation at 1 kHz
T_MEAS = np.arange(0.5, 7.5, 5e-3)  # measurement at 200 Hz, a shorter span


def signals(t: np.ndarray, delay: float = 0.0) -> dict[str, np.ndarray]:
    s = t - delay
    return {
        AY: 2.0 * np.exp(-(((s - 3.0) / 0.4) ** 2)) * np.sin(2 * np.pi * 0.8 * s),
        ROLL: 0.05 * np.sin(2 * np.pi * 1.3 * s) * np.exp(-0.2 * s),
        DZ: 0.02 * np.tanh(3.0 * (s - 4.0)),
    }


def write_csv(path, header: list[str], rows) -> None:
    path.write_text(",".join(header) + "\n" + "\n".join(",".join(map(str, r)) for r in rows) + "\n")


def measurement_file(tmp_path, data=None, t=T_MEAS, header=None, name="meas.csv"):
    data = signals(t) if data is None else data
    header = header or ["time", f"{AY} [m/s^2]", ROLL, f"{DZ} [m]"]
    rows = np.column_stack([t, *data.values()])
    path = tmp_path / name
    write_csv(path, header, [[repr(float(v)) for v in r] for r in rows])
    return path


def sim(values=None) -> Result:
    return Result(
        T_SIM, signals(T_SIM) if values is None else values, UNITS, RunInfo(status="success")
    )


def test_identical_signals_agree(tmp_path):
    c = compare(sim(), read_measurement(measurement_file(tmp_path), UNITS))
    assert c.time[0] == pytest.approx(0.5) and c.time.size == T_MEAS.size
    for name, k in c.metrics.items():
        assert k.rms_error < 1e-12 and k.correlation == pytest.approx(1.0)
        assert k.time_shift == pytest.approx(0.0, abs=1e-12)  # FFT correlation: round-off only
        assert k.relative_peak_error == pytest.approx(0.0, abs=1e-12)
        assert k.unit == UNITS[name]
    assert np.allclose(c.measured[AY], zero_phase_lowpass(c.time, signals(c.time)[AY]))


def test_known_gain_offset_and_delay_are_measured(tmp_path):
    meas = read_measurement(measurement_file(tmp_path))
    base = signals(T_SIM)
    values = {AY: signals(T_SIM, delay=0.0237)[AY], ROLL: base[ROLL] + 0.004, DZ: 1.1 * base[DZ]}
    c = compare(sim(values), meas)
    ay, roll, dz = c.metrics[AY], c.metrics[ROLL], c.metrics[DZ]
    assert dz.relative_peak_error == pytest.approx(0.1, abs=1e-12)  # linear filter
    assert dz.peak_error == pytest.approx(0.1 * dz.peak_measured, abs=1e-12)
    assert roll.rms_error == pytest.approx(0.004, rel=1e-6)  # DC passes the filter
    assert roll.max_abs_error == pytest.approx(0.004, rel=1e-6)
    assert roll.correlation == pytest.approx(1.0)
    assert ay.time_shift == pytest.approx(0.0237, abs=0.25 * 5e-3)  # sub-sample
    assert ay.correlation < 0.999
    # and the sign: a simulation ahead of the measurement has a negative shift
    assert time_shift(c.time, c.measured[AY], c.simulated[AY]) == pytest.approx(-ay.time_shift)


def test_normalised_displacements_hide_offset_and_gain(tmp_path):
    meas = read_measurement(measurement_file(tmp_path))
    base = signals(T_SIM)
    c = compare(
        sim({**base, DZ: 0.05 + 1.7 * base[DZ]}),
        meas,
        normalise=["*.dz"],
        reference_window=(0.5, 1.5),
    )
    assert c.normalised == (DZ,) and c.metrics[DZ].unit == "1"
    assert c.metrics[DZ].rms_error < 1e-9
    raw = compare(sim({**base, DZ: 0.05 + 1.7 * base[DZ]}), meas)
    assert raw.metrics[DZ].rms_error > 0.01


def test_unfiltered_and_channel_selection(tmp_path):
    meas = read_measurement(measurement_file(tmp_path))
    c = compare(sim(), meas, channels=[ROLL], cutoff_hz=None)
    assert list(c.metrics) == [ROLL] and c.cutoff_hz is None
    assert np.array_equal(c.measured[ROLL], meas.signals[ROLL])
    d = c.to_dict()
    assert d["channels"][ROLL]["unit"] == "rad/s" and d["samples"] == T_MEAS.size


def test_a_result_csv_reads_as_a_measurement(tmp_path):
    r = sim()
    meas = read_measurement(r.write_csv(tmp_path / "run.csv"), r.channels)
    assert meas.units == UNITS and np.array_equal(meas.signals[AY], r[AY])


@pytest.mark.parametrize(
    "header, message",
    [
        (["t", AY, ROLL, DZ], r"meas\.csv:1: the first column must be 'time' \(in s\), got 't'"),
        (["time [ms]", AY, ROLL, DZ], "must be 'time'"),
        (["time", AY, "Tractor.cabin.roll_rate", DZ], r"column 3: bad channel name"),
        (["time", AY, AY, DZ], r"column 3: 'tractor.cabin.front_centre.ay' repeats column 2"),
        (
            ["time", AY, "tractor.cabin.rol_rate", "tractor.axle9.left.dz"],
            r"meas\.csv:1: column\(s\) not among the result's channels: 'tractor.cabin.rol_rate' "
            r"\(did you mean tractor.cabin.roll_rate.*\); 'tractor.axle9.left.dz' \(did you mean "
            r"tractor.axle1.left.dz\)",
        ),
        (["time", AY, "semitrailer.kingpin.fx_long_name", DZ], r"\(no close match\)"),
    ],
)
def test_misnamed_columns_are_named_with_close_matches(tmp_path, header, message):
    path = measurement_file(tmp_path, header=header)
    with pytest.raises(ComparisonError, match=message):
        read_measurement(path, UNITS)


def test_bad_cells_rows_and_time_are_located(tmp_path):
    good = measurement_file(tmp_path).read_text().splitlines()

    def damaged(line: int, text: str) -> str:
        lines = list(good)
        lines[line - 1] = text
        path = tmp_path / f"bad{line}.csv"
        path.write_text("\n".join(lines) + "\n")
        return path

    with pytest.raises(
        ComparisonError,
        match=r"bad5\.csv:5: column tractor.cabin.roll_rate: "
        r"not a number: '0\.0x1'",
    ):
        read_measurement(damaged(5, "0.52,0.1,0.0x1,0.0"))
    with pytest.raises(
        ComparisonError,
        match=r"bad7\.csv:7: column tractor.axle1.left.dz: "
        r"not finite: 'nan'",
    ):
        read_measurement(damaged(7, "0.53,0.1,0.2,nan"))
    with pytest.raises(ComparisonError, match=r"bad9\.csv:9: expected 4 values, got 3"):
        read_measurement(damaged(9, "0.54,0.1,0.2"))
    with pytest.raises(
        ComparisonError,
        match=r"bad4\.csv:4: column tractor.cabin.front_centre"
        r".ay: not a number: ''",
    ):
        read_measurement(damaged(4, "0.515,,0.2,0.1"))
    with pytest.raises(
        ComparisonError,
        match=r"bad6\.csv:6: time must increase strictly: "
        r"0\.51 s follows 0\.515 s",
    ):
        read_measurement(damaged(6, "0.51,0.1,0.2,0.1"))
    empty = tmp_path / "empty.csv"
    empty.write_text("\n\n")
    with pytest.raises(ComparisonError, match=r"empty\.csv: empty file"):
        read_measurement(empty)
    with pytest.raises(ComparisonError, match=r"none\.csv: cannot read"):
        read_measurement(tmp_path / "none.csv")


def test_comparison_errors_name_the_file(tmp_path):
    meas = read_measurement(measurement_file(tmp_path))
    with pytest.raises(
        ComparisonError,
        match=r"meas\.csv: column\(s\) missing: "
        r"'tractor.cabin.roll_rat' \(did you mean",
    ):
        compare(sim(), meas, channels=["tractor.cabin.roll_rat"])
    wrong_unit = read_measurement(
        measurement_file(tmp_path, header=["time", f"{AY} [g]", ROLL, DZ], name="g.csv")
    )
    with pytest.raises(
        ComparisonError,
        match=r"g\.csv: column tractor.cabin.front_centre.ay "
        r"is in \[g\] but the result channel is in "
        r"\[m/s\^2\]",
    ):
        compare(sim(), wrong_unit)
    late = read_measurement(measurement_file(tmp_path, t=T_MEAS + 20.0, name="late.csv"))
    with pytest.raises(ComparisonError, match=r"late\.csv: only 0 measured samples"):
        compare(sim(), late)
    uneven_t = np.concatenate([T_MEAS[:100], T_MEAS[100:] + 0.002])
    uneven = read_measurement(measurement_file(tmp_path, t=uneven_t, name="uneven.csv"))
    with pytest.raises(ComparisonError, match=r"uneven\.csv: time is not uniformly sampled"):
        compare(sim(), uneven)
    slow = read_measurement(
        measurement_file(tmp_path, t=np.arange(0.5, 7.5, 0.02), name="slow.csv")
    )
    with pytest.raises(ComparisonError, match=r"slow\.csv: cutoff 45 Hz .* Nyquist"):
        compare(sim(), slow)
    assert compare(sim(), slow, cutoff_hz=10.0).metrics[AY].rms_error < 1e-12
    stopped = sim({**signals(T_SIM), AY: np.where(T_SIM > 6.0, np.nan, signals(T_SIM)[AY])})
    with pytest.raises(
        ComparisonError,
        match=r"channel tractor.cabin.front_centre.ay: the "
        r"simulated values are not finite",
    ):
        compare(stopped, meas)


def test_figures_stacked_and_corners(tmp_path):
    meas = read_measurement(measurement_file(tmp_path))
    c = compare(sim(), meas)
    fig = plot_comparison(c, title="double lane change", path=tmp_path / "cmp.png")
    axes = fig.get_axes()
    assert len(axes) == 3 and (tmp_path / "cmp.png").stat().st_size > 20_000
    measured, simulated = axes[0].get_lines()
    assert measured.get_linestyle() == "-" and simulated.get_linestyle() == "--"
    assert measured.get_label() == "measured" and simulated.get_label() == "simulated"
    grid = plot_comparison(c, corners=[AY, ROLL, DZ, AY])
    assert [a.get_subplotspec().get_geometry()[:2] for a in grid.get_axes()] == [(2, 2)] * 4
    with pytest.raises(ComparisonError, match="expected four"):
        plot_comparison(c, corners=[AY, ROLL])
    with pytest.raises(ComparisonError, match="was not compared"):
        plot_comparison(c, ["tractor.chassis.cg.ay"])


GOOD = f"time,{AY} [m/s^2],{ROLL}\n0.0,0.1,0.01\n0.005,0.2,0.02\n0.01,0.3,0.01\n0.015,0.2,0.0\n"


@settings(max_examples=200, deadline=None)
@given(
    st.lists(
        st.tuples(
            st.integers(0, len(GOOD) - 1),
            st.text(alphabet='0123456789.,-e+xnaif []"\n\t\ufeff', max_size=3),
        ),
        min_size=1,
        max_size=4,
    )
)
def test_damaged_measurement_files_raise_only_comparison_errors(tmp_path_factory, edits):
    text = GOOD
    for at, insert in edits:  # replace one character by a few others
        text = text[:at] + insert + text[at + 1 :]
    path = tmp_path_factory.mktemp("damaged") / "m.csv"
    path.write_text(text, encoding="utf-8")
    try:
        meas = read_measurement(path, UNITS)
    except ComparisonError as err:
        assert str(err).startswith(str(path))
    else:
        assert np.all(np.diff(meas.time) > 0) and set(meas.signals) <= set(UNITS)
        assert all(np.isfinite(v).all() for v in meas.signals.values())
