"""Relaxation, standstill and lift-off: closed forms and a braked truck on a slope."""

from __future__ import annotations

import math

import numpy as np
import pytest

from truckdyn.tyres import TyreSet, load_tyre, steady_state
from truckdyn.tyres.model import FialaTyre, radii, vertical_force

MF = load_tyre("CityBus_Pac02Tire")
FZ = MF["FNOMIN"]
N_OUT = 12


def _one(tyre=MF, **kw):
    ts = TyreSet([tyre], combined="pacejka", **kw)
    return ts, ts.new_state(), np.empty((1, N_OUT))


def _arr(x):
    return np.array([float(x)])


def test_relaxation_is_first_order_with_length_sigma():
    """At constant speed V and a step in slip, κ' = κ (1 − exp(−V t/σκ)) exactly."""
    ts, state, out = _one()
    sx = radii(MF, FZ)["sigma_x"][0]
    v, kappa, dt = 12.0, -0.02, 0.003
    vsx = -kappa * v  # κ = −Vsx/|Vx|
    for step in range(1, 101):
        ts.transient_step(
            state,
            _arr(FZ),
            _arr(v),
            _arr(vsx),
            _arr(0.0),
            _arr(0.0),
            _arr(np.nan),
            _arr(1.0),
            dt,
            out,
        )
        expected = kappa * (1 - math.exp(-v * step * dt / sx))
        assert state[0, 0] / sx == pytest.approx(expected, rel=1e-12)
    # and the force approaches the steady-state force at κ
    for _ in range(3000):
        ts.transient_step(
            state,
            _arr(FZ),
            _arr(v),
            _arr(vsx),
            _arr(0.0),
            _arr(0.0),
            _arr(np.nan),
            _arr(1.0),
            dt,
            out,
        )
    steady = steady_state(MF, FZ, kappa, 0.0, 0.0, v, combined="pacejka")
    assert out[0, 0] == pytest.approx(steady["fx"][0], rel=1e-9)


def test_lateral_relaxation_reaches_the_slip_angle():
    ts, state, out = _one()
    v, alpha = 15.0, 0.04
    for _ in range(5000):
        ts.transient_step(
            state,
            _arr(FZ),
            _arr(v),
            _arr(0.0),
            _arr(v * math.tan(alpha)),
            _arr(0.0),
            _arr(np.nan),
            _arr(1.0),
            0.002,
            out,
        )
    steady = steady_state(MF, FZ, 0.0, alpha, 0.0, v, combined="pacejka")
    assert out[0, 1] == pytest.approx(steady["fy"][0], rel=1e-9)
    assert out[0, 2] == pytest.approx(steady["mz"][0], rel=1e-9)


@pytest.mark.parametrize("tyre", [MF, FialaTyre.from_mf(MF)], ids=["mf", "fiala"])
def test_standstill_disturbance_gives_bounded_forces(tyre):
    """At v = 0 under load, random small slip speeds: finite, bounded forces, never NaN,
    and large steps (0.1 s) are as stable as small ones."""
    rng = np.random.default_rng(5)
    for dt in (1e-4, 1e-3, 0.1):
        ts, state, out = _one(tyre)
        for _ in range(2000):
            vsx, vsy = rng.normal(0.0, 1e-3, 2)
            ts.transient_step(
                state,
                _arr(FZ),
                _arr(0.0),
                _arr(vsx),
                _arr(vsy),
                _arr(0.0),
                _arr(np.nan),
                _arr(1.0),
                dt,
                out,
            )
            assert np.all(np.isfinite(out[0]))
            assert abs(out[0, 0]) <= 1.2 * FZ and abs(out[0, 1]) <= 1.2 * FZ


def _braked_on_slope(tyre, grade, mass, t_end=8.0, dt=1e-3):
    """A braked (non-rotating) wheel carrying ``mass`` on a slope, released at rest.
    Returns times, positions, speeds and tyre forces (semi-implicit Euler)."""
    g = 9.81
    theta = math.atan(grade)
    fz = mass * g * math.cos(theta)
    ts, state, out = _one(tyre)
    x = v = 0.0
    n = round(t_end / dt)
    xs, vs, fxs = np.empty(n), np.empty(n), np.empty(n)
    for i in range(n):
        # Ω = 0: the contact point slides at the vehicle speed, Vsx = Vx
        ts.transient_step(
            state,
            _arr(fz),
            _arr(v),
            _arr(v),
            _arr(0.0),
            _arr(0.0),
            _arr(np.nan),
            _arr(1.0),
            dt,
            out,
        )
        v += dt * (-g * math.sin(theta) + out[0, 0] / mass)
        x += dt * v
        xs[i], vs[i], fxs[i] = x, v, out[0, 0]
    return xs, vs, fxs, mass * g * math.sin(theta)


@pytest.mark.parametrize("mass", [1500.0, 4000.0])
def test_braked_truck_holds_on_a_slope_without_creep_or_oscillation(mass):
    xs, vs, fxs, downhill = _braked_on_slope(MF, 0.12, mass)
    assert np.all(np.isfinite(xs))
    # it stops: the tyre carries the slope force, no creep over the last 4 s
    assert fxs[-1] == pytest.approx(downhill, rel=1e-6)
    assert abs(vs[-1]) < 1e-7
    assert abs(xs[-1] - xs[-4000]) < 1e-7
    # no oscillation: the speed never reverses by more than 1 % of its peak
    assert vs.max() <= 0.01 * abs(vs.min())
    # the roll-back is a tyre deflection (millimetres), not a slide
    assert abs(xs[-1]) < 0.02


def test_a_locked_wheel_brought_to_rest_keeps_only_the_carcass_deflection():
    """A locked wheel slides at 10 m/s (κ' → −1: a stretch of σκ), is braked to rest, then
    pushed backwards: its force reverses within the carcass's own deflection at the friction
    limit, σκ·μFz/Kxκ, not after the slide's stretch σκ (half a metre of roll-back)."""
    ts, state, out = _one()
    dt, fz = 1e-3, FZ
    sx = radii(MF, fz)["sigma_x"][0]
    for i in range(4000):  # 2 s sliding at 10 m/s, then 2 s braked to rest
        v = 10.0 if i < 2000 else 10.0 * (4000 - i) / 2000
        ts.transient_step(
            state,
            _arr(fz),
            _arr(v),
            _arr(v),
            _arr(0.0),
            _arr(0.0),
            _arr(np.nan),
            _arr(1.0),
            dt,
            out,
        )
    assert out[0, 0] < 0.0
    rest = steady_state(MF, fz, 0.0, 0.0, 0.0, 0.0)
    limit = sx * rest["mux"][0] * fz / rest["kxk"][0]
    assert abs(state[0, 0]) <= limit * 1.001  # (the last step's w is just below 1)
    pushed = 0.0
    while out[0, 0] < 0.0:  # backwards at 1 cm/s, the wheel still locked
        ts.transient_step(
            state,
            _arr(fz),
            _arr(-0.01),
            _arr(-0.01),
            _arr(0.0),
            _arr(0.0),
            _arr(np.nan),
            _arr(1.0),
            dt,
            out,
        )
        pushed += 0.01 * dt
    assert pushed <= 1.05 * limit
    assert limit < 0.25 * sx


def test_no_low_speed_damping_rings():
    """The same test without the low-speed damper oscillates (so the damper is doing it)."""
    g, mass, grade = 9.81, 4000.0, 0.12
    theta = math.atan(grade)
    ts, state, out = _one()
    v = 0.0
    vs = []
    for _ in range(8000):
        ts.transient_step(
            state,
            _arr(mass * g * math.cos(theta)),
            _arr(v),
            _arr(v),
            _arr(0.0),
            _arr(0.0),
            _arr(np.nan),
            _arr(1.0),
            1e-3,
            out,
            tau_low=0.0,
        )
        v += 1e-3 * (-g * math.sin(theta) + out[0, 0] / mass)
        vs.append(v)
    vs = np.array(vs)
    assert vs.max() > 0.3 * abs(vs.min())


def test_starts_from_rest_without_a_singularity():
    """A driven wheel from rest: speed rises smoothly, the slip settles at the steady
    driving slip, no NaN at v = 0."""
    g, mass, dt = 9.81, 3000.0, 1e-3
    fz = mass * g
    ts, state, out = _one()
    re = radii(MF, fz)["re"][0]
    v = 0.0
    omega = 0.0
    for i in range(6000):
        omega = min(2.0 * i * dt, 4.0) / re  # wheel speed ramps to 4 m/s
        ts.transient_step(
            state,
            _arr(fz),
            _arr(v),
            _arr(v - omega * re),
            _arr(0.0),
            _arr(0.0),
            _arr(np.nan),
            _arr(1.0),
            dt,
            out,
        )
        assert np.all(np.isfinite(out[0]))
        v += dt * out[0, 0] / mass
    assert v == pytest.approx(4.0, rel=1e-2)
    assert out[0, 0] == pytest.approx(0.0, abs=0.02 * fz)


def test_lift_off_means_no_force():
    for fz in (0.0, -100.0):
        r = steady_state(MF, fz, 0.1, 0.1, 0.02)
        assert all(r[k][0] == 0.0 for k in ("fx", "fy", "mz", "mx", "my"))
    rho = np.array([-0.01, 0.0, 0.002, 0.002])
    rho_dot = np.array([0.0, 0.0, 0.0, -1.0])  # unloading fast: damping would pull
    fz = vertical_force(MF, rho, rho_dot)
    assert fz[0] == fz[1] == 0.0 and fz[3] == 0.0
    assert fz[2] == pytest.approx(MF["VERTICAL_STIFFNESS"] * 0.002, rel=1e-12)


def test_vertical_tables_and_radii():
    feda = load_tyre("335_65R22_5_G275MSA_60psi")
    table = feda.tables["DEFLECTION_LOAD_CURVE"]
    np.testing.assert_allclose(vertical_force(feda, table[1:, 0]), table[1:, 1], rtol=1e-12)
    mid = 0.5 * (table[3, 0] + table[4, 0])
    assert vertical_force(feda, mid)[0] == pytest.approx(0.5 * (table[3, 1] + table[4, 1]))
    # bottoming adds its table beyond 0.10546 m
    bottom = feda.tables["BOTTOMING_CURVE"]
    rho = 0.2
    beyond = table[-1, 1] + (rho - table[-1, 0]) * (table[-1, 1] - table[-2, 1]) / (
        table[-1, 0] - table[-2, 0]
    )
    extra = np.interp(rho, bottom[:, 0], bottom[:, 1])
    assert vertical_force(feda, rho)[0] == pytest.approx(beyond + extra, rel=1e-12)
    # the inverse: deflection at a load, and loaded radius R0 − ρ for a linear tyre
    r = radii(MF, [0.0, FZ])
    assert r["rho"][1] == pytest.approx(FZ / MF["VERTICAL_STIFFNESS"], rel=1e-12)
    assert r["rl"][1] == pytest.approx(MF["UNLOADED_RADIUS"] - r["rho"][1], rel=1e-14)
    assert r["re"][0] == pytest.approx(MF["UNLOADED_RADIUS"] * MF["Q_RE0"], rel=1e-14)
    rt = radii(feda, vertical_force(feda, 0.0421))
    assert rt["rho"][0] == pytest.approx(0.0421, rel=1e-10)
