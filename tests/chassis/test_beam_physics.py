"""Beam chassis: equilibrium, limits, non-linear supports, roll feedback, error estimate."""

import math

import numpy as np
import pytest

from truckdyn.chassis.beam import BeamChassis
from truckdyn.chassis.values import BeamSolveError, PointLoad, Spring, Support, UniformLoad

L = 12.0


def loads_of(rng, n_point=6, n_uniform=3):
    loads = [
        PointLoad(
            float(rng.uniform(0, L)),
            *rng.normal(0, 5e3, 5),
            y=float(rng.normal(0, 0.5)),
            z=float(rng.normal(0, 0.5)),
        )
        for _ in range(n_point)
    ]
    for _ in range(n_uniform):
        a, b = np.sort(rng.uniform(0, L, 2))
        loads.append(UniformLoad(float(a), float(b), *rng.normal(0, 1e3, 3), y=0.2, z=0.6))
    return loads


def resultant(loads, reactions, chassis, gravity=0.0):
    """Total force and moment about the front end (ISO axes), computed from the inputs."""
    F = np.zeros(3)
    M = np.zeros(3)
    z_na = chassis.neutral_axis_height

    def add(x, y, z, f, m):
        nonlocal F, M
        r = np.array([-x, y, z - z_na])
        F += f
        M += np.cross(r, f) + m

    for ld in loads:
        z = z_na if ld.z is None else ld.z
        if isinstance(ld, PointLoad):
            add(ld.x, ld.y, z, np.array([0, ld.fy, ld.fz]), np.array([ld.mx, ld.my, ld.mz]))
        else:
            ln = ld.x_end - ld.x_start
            add(
                0.5 * (ld.x_start + ld.x_end),
                ld.y,
                z,
                ln * np.array([0, ld.qy, ld.qz]),
                np.array([ld.tx * ln, 0, 0]),
            )
    mids = 0.5 * (chassis.x_nodes[1:] + chassis.x_nodes[:-1])
    for x, m in zip(mids, chassis.mass, strict=True):
        add(x, 0.0, z_na, np.array([0, 0, -m * gravity]), np.zeros(3))
    for r in reactions:
        add(r.x, 0.0, z_na, np.array([0, r.fy, r.fz]), np.array([r.mx, r.my, 0]))
    return F, M


def test_equilibrium_to_round_off():
    rng = np.random.default_rng(7)
    supports = [
        Support.of(1.1, kz=3e6, ky=1e6, k_roll=2e6),
        Support.of(4.0, kz="rigid"),
        Support.of(8.3, kz=5e5, ky="rigid", k_roll=8e5),
        Support.of(11.0, kz=7e5),
    ]
    chassis = BeamChassis.from_properties(L, 61, 3e7, 9e7, 4e5, supports, mass_per_length=200.0)
    for _ in range(5):
        loads = loads_of(rng)
        d = chassis.solve(loads, gravity=9.81, roll_feedback=False)
        F, M = resultant(loads, d.support_reactions, chassis, gravity=9.81)
        scale = sum(abs(getattr(ld, "fz", 0)) for ld in loads) + chassis.mass.sum() * 9.81
        assert np.max(np.abs(F)) < 1e-11 * scale
        assert np.max(np.abs(M)) < 1e-11 * scale * L
        assert d.residuals["force"] < 1e-11 * scale
        assert d.residuals["moment"] < 1e-11 * scale * L


def test_stiff_supports_tend_to_rigid_supports():
    loads = [PointLoad(3.3, fz=-2e4, fy=3e3, mx=1e3), UniformLoad(0, L, qz=-1e3)]
    xs = (0.5, 6.0, 11.5)

    def chassis(k):
        return BeamChassis.from_properties(
            L, 40, 3e7, 9e7, 4e5, [Support.of(x, kz=k, ky=k, k_roll=k) for x in xs]
        )

    rigid = chassis("rigid").solve(loads, stations=[2.0, 9.0])
    errs = []
    for k in (1e8, 1e10, 1e12):
        d = chassis(k).solve(loads, stations=[2.0, 9.0])
        errs.append(
            max(
                abs(a.fz - b.fz)
                for a, b in zip(d.support_reactions, rigid.support_reactions, strict=True)
            )
        )
    assert errs[0] > errs[1] > errs[2]
    assert errs[2] < 1e-6 * 2e4
    assert errs[1] / errs[2] == pytest.approx(100, rel=0.05)  # compliance ~ 1/k


def test_infinitely_stiff_chassis_moves_as_a_rigid_body():
    """EI, GJ → ∞ (1e22: 1e-15 of the support compliance): the chassis stays straight."""
    xs = np.array([1.0, 5.0, 9.5])
    kz = np.array([4e5, 6e5, 8e5])
    kr = np.array([2e5, 1e5, 3e5])
    P, a, T = -5e4, 3.7, 4e3
    supports = [
        Support.of(x, kz=k, ky="rigid", k_roll=r) for x, k, r in zip(xs, kz, kr, strict=True)
    ]
    chassis = BeamChassis.from_properties(L, 30, 1e22, 1e22, 1e22, supports)
    d = chassis.solve([PointLoad(a, fz=P, mx=T)], stations=np.linspace(0, L, 13))
    # rigid body on springs (R = −k w): Σ k (w0 + θ x) = P, Σ k x (w0 + θ x) = P a
    A = np.array([[kz.sum(), (kz * xs).sum()], [(kz * xs).sum(), (kz * xs**2).sum()]])
    w0, th = np.linalg.solve(A, [P, P * a])
    assert d.vertical_deflection == pytest.approx(w0 + th * d.stations, rel=1e-9)
    assert d.twist == pytest.approx(np.full(13, T / kr.sum()), rel=1e-9)


def test_bump_stop_equals_the_engaged_linear_spring():
    """Past its clearance a bump-stopped spring is a stiffer linear spring with an offset."""
    k1, ks, c = 4e5, 3e6, 0.02
    P = -2.0e4
    stop = Spring.with_bump_stops(k1, jounce_clearance=c, stop_stiffness=ks)
    x_sup = (1.0, 9.0)

    def solve(spring_rear, base_rear=0.0):
        supports = [
            Support.of(x_sup[0], kz=k1, ky="rigid", k_roll="rigid"),
            Support.of(x_sup[1], kz=spring_rear, ky="rigid", base_z=base_rear),
        ]
        return BeamChassis.from_properties(L, 24, 3e7, 9e7, 4e5, supports).solve(
            [PointLoad(10.0, fz=P)], stations=[x_sup[1]]
        )

    d = solve(stop)
    compression = -d.vertical_deflection[0]
    assert compression > c  # the stop is engaged
    k2 = k1 + ks
    eq = solve(k2, base_rear=-c + k1 * c / k2)
    assert d.support_reactions[1].fz == pytest.approx(eq.support_reactions[1].fz, rel=1e-12)
    assert d.vertical_deflection[0] == pytest.approx(eq.vertical_deflection[0], rel=1e-12)
    assert d.iterations["newton"] >= 2
    # a light load stays within the clearance: the plain linear answer
    light = [PointLoad(10.0, fz=-100.0)]
    supports = [
        Support.of(1.0, kz=k1, ky="rigid", k_roll="rigid"),
        Support.of(9.0, kz=stop, ky="rigid"),
    ]
    a = BeamChassis.from_properties(L, 24, 3e7, 9e7, 4e5, supports).solve(light)
    supports[1] = Support.of(9.0, kz=k1, ky="rigid")
    b = BeamChassis.from_properties(L, 24, 3e7, 9e7, 4e5, supports).solve(light)
    assert a.vertical_deflection == pytest.approx(b.vertical_deflection, rel=1e-12)


def test_lift_off_table_carries_no_tension():
    """A support that can only push: under an uplift it goes slack and carries nothing."""
    only_push = Spring.table([[-1.0, 0.0], [0.0, 0.0], [1.0, 1e6]])
    supports = [
        Support.of(0.0, kz="rigid", ky="rigid", k_roll="rigid"),
        Support.of(6.0, kz="rigid", ky="rigid"),
        Support.of(11.0, kz=only_push),
    ]
    chassis = BeamChassis.from_properties(L, 24, 3e7, 9e7, 4e5, supports)
    d = chassis.solve([PointLoad(3.0, fz=-1e4)], stations=[11.0])
    assert d.support_reactions[2].fz == 0.0
    assert d.vertical_deflection[0] > 0.0  # lifted off its spring


def test_roll_feedback_closed_form_and_instability():
    """A weight W at height h on the rear end, a torque M0 there, a roll spring at the front:
    φ(L) = M0 c / (1 − W h c) with c = 1/k + L/GJ."""
    k, GJ, W, h, M0 = 2e5, 3e5, 1.5e4, 1.2, 1.0e3
    supports = [
        Support.of(0.0, kz="rigid", ky="rigid", k_roll=k),
        Support.of(L, kz="rigid", ky="rigid"),
    ]
    chassis = BeamChassis.from_properties(L, 10, 3e7, 9e7, GJ, supports)
    c = 1 / k + L / GJ
    d = chassis.solve([PointLoad(L, fz=-W, z=h, mx=M0)], stations=[L])
    assert d.twist[0] == pytest.approx(M0 * c / (1 - W * h * c), rel=1e-9)
    off = chassis.solve([PointLoad(L, fz=-W, z=h, mx=M0)], stations=[L], roll_feedback=False)
    assert off.twist[0] == pytest.approx(M0 * c, rel=1e-12)
    with pytest.raises(BeamSolveError, match="unstable in roll"):
        chassis.solve([PointLoad(L, fz=-1.2 / (h * c), z=h, mx=M0)])


def test_segment_masses_point_or_uniform():
    """Own weight as uniform loads is exact: the simply supported 5 q L⁴ / (384 EI)."""
    m, g, EI = 150.0, 9.81, 2e7
    supports = [
        Support.of(0.0, kz="rigid", ky="rigid", k_roll="rigid"),
        Support.of(L, kz="rigid", ky="rigid"),
    ]
    chassis = BeamChassis.from_properties(L, 7, EI, EI, 1e5, supports, mass_per_length=m)
    exact = -5 * m * g * L**4 / (384 * EI)
    uni = chassis.solve(gravity=g, stations=[L / 2])
    assert uni.vertical_deflection[0] == pytest.approx(exact, rel=1e-12)
    pts = chassis.solve(gravity=g, stations=[L / 2], segment_load="point")
    assert pts.vertical_deflection[0] == pytest.approx(exact, rel=0.02)
    assert pts.vertical_deflection[0] != pytest.approx(exact, rel=1e-6)


def test_error_estimate_keeps_or_resolves():
    supports = [
        Support.of(1.0, kz=5e5, ky="rigid", k_roll=1e6),
        Support.of(10.0, kz=5e5, ky="rigid", k_roll=1e6),
    ]
    chassis = BeamChassis.from_properties(L, 40, 3e7, 9e7, 4e5, supports, mass_per_length=300.0)
    loads = [PointLoad(4.0, fz=-3e4)]
    d = chassis.solve(loads, gravity=9.81)
    same = chassis.check_resolve(d, loads, gravity=9.81, force_tol=1.0, moment_tol=1.0)
    assert not same.needs_resolve and same.force < 1e-8 and same.moment < 1e-7
    moved = [PointLoad(4.0, fz=-3.05e4)]
    small = chassis.check_resolve(d, moved, gravity=9.81, force_tol=1e3, moment_tol=1e4)
    assert small.force == pytest.approx(500.0, rel=1e-9)
    assert small.moment == pytest.approx(500.0 * 4.0, rel=1e-9)
    assert not small.needs_resolve
    tight = chassis.check_resolve(d, moved, gravity=9.81, force_tol=100.0, moment_tol=1e4)
    assert tight.needs_resolve
    # a base that moved (an axle's travel) shows up as support mismatch
    supports[1] = Support.of(10.0, kz=5e5, ky="rigid", k_roll=1e6)
    d2 = chassis.solve(loads, gravity=9.81)
    assert (
        chassis.check_resolve(
            d2, loads, gravity=9.81, force_tol=1, moment_tol=1, mismatch_tol=1e-9
        ).support_mismatch
        < 1e-12
    )


def test_deformation_at_other_stations_is_the_same_solution():
    supports = [
        Support.of(0.0, kz="rigid", ky="rigid", k_roll="rigid"),
        Support.of(L, kz="rigid", ky="rigid"),
    ]
    chassis = BeamChassis.from_properties(L, 9, 3e7, 9e7, 4e5, supports)
    d = chassis.solve([PointLoad(5.55, fz=-1e4, fy=2e3, mx=5e2)])
    again = d.at([5.55, 0.3])
    full = chassis.solve([PointLoad(5.55, fz=-1e4, fy=2e3, mx=5e2)], stations=[5.55, 0.3])
    assert again.vertical_deflection == pytest.approx(full.vertical_deflection, rel=1e-15)
    assert math.isclose(again.twist[1], full.twist[1], rel_tol=1e-15)


def test_influence_rows_equal_the_march():
    """The precomputed influence of each item at the supports (closed-form integrals) and
    the O(N) march of the same items agree: two computations of one response."""
    from truckdyn.chassis.layout import influence

    rng = np.random.default_rng(3)
    supports = [
        Support.of(0.93, kz=3e6, ky="rigid", k_roll=2e6),
        Support.of(4.0, kz="rigid", k_roll=1e6, psi=0.4),
        Support.of(8.31, kz=5e5, ky=1e6, k_roll=8e5, psi=-0.2),
    ]
    EI = rng.uniform(1e7, 5e7, 37)
    chassis = BeamChassis(
        rng.uniform(0.1, 0.5, 37), EI, 2 * EI, EI / 50, supports, mass=rng.uniform(10, 50, 37)
    )
    layout = chassis.items(
        loads_of(rng), gravity=9.81, lateral_acceleration=1.0, roll_feedback=False
    )
    Gv, Gl, Gt = influence(chassis, layout)
    n_c = len(chassis._rows)
    predicted = Gv.T @ layout.amp[0] + Gl.T @ layout.amp[1] + Gt.T @ layout.amp[2]
    out_v, out_l, out_t, totals = chassis._deform(
        layout, np.zeros(chassis._n_unknowns), chassis._sup_query
    )
    marched = chassis._station_values(out_v, out_l, out_t)
    assert predicted[:n_c] == pytest.approx(marched, rel=1e-10, abs=1e-12 * np.abs(marched).max())
    assert predicted[n_c:] == pytest.approx(totals, rel=1e-10, abs=1e-9)


def test_supports_that_start_slack_still_carry_the_chassis():
    """Every support a push-only table (zero force at zero compression): the first Newton
    step must not find a chassis held by nothing; the answer is the linear one."""
    push = Spring.table([[-1.0, 0.0], [0.0, 0.0], [1.0, 8e5]])
    xs = (1.0, 6.0, 11.0)
    loads = [PointLoad(4.0, fz=-3e4), PointLoad(9.0, fz=-1e4)]

    def chassis(spring):
        supports = [Support.of(x, kz=spring, ky="rigid", k_roll=1e6) for x in xs]
        return BeamChassis.from_properties(L, 24, 3e7, 9e7, 4e5, supports)

    d = chassis(push).solve(loads)
    ref = chassis(8e5).solve(loads)
    assert [r.fz for r in d.support_reactions] == pytest.approx(
        [r.fz for r in ref.support_reactions], rel=1e-12
    )


def test_repeated_solves_refactor_when_a_spring_changes_piece():
    """A load case re-solved in place (as in time) keeps its factorised system only while
    every spring stays on its table piece: here the bump stop engages, then lets go."""
    stop = Spring.with_bump_stops(4e5, jounce_clearance=0.02, stop_stiffness=3e6)
    supports = [
        Support.of(1.0, kz=4e5, ky="rigid", k_roll="rigid"),
        Support.of(9.0, kz=stop, ky="rigid"),
    ]
    chassis = BeamChassis.from_properties(L, 24, 3e7, 9e7, 4e5, supports)
    case = chassis.load_case([PointLoad(10.0, fz=-100.0)])
    amp0 = case.layout.amp[0].copy()
    for scale in (1.0, 200.0, 1.0, 200.0):
        case.layout.amp[0][:] = scale * amp0
        case.solve()
        got = case.deformation([9.0])
        fresh = chassis.solve([PointLoad(10.0, fz=-100.0 * scale)], stations=[9.0])
        assert got.vertical_deflection == pytest.approx(fresh.vertical_deflection, rel=1e-12)
        assert got.support_reactions[1].fz == pytest.approx(
            fresh.support_reactions[1].fz, rel=1e-12
        )


def test_chassis_mass_above_the_axis_twists_it_in_a_turn():
    """Chassis mass m' at height h above the neutral axis in a turn, held in roll at the
    front end only: a distributed torque t = m' a_y h, so φ(L) = t L² / (2 GJ) without roll
    feedback; with gravity the weight rolling with the chassis adds to it."""
    m, ay, h, GJ = 200.0, 2.0, 0.6, 4e5
    supports = [
        Support.of(0.0, kz="rigid", ky="rigid", k_roll="rigid"),
        Support.of(L, kz="rigid", ky="rigid"),
    ]
    chassis = BeamChassis.from_properties(
        L, 30, 3e7, 9e7, GJ, supports, mass_per_length=m, neutral_axis_height=1.0, cg_height=1.0 + h
    )
    d = chassis.solve(lateral_acceleration=ay, stations=[L], roll_feedback=False)
    assert d.twist[0] == pytest.approx(m * ay * h * L**2 / (2 * GJ), rel=1e-9)
    with_g = chassis.solve(lateral_acceleration=ay, gravity=9.81, stations=[L])
    assert with_g.twist[0] > d.twist[0] * 1.01
