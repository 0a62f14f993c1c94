"""Drivers against a kinematic single-track vehicle written here, a longitudinal point mass, the
analytic first-order filter and the standards' path geometry."""

import numpy as np
import pytest
from numba import njit

from truckdyn.constants import G
from truckdyn.describe.driver import PBSTurn90
from truckdyn.describe.manoeuvre import Stop, stop_limits
from truckdyn.driver import N_OUT, Driver, build_driver, driver_step, path_of, stop_reached
from truckdyn.driver import paths as dp

RATIO, L = 20.0, 4.0
DT = 1e-3


@njit
def bicycle(drv, state, ratio, wheelbase, speed, duration, dt):
    """Kinematic single-track vehicle: rear axle (xr, yr) moves along the heading at
    ``speed``, yaw rate = speed tan(δ) / L; the driver sees the front-axle centre. Rows:
    t, front x, front y, yaw, steering-wheel angle."""
    n = round(duration / dt)
    out = np.zeros(5)
    xr, yr, yaw = -wheelbase, 0.0, 0.0
    hist = np.zeros((n, 5))
    for i in range(n):
        xf, yf = xr + wheelbase * np.cos(yaw), yr + wheelbase * np.sin(yaw)
        driver_step(drv, state, i * dt, dt, xf, yf, yaw, speed, 0.0, out)
        hist[i] = i * dt, xf, yf, yaw, out[0]
        delta = out[0] / ratio
        xr += dt * speed * np.cos(yaw)
        yr += dt * speed * np.sin(yaw)
        yaw += dt * speed * np.tan(delta) / wheelbase
    return hist


def follower(path, **keys):
    return Driver.model_validate({"steering": {"kind": "path_follower", "path": path} | keys})


def test_follows_a_circle_of_100_m_at_60_kmh():
    d = follower({"kind": "circle", "radius": 100.0, "entry_length": 30.0, "laps": 1.5})
    h = bicycle(*build_driver(d, RATIO, L), RATIO, L, 60 / 3.6, 50.0, DT)
    settled = h[h[:, 0] > 30.0]
    error = np.hypot(settled[:, 1] - 30.0, settled[:, 2] - 100.0) - 100.0
    assert np.abs(error).max() < 0.05
    # kinematic steady turn of the front axle on R: sin δ = L / R
    assert settled[-1, 4] == pytest.approx(RATIO * np.arcsin(L / 100.0), rel=2e-3)


@pytest.mark.parametrize("direction", ["left", "right"])
def test_tracks_a_straight_offset_path(direction):
    side = 1.0 if direction == "left" else -1.0
    d = follower(
        {"kind": "polyline", "points": [[0.0, 0.0], [5000.0, 0.0]]}, lateral_offset=0.5 * side
    )
    h = bicycle(*build_driver(d, RATIO, L), RATIO, L, 25.0, 20.0, DT)
    assert np.abs(h[h[:, 0] > 10.0, 2] - 0.5 * side).max() < 0.01
    assert h[:, 2].max() * side < 0.55  # no big overshoot


def test_sae_j2179_path_has_the_sine_lateral_acceleration():
    p = Driver.model_validate(
        {"steering": {"kind": "path_follower", "path": {"kind": "sae_j2179"}}}
    ).steering.path
    xy = dp.sae_j2179_path(p)
    v, f, a = 88 / 3.6, 0.4, 0.15 * G
    assert xy[-1, 1] == pytest.approx(a / (2 * np.pi * f**2), rel=1e-9)  # STANDARDS: ≈ 1.46 m
    assert xy[-1, 1] == pytest.approx(1.463, abs=1e-3)
    t = (xy[:, 0] - 50.0) / v
    inside = (t > 0.05) & (t < 1 / f - 0.05)
    ay = np.gradient(np.gradient(xy[:, 1], t), t)
    assert ay[inside] == pytest.approx(a * np.sin(2 * np.pi * f * t[inside]), abs=2e-3 * a)


def test_follows_the_sae_j2179_path_closely():
    d = follower({"kind": "sae_j2179"}, preview_time=0.6)
    h = bicycle(*build_driver(d, RATIO, L), RATIO, L, 88 / 3.6, 8.0, DT)
    path = path_of(d, L)
    assert np.abs(h[:, 2] - np.interp(h[:, 1], path[:, 0], path[:, 1])).max() < 0.01


def outer_wheel_radius(h, centre, track):
    """Distance from ``centre`` of the outer (right) front wheel, half a track to the right
    of the axle centre, for a left turn."""
    wheel = h[:, 1:3] + 0.5 * track * np.column_stack([np.sin(h[:, 3]), -np.cos(h[:, 3])])
    return np.hypot(*(wheel - centre).T)


def test_pbs_turn_puts_the_outer_steer_wheel_on_12_5_m():
    track, v = 2.05, 5 / 3.6
    r = dp.pbs_turn_radius(12.5, L, track)
    # steady turning on the steer-axle path radius: the outer wheel runs on 12.5 m
    d = follower({"kind": "circle", "radius": r, "entry_length": 10.0, "laps": 1.0})
    h = bicycle(*build_driver(d, RATIO, L), RATIO, L, v, 40.0, DT)
    late = h[:, 0] > 30.0
    assert outer_wheel_radius(h[late], np.array([10.0, r]), track) == pytest.approx(12.5, abs=5e-3)
    # the 90° turn: the steer-axle centre stays on its path; its outer wheel starts the arc a
    # few cm outside 12.5 m while the steering winds up (no entry spiral), then settles
    d = follower({"kind": "pbs_turn_90"}, preview_min=3.0)
    h = bicycle(*build_driver(d, RATIO, L, steer_track=track), RATIO, L, v, 50.0, DT)
    path = path_of(d, L, track)
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(path, axis=0).T))])
    fine = np.column_stack([np.interp(np.arange(0, s[-1], 0.005), s, c) for c in path.T])
    gap = [np.hypot(*(fine - row[1:3]).T).min() for row in h[h[:, 0] < 48.0][::100]]
    assert max(gap) < 0.01
    centre = np.array([18.288, r])
    angle = np.arctan2(h[:, 1] - centre[0], centre[1] - h[:, 2])  # 0 at the arc's start
    on_arc = h[(angle > 0.0) & (angle < np.pi / 2) & (h[:, 1] > 18.0)]
    wheel = outer_wheel_radius(on_arc, centre, track)
    assert 12.5 - 5e-3 < wheel.min() and wheel.max() < 12.5 + 0.07
    assert path[-1] == pytest.approx([18.288 + r, r + 32.004], abs=0.01)
    with pytest.raises(ValueError, match="steer_track"):
        build_driver(d, RATIO, L)
    assert PBSTurn90(kind="pbs_turn_90").exit_length == pytest.approx(105 * 0.3048)


B = 2.55


@pytest.mark.parametrize(
    ("reference", "centre_b"),
    [("centre_lines", 3.5), ("right_edges", 3.5 + 0.05 * B), ("left_edges", 3.5 - 0.05 * B)],
)
def test_iso3888_1_lanes_and_the_offset_reference(reference, centre_b):
    d = follower({"kind": "iso3888_1", "x_start": 20.0, "offset_between": reference})
    a, b, c = dp.iso3888_1_lanes(d.steering.path)
    assert [n.x_end - n.x_start for n in (a, b, c)] == pytest.approx([15.0, 25.0, 15.0])
    assert (b.x_start - a.x_end, c.x_start - b.x_end) == pytest.approx((30.0, 25.0))
    widths = [n.y_left - n.y_right for n in (a, b, c)]
    assert widths == pytest.approx([1.1 * B + 0.25, 1.2 * B + 0.25, 1.3 * B + 0.25])
    assert (a.centre, b.centre) == pytest.approx((0.0, centre_b))
    assert c.y_right == pytest.approx(a.y_right)  # exit lined up on the right edges
    path = path_of(d, L)
    for lane in (a, b, c):
        inside = (path[:, 0] >= lane.x_start) & (path[:, 0] <= lane.x_end)
        assert path[inside, 1] == pytest.approx(lane.centre)


def test_iso3888_2_lanes_to_the_right():
    d = follower({"kind": "iso3888_2", "direction": "right"})
    a, b, c = dp.iso3888_2_lanes(d.steering.path)
    assert [n.x_start for n in (a, b, c)] == pytest.approx([50.0, 75.5, 99.0])
    assert b.y_left - b.y_right == pytest.approx(B + 1.0)
    assert a.y_right - b.y_left == pytest.approx(1.0)  # mirrored: B's left edge 1 m right of A
    assert (c.y_left - c.y_right, c.y_left) == pytest.approx((3.0, a.y_left))


@njit
def point_mass(drv, state, v0, duration, dt, grade_force):
    """Longitudinal 40 t truck: 40 kN at full throttle, 300 kN at full brake, rolling and
    aerodynamic resistance, a constant force ``grade_force`` after half the run."""
    m = 40000.0
    f_max = 40e3
    out = np.zeros(5)
    v = v0
    n = round(duration / dt)
    hist = np.zeros((n, 4))
    for i in range(n):
        driver_step(drv, state, i * dt, dt, 0.0, 0.0, 0.0, v, 0.0, out)
        hist[i] = i * dt, v, out[1], out[2]
        f = f_max * out[1] - 3e5 * out[2] * (v > 0.0) - 2.4e3 - 3.6 * v * v
        f -= grade_force * (i * dt > 0.5 * duration)
        v = max(v + dt * f / m, 0.0)
    return hist


def speed_driver(table):
    return Driver.model_validate({"pedals": {"kind": "speed_controller", "speed": table}})


def test_speed_controller_reaches_and_holds_the_set_speed():
    drv, state = build_driver(speed_driver([[0.0, 20.0]]), RATIO, L)
    h = point_mass(drv, state, 0.0, 240.0, 0.01, 4e3)  # a 1 % grade after 120 s
    t, v, throttle = h[:, 0], h[:, 1], h[:, 2]
    assert v.max() < 20.5  # full throttle for a long time, yet little overshoot: anti-windup
    assert np.abs(v[(t > 60) & (t < 120)] - 20.0).max() < 0.02
    assert np.abs(v[t > 200] - 20.0).max() < 0.02  # the integral found the new throttle
    assert throttle[t > 200].mean() == pytest.approx((2.4e3 + 3.6 * 400 + 4e3) / 40e3, rel=1e-2)


def test_speed_controller_throttle_is_scaled_to_the_engaged_gear():
    """Its kp is the top gear's: in a gear with a 15 times larger total ratio the same speed
    error asks for 1/15 of the throttle (the same tractive force); the integral, the brake
    and a vehicle without a drive-line (ratio 0) are not scaled (at the first call the
    integral is 0)."""
    throttle = {}
    for ratio in (0.0, 4.0, 60.0):
        drv, state = build_driver(speed_driver([[0.0, 20.0]]), RATIO, L, top_ratio=4.0)
        out = np.zeros(5)
        driver_step(drv, state, 0.0, DT, 0.0, 0.0, 0.0, 19.9, ratio, out)
        throttle[ratio] = out[1]
    assert throttle[4.0] == pytest.approx(0.1) and throttle[0.0] == throttle[4.0]
    assert throttle[60.0] == pytest.approx(throttle[4.0] / 15.0, rel=1e-12)
    drv, state = build_driver(speed_driver([[0.0, 20.0]]), RATIO, L, top_ratio=4.0)
    driver_step(drv, state, 0.0, DT, 0.0, 0.0, 0.0, 25.0, 60.0, out)
    assert out[2] == pytest.approx(0.1 * 5.0)  # brake_gain · kp · 5 m/s


def test_speed_controller_brakes_when_too_fast():
    drv, state = build_driver(speed_driver([[0.0, 20.0], [5.0, 20.0], [6.0, 10.0]]), RATIO, L)
    h = point_mass(drv, state, 20.0, 40.0, 0.01, 0.0)
    t, v, throttle, brake = h.T
    assert brake[(t > 5.5) & (t < 7)].max() > 0.0
    assert throttle[brake > 0].max() == 0.0
    assert np.abs(v[t > 30] - 10.0).max() < 0.05


def open_loop(**keys):
    return Driver.model_validate(
        {
            "steering": {"kind": "table", "angle_deg": [[0.0, 0.0], [1.0, 90.0]]},
            "steering_cutoff_hz": 1e6,
            "pedals": {
                "kind": "tables",
                "throttle": [[1.0, 0.0], [3.0, 1.0]],
                "brake": [[0.0, 0.5], [2.0, 0.0]],
            },
            "gear": [[0.0, 1], [2.0, 2], [4.0, 0]],
            "clutch": [[0.0, 0.0], [1.0, 1.0]],
        }
        | keys
    )


@pytest.mark.parametrize(
    ("t", "expected"),
    [
        (0.0, [0.0, 0.0, 0.5, 1, 0.0]),
        (0.5, [np.pi / 4, 0.0, 0.375, 1, 0.5]),
        (1.999, [np.pi / 2, 0.4995, 0.00025, 1, 1.0]),
        (2.0, [np.pi / 2, 0.5, 0.0, 2, 1.0]),
        (10.0, [np.pi / 2, 1.0, 0.0, 0, 1.0]),
    ],
)
def test_open_loop_tables_interpolate_and_the_gear_steps(t, expected):
    drv, state = build_driver(open_loop(), RATIO, L)
    out = np.zeros(N_OUT)
    # a 1 MHz cut-off: the filter passes the angle through (to 1e-6 of a 1 ms ramp)
    for tt in np.arange(0.0, t + DT / 2, DT) if t else [0.0]:
        driver_step(drv, state, tt, DT, 0.0, 0.0, 0.0, 0.0, 0.0, out)
    assert out == pytest.approx(expected, abs=1e-5)


def test_automatic_gear_is_minus_one():
    drv, state = build_driver(open_loop(gear="auto"), RATIO, L)
    out = np.zeros(N_OUT)
    driver_step(drv, state, 0.0, DT, 0.0, 0.0, 0.0, 0.0, 0.0, out)
    assert out[3] == -1.0


def run_filter(times, angles_deg, cutoff, duration):
    d = Driver.model_validate(
        {
            "steering": {
                "kind": "table",
                "angle_deg": np.column_stack([times, angles_deg]).tolist(),
            },
            "steering_cutoff_hz": cutoff,
        }
    )
    drv, state = build_driver(d, RATIO, L)
    out = np.zeros(N_OUT)
    t = np.arange(0.0, duration, DT)
    y = np.empty_like(t)
    for i, ti in enumerate(t):
        driver_step(drv, state, ti, DT, 0.0, 0.0, 0.0, 0.0, 0.0, out)
        y[i] = out[0]
    return t, y


def test_steering_low_pass_is_3_db_down_at_20_hz():
    times = np.arange(0.0, 1.0, DT)
    t, y = run_filter(times, 10.0 * np.sin(2 * np.pi * 20.0 * times), 20.0, 1.0)
    late = t > 0.5
    basis = np.column_stack([np.sin(2 * np.pi * 20 * t), np.cos(2 * np.pi * 20 * t)])[late]
    s, c = np.linalg.lstsq(basis, y[late], rcond=None)[0]
    gain = np.hypot(s, c) / np.radians(10.0)
    assert gain == pytest.approx(1 / np.sqrt(2), rel=2e-3)  # analytic first order: -3 dB
    assert np.degrees(np.arctan2(c, s)) == pytest.approx(-45.0, abs=0.3)


def test_steering_low_pass_follows_the_analytic_ramp_response():
    # input: ramp 0 → 1 rad over [0.1, 0.15] s; response of 1/(1 + s/ω) in closed form
    t, y = run_filter([0.0, 0.1, 0.15], [0.0, 0.0, np.degrees(1.0)], 20.0, 0.4)
    w = 2 * np.pi * 20.0

    def ramp(t0):  # response to a unit-slope ramp starting at t0
        s = np.clip(t - t0, 0.0, None)
        return s - (1.0 - np.exp(-w * s)) / w

    assert y == pytest.approx((ramp(0.1) - ramp(0.15)) / 0.05, abs=1e-12)


def test_same_inputs_give_the_same_outputs():
    d = follower({"kind": "iso3888_2"})
    runs = [bicycle(*build_driver(d, RATIO, L), RATIO, L, 16.0, 8.0, DT) for _ in range(2)]
    assert np.array_equal(*runs)


def test_stop_conditions():
    limits = stop_limits(Stop(min_time=1.0, speed_below=0.1, x_above=80.0))
    assert not stop_reached(limits, 0.5, 0.0, 0.0)  # before min_time
    assert stop_reached(limits, 1.5, 0.0, 0.05)
    assert not stop_reached(limits, 1.5, 79.0, 5.0)
    assert stop_reached(limits, 1.5, 81.0, 5.0)
    assert not stop_reached(stop_limits(None), 1e9, 1e9, 1e9)
