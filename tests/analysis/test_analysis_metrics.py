"""Performance measures on synthetic signals with known answers (closed forms)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from truckdyn.analysis import metrics as m

G = m.G


def test_peaks():
    t = np.linspace(0.0, 1.0, 1001)
    p = m.peaks(t, 2.0 * np.sin(2 * np.pi * t) - 0.5)
    assert (p.max, p.t_max, p.min, p.t_min) == pytest.approx((1.5, 0.25, -2.5, 0.75))
    assert p.abs_max == pytest.approx(2.5) and p.t_abs_max == pytest.approx(0.75)
    stopped = m.peaks([0.0, 1.0, 2.0, 3.0], [1.0, -2.0, np.inf, np.nan])  # a diverged run
    assert (stopped.max, stopped.min, stopped.t_abs_max) == (1.0, -2.0, 1.0)
    with pytest.raises(m.MetricError, match="no finite"):
        m.peaks(t[:2], [np.nan, np.nan])


def test_load_transfer_ratio_of_an_axle_and_of_a_unit():
    assert m.load_transfer_ratio(np.array([30e3, 0.0]), np.array([50e3, 40e3])) == pytest.approx(
        [0.25, 1.0]
    )
    axles_left = [np.array([20e3]), np.array([10e3])]
    axles_right = [np.array([40e3]), np.array([50e3])]
    assert m.load_transfer_ratio(axles_left, axles_right) == pytest.approx([0.5])
    assert np.isnan(m.load_transfer_ratio(np.array([0.0]), np.array([0.0]))[0])


def test_rigid_vehicle_rolls_over_at_half_track_over_cg_height():
    """Quasi-static rigid vehicle in a ramp turn: F_R,L = m g / 2 ± m a_y h / T, so |LTR|
    reaches 1 at a_y / g = T / (2 h) (docs/standards.md closed form)."""
    mass, track, h = 30e3, 1.8, 1.5
    ay = np.linspace(0.0, 0.8, 4001) * G
    right = mass * G / 2 + mass * ay * h / track
    left = np.maximum(mass * G / 2 - mass * ay * h / track, 0.0)
    ltr = m.load_transfer_ratio(left, right)
    assert m.static_rollover_threshold_from_ramp(ay, ltr) == pytest.approx(
        track / (2 * h), rel=1e-6
    )
    assert math.isnan(m.static_rollover_threshold_from_ramp(ay[:10], ltr[:10]))


def test_wheel_lift_off_time_is_interpolated():
    t = np.arange(0.0, 5.0, 0.3)
    fz = {
        "tractor.axle1.left": 10e3 - 5e3 * t,  # reaches 0 at t = 2 s
        "semitrailer.axle3.left": 10e3 - 4e3 * t,  # at 2.5 s
        "tractor.axle1.right": 10e3 + 5e3 * t,
    }
    lift = m.wheel_lift_off(t, fz)
    assert lift.wheel == "tractor.axle1.left" and lift.time == pytest.approx(2.0)
    assert lift.times == pytest.approx({"tractor.axle1.left": 2.0, "semitrailer.axle3.left": 2.5})
    assert m.wheel_lift_off(t, {"w.r": 10e3 + t}) is None
    assert m.wheel_lift_off(t, {"w.r": 500.0 - t}, threshold=1000.0).time == 0.0


def test_roll_coupled_group_acceleration_is_mass_height_weighted():
    a1, a2 = np.array([1.0, 2.0]), np.array([3.0, 6.0])
    group = m.roll_coupled_group_acceleration([a1, a2], masses=[10e3, 30e3], cg_heights=[2.0, 1.0])
    assert group == pytest.approx((20e3 * a1 + 30e3 * a2) / 50e3)
    with pytest.raises(m.MetricError, match="one mass and CG height each"):
        m.roll_coupled_group_acceleration([a1, a2], [1.0], [1.0, 2.0])


def test_rearward_amplification_and_its_validity():
    """Single lane change: steer axle one sine period, 0.4 Hz; the rear unit 1.8× as large
    and later (an integer number of samples, so the sampled peaks scale exactly)."""
    dt = 0.01
    t = np.arange(0.0, 6.0, dt)
    steer = np.where(t < 2.5, np.sin(2 * np.pi * 0.4 * t), 0.0)
    rear = 1.8 * np.roll(steer, 40)
    ra = m.rearward_amplification(t, 0.16 * G * rear, 0.16 * G * steer)
    assert ra.value == pytest.approx(1.8, rel=1e-12) and ra.valid
    assert ra.time_rear - ra.time_steer == pytest.approx(0.4)
    weak = m.rearward_amplification(t, 0.1 * G * rear, 0.1 * G * steer)
    assert not weak.valid and "below 0.15 g" in weak.reason
    assert m.rearward_amplification(t, 0.1 * G * rear, 0.1 * G * steer, checked="rear").valid


def lane_change_path(t: np.ndarray, a: float = 0.15 * G, f: float = 0.4) -> np.ndarray:
    """Lateral position under one period of a(t) = a sin(2π f t), then straight on:
    y = a t / (2π f) − a sin(2π f t) / (2π f)², ending at a / (2π f²) (docs/standards.md)."""
    w = 2 * np.pi * f
    tt = np.minimum(t, 1.0 / f)
    return a * tt / w - a * np.sin(w * tt) / w**2


def test_hsto_is_the_overshoot_beyond_the_final_offset():
    t = np.arange(0.0, 8.0, 0.005)
    y_steer = lane_change_path(t)
    final = 0.15 * G / (2 * np.pi * 0.4**2)
    assert y_steer[-1] == pytest.approx(final) and final == pytest.approx(1.4637, abs=1e-4)
    bump = np.where((t > 3.0) & (t < 5.0), 0.37 * np.sin(np.pi * (t - 3.0) / 2.0), 0.0)
    y_last = lane_change_path(t - 0.8) + bump  # lags the steer axle, then overshoots
    assert m.high_speed_transient_offtracking(y_steer, y_last) == pytest.approx(0.37, abs=1e-5)
    assert m.high_speed_transient_offtracking(-y_steer, -y_last) == pytest.approx(0.37, abs=1e-5)
    assert m.high_speed_transient_offtracking(y_steer, lane_change_path(t - 0.8)) == 0.0
    with pytest.raises(m.MetricError, match="no lane change"):
        m.high_speed_transient_offtracking(np.zeros(10), np.zeros(10))


def test_swept_width_of_a_straight_rectangle():
    x = np.linspace(0.0, 30.0, 301)
    left, right, mid = (
        np.column_stack([x + dx, np.full_like(x, y)])
        for dx, y in ((0.0, 1.25), (-4.0, -1.25), (-9.0, 0.3))
    )
    sp = m.swept_path_width([left, right, mid])
    assert sp.width == pytest.approx(2.5, abs=1e-12)
    parked = np.vstack([np.repeat(left[:1], 5, axis=0), left])  # starts from standstill
    assert m.swept_path_width([parked, right]).width == pytest.approx(2.5, abs=1e-12)
    with pytest.raises(m.MetricError, match="does not move"):
        m.swept_path_width([left[:1].repeat(3, axis=0), right])


def turn(radius, n: int = 1801, straight: float = 18.0) -> np.ndarray:
    """A 90° left turn about the origin: straight along +x at y = −r, the quarter arc, then
    straight along +y at x = r (the radius may vary along the arc)."""
    phi = np.linspace(0.0, np.pi / 2, n)
    r = radius(phi) if callable(radius) else np.full(phi.shape, float(radius))
    arc = np.column_stack([r * np.sin(phi), -r * np.cos(phi)])
    entry = np.column_stack([np.linspace(-straight, 0.0, 200)[:-1], np.full(199, -r[0])])
    leave = np.column_stack([np.full(199, r[-1]), np.linspace(0.0, straight, 200)[1:]])
    return np.vstack([entry, arc, leave])


def test_swept_width_of_concentric_turns_and_a_corner_cut():
    outer = turn(12.5)
    # (chords of 5 cm on the arcs: within their sagitta, ds² / (8 r) < 1e-4 m)
    assert m.swept_path_width([outer, turn(7.0)]).width == pytest.approx(5.5, abs=1e-4)
    assert m.swept_path_width([turn(7.0), outer]).width == pytest.approx(5.5, abs=1e-4)
    b = 0.9  # the inner path cuts 0.9 m deeper mid-turn
    cut = turn(lambda phi: 7.0 - b * np.sin(2 * phi))
    sp = m.swept_path_width([outer, cut, turn(9.0)])
    assert sp.width == pytest.approx(5.5 + b, abs=1e-4)
    assert sp.at == pytest.approx((12.5 * math.sqrt(0.5), -12.5 * math.sqrt(0.5)), abs=0.05)
    assert sp.widths[0] == pytest.approx(5.5, abs=1e-9)
    # sampled 20 times more finely (a 1 kHz run), the same answer
    fine = m.swept_path_width([turn(12.5, n=36_001), cut, turn(9.0)])
    assert fine.width == pytest.approx(sp.width, abs=1e-4)


def damped(t, zeta, f=0.5, phase=0.4):
    wn = 2 * np.pi * f
    return np.exp(-zeta * wn * t) * np.sin(wn * math.sqrt(1 - zeta**2) * t + phase)


@pytest.mark.parametrize("zeta", [0.05, 0.15, 0.3])
def test_yaw_damping_of_a_damped_sinusoid_by_both_formulas(zeta):
    t = np.arange(0.0, 20.0, 0.02)
    r = m.yaw_damping(t, damped(t, zeta))
    assert r.zeta_half == pytest.approx(zeta, rel=0.01)
    assert r.zeta_full == pytest.approx(zeta, rel=0.01)
    assert np.all(np.sign(r.peak_values[:-1]) != np.sign(r.peak_values[1:]))
    # the trap docs/standards.md warns of: the full-cycle formula on half-cycle peaks gives ~ζ/2
    assert m.zeta_from_full_cycle_ratio(r.ratio_half) == pytest.approx(zeta / 2, rel=0.05)


def test_yaw_damping_with_noise_and_validity():
    t = np.arange(0.0, 20.0, 0.01)
    x = damped(t, 0.15) + np.random.default_rng(5).normal(scale=0.002, size=t.size)
    r = m.yaw_damping(t, x, ay=0.5 * np.sin(t))
    assert r.zeta_half == pytest.approx(0.15, rel=0.015)
    assert r.zeta_full == pytest.approx(0.15, rel=0.015)
    assert r.valid and "stays below 2" in r.reason
    assert not m.yaw_damping(t, damped(t, 0.15), ay=np.full(t.size, 2.5)).valid
    with pytest.raises(m.MetricError, match="3 or more successive peaks"):
        m.yaw_damping(t, damped(t, 0.8))


def test_pbs_levels():
    assert m.pbs_level("hsto", 0.7) == 2
    assert m.pbs_level("hsto", 1.3) is None
    assert m.pbs_level("lssp", 7.4) == 1
    assert m.pbs_level("tasp", 3.05) == 3


def tractor_semitrailer_turn(
    turn_deg: float, r1=12.5, l1=3.8, c=0.5, l2=7.5, track=2.5, steps=3000
):
    """Wheel paths of a kinematic (no tyre slip) tractor–semitrailer whose steer-axle centre
    drives a circle of radius r1 about the origin, starting straight: the outer (right)
    steer wheel and the inner (left) semitrailer wheel. Headings by RK4 over the turn angle:
    dψ1 = dF·n1 / l1 (rear axle rolls along its heading), dψ2 = dK·n2 / l2 (kingpin K at c
    ahead of the tractor's rear axle)."""

    def e(p):
        return np.array([math.cos(p), math.sin(p)])

    def n(p):
        return np.array([-math.sin(p), math.cos(p)])

    def rates(th, psi):
        d_front = r1 * e(th)
        d1 = d_front @ n(psi[0]) / l1
        d_kingpin = d_front - (l1 - c) * d1 * n(psi[0])
        return np.array([d1, d_kingpin @ n(psi[1]) / l2])

    h = math.radians(turn_deg) / steps
    psi, outer, inner = np.zeros(2), [], []
    for k in range(steps + 1):
        th = k * h
        front = r1 * np.array([math.sin(th), -math.cos(th)])
        axle = front - (l1 - c) * e(psi[0]) - l2 * e(psi[1])
        outer.append(front - track / 2 * n(psi[0]))
        inner.append(axle + track / 2 * n(psi[1]))
        k1 = rates(th, psi)
        k2 = rates(th + h / 2, psi + h / 2 * k1)
        k3 = rates(th + h / 2, psi + h / 2 * k2)
        k4 = rates(th + h, psi + h * k3)
        psi = psi + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    # steady state (docs/standards.md): rear axle on √(r1² − l1²), semitrailer axle on
    # √(r1² − l1² + c² − l2²); the outer steer wheel at (l1, −track/2) from the rear axle
    rear = math.sqrt(r1**2 - l1**2)
    steady = math.hypot(l1, rear + track / 2) - (math.sqrt(rear**2 + c**2 - l2**2) - track / 2)
    return np.array(outer), np.array(inner), steady


def test_swept_width_of_a_tractor_semitrailer_reaches_the_steady_closed_form():
    outer, inner, steady = tractor_semitrailer_turn(340.0)
    assert steady == pytest.approx(5.6827, abs=1e-4)
    assert m.swept_path_width([outer, inner]).width == pytest.approx(steady, rel=2e-3)
    # a 90° turn ends before the semitrailer settles: narrower than the steady sweep
    outer, inner, steady = tractor_semitrailer_turn(90.0, steps=1000)
    assert 0.7 * steady < m.swept_path_width([outer, inner]).width < 0.9 * steady
