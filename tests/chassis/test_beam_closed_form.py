"""The beam chassis against closed-form Euler–Bernoulli answers
(docs/physics.md, bending and torsion).

Sign conventions (ISO 8855, stations x rearward from the front end): w up, load fz up,
sagging moment positive, twist right-hand about forward x. Every case puts loads and
stations between nodes, and is run from N = 1 to N = 10 000 segments.
"""

import itertools
import math

import numpy as np
import pytest

from truckdyn.chassis.beam import BeamChassis
from truckdyn.chassis.values import PointLoad, Support, UniformLoad

L = 10.0
EI = 2.0e7
GJ = 3.0e5
NS = [1, 2, 7, 100, 10_000]


def rel_err(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return np.max(np.abs(a - b)) / np.max(np.abs(b))


def simply_supported(n, x_a=0.0, x_b=L, length=L, EI_v=EI):
    supports = [
        Support.of(x_a, kz="rigid", ky="rigid", k_roll="rigid"),
        Support.of(x_b, kz="rigid", ky="rigid"),
    ]
    return BeamChassis.from_properties(length, n, EI_v, 5.0e7, GJ, supports)


@pytest.mark.parametrize("n", NS)
def test_simply_supported_point_load_anywhere(n):
    P, a = -1.0e4, 3.3  # load between nodes for every n here
    b = L - a
    xs = np.array([0.7, 2.05, 3.3, 5.123, 8.8, 9.99])
    d = simply_supported(n).solve([PointLoad(a, fz=P)], stations=xs)
    # deflection: P b x (L² − b² − x²) / (6 L EI) left of the load, mirrored right of it
    left = P * b * xs * (L**2 - b**2 - xs**2) / (6 * L * EI)
    xr = L - xs
    right = P * a * xr * (L**2 - a**2 - xr**2) / (6 * L * EI)
    w = np.where(xs <= a, left, right)
    assert rel_err(d.vertical_deflection, w) < 1e-9
    slope_left = P * b * (L**2 - b**2 - 3 * xs**2) / (6 * L * EI)
    slope_right = -P * a * (L**2 - a**2 - 3 * xr**2) / (6 * L * EI)
    assert rel_err(d.vertical_slope, np.where(xs <= a, slope_left, slope_right)) < 1e-9
    R_front, R_rear = -P * b / L, -P * a / L
    moment = np.where(xs <= a, R_front * xs, R_rear * xr)  # sagging under an upward reaction
    assert rel_err(d.bending_moment_vertical, moment) < 1e-9
    assert d.support_reactions[0].fz == pytest.approx(R_front, rel=1e-12)
    assert d.support_reactions[1].fz == pytest.approx(R_rear, rel=1e-12)


@pytest.mark.parametrize("n", NS)
def test_simply_supported_uniform_load(n):
    q = -2.0e3
    xs = np.array([0.3, 2.71, 5.0, 7.77])
    d = simply_supported(n).solve([UniformLoad(0.0, L, qz=q)], stations=xs)
    w = q * xs * (L**3 - 2 * L * xs**2 + xs**3) / (24 * EI)
    assert rel_err(d.vertical_deflection, w) < 1e-9
    assert rel_err(d.bending_moment_vertical, -q * xs * (L - xs) / 2) < 1e-9


@pytest.mark.parametrize("n", NS)
def test_partial_uniform_load_equals_its_closed_form(n):
    """Uniform load over [a, b] off-node: superpose two 'load from c to the end' cases."""
    q, a, b = -3.0e3, 2.37, 6.61
    xs = np.array([1.1, 2.37, 4.0, 6.61, 9.2])

    def from_c(c, x):  # simply supported, uniform q on [c, L]: exact integration
        R0 = q * (L - c) ** 2 / (2 * L)  # reaction magnitude share at x = 0 is -R0

        # M(x) = -R0 x + q (x − c)²₊ / 2 with w'' = M / EI, w(0) = w(L) = 0
        def w_part(x):
            return (-R0 * x**3 / 6 + q * np.maximum(x - c, 0.0) ** 4 / 24) / EI

        theta0 = -w_part(L) / L
        return w_part(x) + theta0 * x

    exact = from_c(a, xs) - from_c(b, xs)
    d = simply_supported(n).solve([UniformLoad(a, b, qz=q)], stations=xs)
    assert rel_err(d.vertical_deflection, exact) < 1e-9


@pytest.mark.parametrize("n", NS)
def test_overhang_tip_load(n):
    """Supports at 1.5 and 7.0 m; a load at the rear tip: δ_tip = P c² (ℓ + c) / (3 EI)."""
    x_a, x_b, P = 1.5, 7.0, -5.0e3
    span, c = x_b - x_a, L - x_b
    d = simply_supported(n, x_a, x_b).solve([PointLoad(L, fz=P)], stations=[0.0, 4.0, L])
    assert d.vertical_deflection[2] == pytest.approx(P * c**2 * (span + c) / (3 * EI), rel=1e-9)
    # the front overhang rises on the straight line through the front support
    theta_a = -P * c * span / (6 * EI)  # slope at the front support (rear end up = +)
    assert d.vertical_deflection[0] == pytest.approx(-theta_a * x_a, rel=1e-9)
    assert d.support_reactions[1].fz == pytest.approx(-P * (L - x_a) / span, rel=1e-12)


@pytest.mark.parametrize("n", NS)
def test_continuous_beam_on_three_rigid_supports(n):
    """Two equal spans ℓ, uniform q: reactions 3/8 qℓ, 10/8 qℓ, 3/8 qℓ (qℓ downward)."""
    q, span = -1.0e3, 5.0
    supports = [
        Support.of(0.0, kz="rigid", ky="rigid", k_roll="rigid"),
        Support.of(span, kz="rigid"),
        Support.of(2 * span, kz="rigid", ky="rigid"),
    ]
    d = BeamChassis.from_properties(2 * span, n, EI, EI, GJ, supports).solve(
        [UniformLoad(0.0, 2 * span, qz=q)], stations=[1.7, span]
    )
    R = [r.fz for r in d.support_reactions]
    assert R == pytest.approx([-3 / 8 * q * span, -10 / 8 * q * span, -3 / 8 * q * span], rel=1e-9)
    assert d.bending_moment_vertical[1] == pytest.approx(q * span**2 / 8, rel=1e-9)
    x = 1.7  # propped-cantilever deflection of each span
    w = q * x * (span**3 - 3 * span * x**2 + 2 * x**3) / (48 * EI)
    assert d.vertical_deflection[0] == pytest.approx(w, rel=1e-9)


def unit_load_deflection(x0, P, a, breaks_EI, x_supports):
    """Deflection at x0 of a simply supported beam with piecewise EI by the unit-load
    method: ∫ M m / EI over pieces where both moments are linear (Simpson is exact)."""
    x_a, x_b = x_supports
    span = x_b - x_a

    def moment(x, load_at, force):
        r_b = -force * (load_at - x_a) / span
        r_a = -force - r_b
        return (
            r_a * np.maximum(x - x_a, 0)
            + force * np.maximum(x - load_at, 0)
            + r_b * np.maximum(x - x_b, 0)
        )

    edges = sorted({x_a, x_b, a, x0, *[b for b, _ in breaks_EI if x_a < b < x_b]})
    total = 0.0
    for lo, hi in itertools.pairwise(edges):
        mid = 0.5 * (lo + hi)
        ei = [v for b, v in breaks_EI if b <= mid][-1]
        f = [moment(x, a, P) * moment(x, x0, -1.0) for x in (lo, mid, hi)]
        total += (hi - lo) / 6 * (f[0] + 4 * f[1] + f[2]) / ei
    return -total  # the work of a downward unit load: positive downward


@pytest.mark.parametrize("n", NS)
def test_piecewise_EI(n):
    table = [(0.0, 1.0e7), (2.35, 4.0e7), (6.1, 2.5e7)]
    P, a = -8.0e3, 4.4
    supports = [
        Support.of(0.9, kz="rigid", ky="rigid", k_roll="rigid"),
        Support.of(9.3, kz="rigid", ky="rigid"),
    ]
    chassis = BeamChassis.from_properties(L, n, [list(r) for r in table], 5e7, GJ, supports)
    xs = [1.3, 3.0, 4.4, 7.25, 9.0]
    d = chassis.solve([PointLoad(a, fz=P)], stations=xs)
    exact = [unit_load_deflection(x, P, a, table, (0.9, 9.3)) for x in xs]
    assert rel_err(d.vertical_deflection, exact) < 1e-9


@pytest.mark.parametrize("n", NS)
def test_uniform_and_piecewise_torsion(n):
    """Held in roll at the front only: φ(x) = ∫ T / GJ; φ(L) = T L / GJ for uniform GJ."""
    T = 2.0e3
    supports = [
        Support.of(0.0, kz="rigid", ky="rigid", k_roll="rigid"),
        Support.of(L, kz="rigid", ky="rigid"),
    ]
    table = [[0.0, GJ], [4.2, 2 * GJ]]
    for gj, phi_end in ((GJ, T * L / GJ), (table, T * (4.2 / GJ + (L - 4.2) / (2 * GJ)))):
        chassis = BeamChassis.from_properties(L, n, EI, EI, gj, supports)
        d = chassis.solve([PointLoad(L, mx=T)], stations=[L, 4.2, 2.0])
        assert d.twist[0] == pytest.approx(phi_end, rel=1e-9)
        assert d.twist[2] == pytest.approx(T * 2.0 / GJ, rel=1e-9)
        assert d.torque[2] == pytest.approx(-T, rel=1e-12)  # the support's reaction ahead
    # distributed torque t over the length: φ(L) = t L² / (2 GJ)
    chassis = BeamChassis.from_properties(L, n, EI, EI, GJ, supports)
    d = chassis.solve([UniformLoad(0.0, L, tx=150.0)], stations=[L])
    assert d.twist[0] == pytest.approx(150.0 * L**2 / (2 * GJ), rel=1e-9)


def test_answers_do_not_depend_on_the_mesh():
    loads = [
        PointLoad(2.222, fz=-3e3, fy=500.0, mx=200.0, my=-300.0, mz=50.0, z=0.4),
        UniformLoad(1.05, 8.31, qz=-900.0, qy=40.0, tx=12.0),
    ]
    supports = [
        Support.of(0.77, kz=2e6, ky="rigid", k_roll=1e6),
        Support.of(5.5, kz=1e6, k_roll=5e5),
        Support.of(9.1, kz="rigid", ky=3e6),
    ]
    xs = [0.0, 1.234, 5.5, 9.99]
    ref = None
    for n in (3, 50, 997):
        d = BeamChassis.from_properties(L, n, EI, 4e7, GJ, supports).solve(loads, stations=xs)
        got = np.concatenate(
            [
                d.vertical_deflection,
                d.lateral_deflection,
                d.twist,
                d.bending_moment_vertical,
                d.torque,
            ]
        )
        if ref is None:
            ref = got
        assert rel_err(got, ref) < 1e-9


def test_articulated_support_as_pitch_spring_and_split_roll_moment():
    """A roll spring k about an axis yawed by ψ: the closed form of the coupled system."""
    k, T0 = 4.0e5, 1.0e3
    for psi in (0.0, math.pi / 4, math.pi / 2 - 0.1):
        supports = [
            Support.of(0.0, kz="rigid", ky="rigid", k_roll="rigid"),
            Support.of(L, kz="rigid", ky="rigid", k_roll=k, psi=psi),
        ]
        d = BeamChassis.from_properties(L, 17, EI, EI, GJ, supports).solve(
            [PointLoad(L, mx=T0)], stations=[L]
        )
        c, s = math.cos(psi), math.sin(psi)
        M = -c * T0 * (L / GJ) / (1 / k + c * c * L / GJ + s * s * L / (3 * EI))
        r = d.support_reactions[1]
        assert r.mx == pytest.approx(M * c, rel=1e-9)
        assert r.my == pytest.approx(M * s, rel=1e-9, abs=1e-9)
        assert d.vertical_slope[0] == pytest.approx(M * s * L / (3 * EI), rel=1e-9, abs=1e-15)
        assert d.twist[0] == pytest.approx((T0 + M * c) * L / GJ, rel=1e-9)
