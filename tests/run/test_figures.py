"""The figure set of each validation manoeuvre (docs/validation.md), the generic fallback, and the
measured overlay (solid) on the simulation (dashed), both filtered alike."""

import math

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from typer.testing import CliRunner

from truckdyn.analysis.figures import build_figures, figures, manoeuvre_kind
from truckdyn.cli import app
from truckdyn.describe.manoeuvre import find_manoeuvre, load_manoeuvre
from truckdyn.describe.vehicle import shipped_vehicle
from truckdyn.io.result import Result, RunInfo
from truckdyn.run import prepare, simulate

ALWAYS = {"trajectory.png", "articulation.png", "chassis_deformation.png"}
SUSPENSION = [
    "tractor.steer.left.suspension",
    "tractor.steer.right.suspension",
    "tractor.drive.left.suspension",
    "tractor.drive.right.suspension",
]
CABIN = [
    f"tractor.cabin.{c}.suspension"
    for c in ("front_left", "front_right", "rear_left", "rear_right")
]
#: manoeuvre → (duration of the short run [s], {file: channels it must draw})
EXPECTED = {
    "acceleration_first_gear": (
        3.0,
        {
            "drive.png": [
                "tractor.chassis.cg.vx",
                "tractor.engine.speed",
                "tractor.gearbox.gear",
                "driver.clutch",
            ],
            "longitudinal.png": [
                "tractor.chassis.cg.ax",
                "tractor.cabin.front_centre.ax",
                "tractor.cabin.pitch_rate",
                "tractor.chassis.cg.roll_rate",
                "tractor.cabin.roll_rate",
            ],
            "suspension.png": SUSPENSION,
            "cabin_suspension.png": CABIN,
        },
    ),
    "obstacle_right": (
        4.5,
        {  # the bump is at x = 30 m: the front axle reaches it at 3.6 s
            "suspension.png": SUSPENSION,
            "cabin_suspension.png": CABIN,
            "vertical.png": [
                "tractor.chassis.cg.az",
                "tractor.cabin.front_centre.az",
                "tractor.chassis.cg.roll",
                "tractor.chassis.cg.pitch",
                "tractor.cabin.roll_rate",
                "tractor.cabin.pitch_rate",
                "tractor.cabin.yaw_rate",
            ],
        },
    ),
    "double_lane_change_60kmh": (
        3.0,
        {
            "lateral.png": [
                "driver.steering_wheel_angle",
                "tractor.chassis.cg.ay",
                "tractor.cabin.front_centre.ay",
                "trailer.chassis.cg.ay",
                "tractor.chassis.cg.yaw_rate",
                "trailer.chassis.cg.yaw_rate",
                "tractor.chassis.cg.roll_rate",
                "tractor.cabin.roll_rate",
            ],
            "suspension.png": SUSPENSION,
        },
    ),
    "emergency_braking_60kmh": (
        2.5,
        {
            "braking.png": [
                "tractor.chassis.cg.vx",
                "tractor.chassis.cg.ax",
                "tractor.cabin.front_centre.ax",
                "tractor.chassis.cg.pitch",
                "tractor.cabin.pitch_rate",
                "tractor.chassis.cg.az",
                "tractor.cabin.front_centre.az",
            ],
            "axle_loads.png": [
                "tractor.steer.left.fz+tractor.steer.right.fz",
                "trailer.axle3.left.fz+trailer.axle3.right.fz",
            ],
            "suspension.png": SUSPENSION,
            "cabin_suspension.png": CABIN,
        },
    ),
}
ALWAYS_CHANNELS = {
    "articulation.png": ["trailer.articulation"],
    "chassis_deformation.png": [
        "tractor.frame.twist",
        "trailer.frame.twist",
        "tractor.frame.deflection",
    ],
    "trajectory.png": ["tractor.chassis.cg", "trailer.chassis.cg"],
}


@pytest.fixture(scope="module")
def beam():
    return prepare(shipped_vehicle("tractor_semitrailer_4x2"), "beam")


def _short(name: str, duration: float):
    man = load_manoeuvre(find_manoeuvre(name))
    return man.model_copy(update={"duration": duration, "output_rate_hz": 50.0})


@pytest.fixture(scope="module")
def results(beam):
    return {name: simulate(beam, _short(name, d)) for name, (d, _) in EXPECTED.items()}


def _lines(fig) -> dict[str, list]:
    """gid → the lines drawn for it (a channel, 'a+b' for a sum, 'name:measured')."""
    out: dict[str, list] = {}
    for ax in fig.axes:
        for line in ax.get_lines():
            out.setdefault(line.get_gid(), []).append(line)
    return out


@pytest.mark.parametrize("name", list(EXPECTED))
def test_each_validation_manoeuvre_gets_its_figures(name, results, tmp_path):
    r = results[name]
    assert r.info.success
    files = set(EXPECTED[name][1]) | ALWAYS
    paths = figures(r, tmp_path, manoeuvre=name)
    assert {p.name for p in paths} == files
    assert all(p.stat().st_size > 10_000 for p in paths)
    assert not list(tmp_path.glob(".*"))  # atomic writes leave no temporary files
    figs = build_figures(r, manoeuvre=name)
    try:
        for file, channels in {**EXPECTED[name][1], **ALWAYS_CHANNELS}.items():
            drawn = _lines(figs[file])
            assert set(channels) <= set(drawn), (file, sorted(drawn))
            assert not any(g.endswith(":measured") for g in drawn)
    finally:
        for fig in figs.values():
            plt.close(fig)


def test_units_are_those_an_engineer_reads(results):
    r = results["double_lane_change_60kmh"]
    figs = build_figures(r, manoeuvre="double_lane_change_60kmh")
    try:
        lat = _lines(figs["lateral.png"])
        (swa,) = lat["driver.steering_wheel_angle"]
        assert swa.get_label() == "driver.steering_wheel_angle_deg"
        assert swa.axes.get_ylabel() == "[deg]"
        np.testing.assert_allclose(swa.get_ydata(), np.degrees(r["driver.steering_wheel_angle"]))
        assert np.abs(swa.get_ydata()).max() > 50.0  # deg: the first steer is under way
        (yaw,) = lat["tractor.chassis.cg.yaw_rate"]
        assert yaw.get_label().endswith("_deg_s") and yaw.axes.get_ylabel() == "[deg/s]"
        (ay,) = lat["tractor.chassis.cg.ay"]
        assert ay.get_label() == "tractor.chassis.cg.ay" and ay.axes.get_ylabel() == "[m/s²]"
        np.testing.assert_array_equal(ay.get_ydata(), r["tractor.chassis.cg.ay"])
        (fl,) = _lines(figs["suspension.png"])["tractor.steer.left.suspension"]
        assert fl.axes.get_ylabel() == "[mm]"
        np.testing.assert_allclose(fl.get_ydata(), 1e3 * r["tractor.steer.left.suspension"])
        assert figs["suspension.png"].axes[0].get_title(loc="left") == "front axle, left"
        (art,) = _lines(figs["articulation.png"])["trailer.articulation"]
        np.testing.assert_allclose(art.get_ydata(), np.degrees(r["trailer.articulation"]))
    finally:
        for fig in figs.values():
            plt.close(fig)
    loads = build_figures(results["emergency_braking_60kmh"], manoeuvre="emergency_braking_60kmh")
    try:
        rb = results["emergency_braking_60kmh"]
        (steer,) = _lines(loads["axle_loads.png"])["tractor.steer.left.fz+tractor.steer.right.fz"]
        assert steer.get_label() == "tractor.steer.left+right.fz_kn"
        np.testing.assert_allclose(
            steer.get_ydata(), 1e-3 * (rb["tractor.steer.left.fz"] + rb["tractor.steer.right.fz"])
        )
    finally:
        for fig in loads.values():
            plt.close(fig)


def test_the_set_is_found_from_the_manoeuvre_named_in_the_metadata(results):
    """Without ``manoeuvre=``, the name simulate stored (``info.names``) picks the set; a
    result that names none gets the generic set."""
    r = results["double_lane_change_60kmh"]
    assert r.info.names["manoeuvre"] == "double_lane_change_60kmh"
    channels = {n: r[n] for n in r.channels}
    tagged = Result(r.time, channels, r.units, RunInfo(names={"manoeuvre": "obstacle_right"}))
    figs = build_figures(tagged)
    try:
        assert "vertical.png" in figs and "lateral.png" not in figs
        assert figs["vertical.png"]._suptitle.get_text().startswith("obstacle_right:")
    finally:
        for fig in figs.values():
            plt.close(fig)
    figs = build_figures(Result(r.time, channels, r.units, RunInfo()))
    assert "longitudinal.png" in figs
    for fig in figs.values():
        plt.close(fig)


@pytest.mark.parametrize(
    ("name", "kind"),
    [
        ("acceleration_first_gear", "acceleration"),
        ("obstacle_right", "obstacle"),
        ("double_lane_change_60kmh", "lane_change"),
        ("iso3888_2", "lane_change"),
        ("emergency_braking_60kmh", "braking"),
        ("Emergency-Braking 80", "braking"),
        ("pulse_steer", "generic"),
        ("sae_j2179_single_lane_change", "generic"),
        (None, "generic"),
    ],
)
def test_manoeuvre_kinds(name, kind):
    assert manoeuvre_kind(name) == kind


def test_other_manoeuvres_get_the_generic_set_and_a_rigid_chassis_no_deformation(results):
    r = results["double_lane_change_60kmh"]
    rigid = Result(
        r.time,
        {n: r[n] for n in r.channels if ".frame." not in n},
        {n: u for n, u in r.units.items() if ".frame." not in n},
        r.info,
    )
    figs = build_figures(rigid, manoeuvre="pulse_steer")
    try:
        assert set(figs) == {
            "lateral.png",
            "longitudinal.png",
            "suspension.png",
            "articulation.png",
            "trajectory.png",
        }
        assert "tractor.chassis.cg.ay" in _lines(figs["lateral.png"])
        assert "tractor.chassis.cg.vx" in _lines(figs["longitudinal.png"])
    finally:
        for fig in figs.values():
            plt.close(fig)


MEASURED = [
    "tractor.chassis.cg.ay",
    "trailer.chassis.cg.ay",
    "tractor.steer.left.suspension",
    "tractor.chassis.cg.x",
    "tractor.chassis.cg.y",
]


def _resampled(r: Result, rate_hz: float) -> Result:
    t = np.arange(0.0, r.time[-1] + 1e-9, 1.0 / rate_hz)
    return Result(
        t, {n: np.interp(t, r.time, r[n]) for n in MEASURED}, {n: r.unit(n) for n in MEASURED}
    )


def test_a_measurement_is_drawn_solid_under_the_dashed_simulation(results, tmp_path):
    """A 'measurement' made from the result itself at 200 Hz: after the same 45 Hz
    zero-phase filter, the solid and dashed lines are the same."""
    r = results["double_lane_change_60kmh"]
    csv = _resampled(r, 200.0).write_csv(tmp_path / "measured.csv")
    figs = build_figures(r, csv, manoeuvre="double_lane_change_60kmh")
    try:
        assert "45 Hz" in figs["lateral.png"]._suptitle.get_text()
        lat = _lines(figs["lateral.png"])
        for name in ("tractor.chassis.cg.ay", "trailer.chassis.cg.ay"):
            (meas,), (sim,) = lat[f"{name}:measured"], lat[name]
            assert meas.get_linestyle() == "-" and sim.get_linestyle() == "--"
            assert meas.get_label() == f"{name} (measured)"
            assert meas.get_xdata().size == 601  # the measured time base, 0..3 s at 200 Hz
            np.testing.assert_allclose(sim.get_ydata(), meas.get_ydata(), atol=1e-12)
        (unmeasured,) = lat["tractor.chassis.cg.yaw_rate"]
        assert unmeasured.get_linestyle() == "--"
        assert "tractor.chassis.cg.yaw_rate:measured" not in lat
        (fl,) = _lines(figs["suspension.png"])["tractor.steer.left.suspension:measured"]
        assert fl.axes.get_ylabel() == "normalised [1]"
        assert np.ptp(fl.get_ydata()) == pytest.approx(1.0, abs=0.05)  # normalised, filtered
        assert "trailer.chassis.cg:measured" not in _lines(figs["trajectory.png"])
        assert "tractor.chassis.cg:measured" in _lines(figs["trajectory.png"])
    finally:
        for fig in figs.values():
            plt.close(fig)


def test_a_measurement_sampled_too_slowly_for_the_filter_is_drawn_unfiltered(results, tmp_path):
    r = results["double_lane_change_60kmh"]
    csv = r.write_csv(tmp_path / "measured.csv", ["tractor.chassis.cg.ay"])  # 50 Hz
    figs = build_figures(r, csv, manoeuvre="double_lane_change_60kmh")
    try:
        assert "unfiltered" in figs["lateral.png"]._suptitle.get_text()
        (meas,) = _lines(figs["lateral.png"])["tractor.chassis.cg.ay:measured"]
        np.testing.assert_array_equal(meas.get_ydata(), r["tractor.chassis.cg.ay"])
    finally:
        for fig in figs.values():
            plt.close(fig)


def test_a_measurement_column_the_result_lacks_is_an_error(results, tmp_path):
    from truckdyn.analysis.compare import ComparisonError

    csv = tmp_path / "measured.csv"
    csv.write_text("time,tractor.chassis.cg.ayy\n0,0\n0.1,0\n")
    with pytest.raises(ComparisonError, match=r"tractor\.chassis\.cg\.ayy.*tractor\.chassis"):
        build_figures(results["double_lane_change_60kmh"], csv)


def test_truckdyn_run_plots_with_a_measurement(results, tmp_path):
    text = find_manoeuvre("double_lane_change_60kmh").read_text(encoding="utf-8")
    text = text.replace("duration: 10.0", "duration: 3.0").replace(
        "output_rate_hz: 1000.0", "output_rate_hz: 50.0"
    )
    man = tmp_path / "double_lane_change_60kmh.yaml"
    man.write_text(text)
    csv = _resampled(results["double_lane_change_60kmh"], 200.0).write_csv(tmp_path / "m.csv")
    out = tmp_path / "out.parquet"
    args = ["run", "tractor_semitrailer_4x2", str(man), "-o", str(out), "--chassis", "rigid"]
    res = CliRunner().invoke(app, [*args, "--measured", str(csv)])
    assert res.exit_code == 2 and "--plot" in res.output
    res = CliRunner().invoke(app, [*args, "--plot", str(tmp_path / "figs"), "--measured", str(csv)])
    assert res.exit_code == 0, res.output
    written = {p.name for p in (tmp_path / "figs").iterdir()}
    assert written == {"lateral.png", "suspension.png", "articulation.png", "trajectory.png"}
    assert math.isclose(Result.read_parquet(out)["time"][-1], 3.0)
