"""Internal consistency of the dynamics (no oracle needed): ABA against CRBA + RNEA, force
elements against their potential, point wrenches against virtual power, energy and momentum."""

from __future__ import annotations

import numpy as np
import pytest
from numba import njit

from truckdyn.multibody import (
    TreeBuilder,
    aba,
    bias_forces,
    element_wrenches,
    energy,
    forward_dynamics,
    forward_kinematics,
    inverse_dynamics,
    mass_matrix,
    momentum,
    point_wrench,
    simulate,
    simulate_reference,
)
from truckdyn.multibody.dynamics import aba_passes, body_point_acceleration, kinematics
from truckdyn.multibody.equilibrium_kernel import static_residual
from truckdyn.multibody.examples import random_state, random_tree, tractor_semitrailer
from truckdyn.multibody.joints import integrate_q


def rebuild(base, gravity=(0.0, 0.0, -9.81), root_springs: bool = True,
            damped: bool = True) -> TreeBuilder:  # fmt: skip
    """A builder holding a copy of ``base``'s bodies (to add bushings, change gravity, drop the
    root's spring or all dampers)."""
    b = TreeBuilder(gravity=gravity)
    a = base.arrays
    for i in range(base.nb):
        kind, p = base.joint_kinds[i], a.parent[i]
        dofs = slice(a.iv[i], a.iv[i + 1])
        b.add_body(base.body_names[i], "world" if p < 0 else base.body_names[p], kind,
                   mass=a.mass[i], inertia=a.inertia[i], com=a.com[i], translation=a.plac_t[i],
                   rotation=a.plac_rot[i],
                   axis=a.axis[i] if kind in ("revolute", "prismatic") else None,
                   stiffness=a.stiffness[dofs] if root_springs or p >= 0 else 0.0,
                   damping=a.damping[dofs] if damped else 0.0)  # fmt: skip
    return b


def with_bushings(model_seed: int, n: int, rng: np.random.Generator):
    """A random tree plus bushings between random bodies and to the world."""
    base = random_tree(n, np.random.default_rng(model_seed))
    b = rebuild(base)
    for e in range(4):
        body_b = base.body_names[int(rng.integers(0, base.nb))]
        body_a = "world" if e == 0 else base.body_names[int(rng.integers(0, base.nb))]
        if body_a == body_b:
            body_a = "world"
        b.add_bushing(f"bu{e}", body_a, rng.normal(size=3), body_b, rng.normal(size=3),
                      rng.uniform(10.0, 200.0, size=3), rng.uniform(0.0, 3.0, size=3))  # fmt: skip
    return b.build()


def test_aba_equals_crba_and_rnea_with_force_elements() -> None:
    rng = np.random.default_rng(1)
    for t in range(8):
        model = with_bushings(t, int(rng.integers(2, 20)), rng)
        q, v, _ = random_state(model, rng)
        tau, fext = rng.normal(size=model.nv), rng.normal(size=(model.nb, 6))
        tau_el, fext_el = element_wrenches(model, q, v)
        assert np.abs(tau_el).max() > 0 and np.abs(fext_el).max() > 0
        M = mass_matrix(model, q)
        np.testing.assert_allclose(M, M.T, rtol=0, atol=1e-12 * np.abs(M).max())
        assert np.linalg.eigvalsh(M)[0] > 0
        rhs = tau + tau_el - inverse_dynamics(model, q, v, np.zeros(model.nv), fext + fext_el)
        expected = np.linalg.solve(M, rhs)
        got = forward_dynamics(model, q, v, tau, fext)
        assert np.linalg.norm(got - expected) <= 1e-9 * np.linalg.norm(expected)
        # and inverse dynamics undoes the rigid-body forward dynamics
        qdd = aba(model, q, v, tau, fext)
        back = inverse_dynamics(model, q, v, qdd, fext)
        assert np.linalg.norm(back - tau) <= 1e-9 * np.linalg.norm(tau)


def test_static_forces_are_the_gradient_of_the_potential() -> None:
    """At rest, gravity − springs − bushings (static_residual) = ∂V/∂δ with q = q₀ ⊕ δ: checks
    the gravity potential, the free joint's quaternion spring and the bushings' moments."""
    rng = np.random.default_rng(2)
    for t in range(6):
        model = with_bushings(100 + t, int(rng.integers(2, 12)), rng)
        m, d = model.arrays, model.new_data()
        q, _, _ = random_state(model, rng, 0.7)
        r = np.empty(model.nv)
        static_residual(m, d, q, np.zeros(model.nv), np.zeros((model.nb, 6)), r)
        grad, e, qt = np.empty(model.nv), np.zeros(model.nv), np.empty(model.nq)
        zero = np.zeros(model.nv)
        h = 1e-5
        for k in range(model.nv):
            e[k] = h
            integrate_q(m.jtype, m.iq, m.iv, q, e, 1.0, qt)
            vp = energy(model, qt, zero)[1]
            integrate_q(m.jtype, m.iq, m.iv, q, e, -1.0, qt)
            vm = energy(model, qt, zero)[1]
            grad[k] = (vp - vm) / (2 * h)
            e[k] = 0.0
        assert np.linalg.norm(r - grad) <= 1e-6 * np.linalg.norm(grad)


def test_point_wrench_does_the_virtual_work_of_its_point() -> None:
    rng = np.random.default_rng(3)
    model = tractor_semitrailer()
    q, v, _ = random_state(model, rng, 0.3)
    for body in ("cabin", "wheel_trailer_3_right", "payload_rear", "coupler"):
        # loads comparable to the weights, so that the gravity terms cancel without round-off
        point, (force, moment) = rng.normal(size=3), 1e4 * rng.normal(size=(2, 3))
        fext = point_wrench(model, q, body, point, force, moment)
        zero = np.zeros(model.nv)
        Q = inverse_dynamics(model, q, zero, zero) - inverse_dynamics(model, q, zero, zero, fext)
        kin = forward_kinematics(model, q, v)
        _, vel, _ = kin.point(body, point)
        w = kin.angular_velocity[model.body_index(body)]
        np.testing.assert_allclose(Q @ v, force @ vel + moment @ w, rtol=1e-9)


def test_point_acceleration_is_the_derivative_of_its_velocity() -> None:
    rng = np.random.default_rng(4)
    model = random_tree(15, rng)
    q, v, a = random_state(model, rng)
    m, h = model.arrays, 1e-6
    qp, qm = np.empty(model.nq), np.empty(model.nq)
    integrate_q(m.jtype, m.iq, m.iv, q, v, h, qp)
    integrate_q(m.jtype, m.iq, m.iv, q, v, -h, qm)
    # q ⊕ t·v has the motion's first derivative, which is all that central differences need
    assert model.joint_kinds.count("free") > 1
    for body in model.body_names:
        point = rng.normal(size=3)
        _, vel, acc = forward_kinematics(model, q, v, a).point(body, point)
        pp = forward_kinematics(model, qp, v + h * a).point(body, point)
        pm = forward_kinematics(model, qm, v - h * a).point(body, point)
        np.testing.assert_allclose((pp[0] - pm[0]) / (2 * h), vel, atol=1e-6 * (1 + abs(vel).max()))
        tol = 1e-6 * (1 + abs(acc).max())
        np.testing.assert_allclose((pp[1] - pm[1]) / (2 * h), acc, atol=tol)


KINDS = ("free", "revolute", "prismatic", "fixed", "bounce_roll", "pitch_yaw")


def undamped_free_tree(gravity: tuple[float, float, float]):
    """A free-floating tree of every joint type with springs and an internal bushing, no
    dampers, no spring on the root."""

    def kinds(seed: int) -> set[str]:
        return set(random_tree(8, np.random.default_rng(seed)).joint_kinds)

    seed = next(s for s in range(100) if kinds(s) == set(KINDS))
    base = random_tree(8, np.random.default_rng(seed))
    b = rebuild(base, gravity, root_springs=False, damped=False)
    b.add_bushing("internal", base.body_names[1], (0.1, 0.2, 0.0), base.body_names[-1],
                  (0.0, -0.1, 0.3), (50.0, 80.0, 30.0))  # fmt: skip
    model = b.build()
    return model, *random_state(model, np.random.default_rng(6), 0.5)[:2]


def total_energy(model, traj) -> np.ndarray:
    return np.array([sum(energy(model, q, v)) for q, v in zip(traj.q, traj.v, strict=True)])


@pytest.mark.parametrize(("method", "order", "dt"), [("rk4", 4, 2e-3), ("euler", 1, 1e-4)])
def test_energy_error_shrinks_at_the_integrators_order(method: str, order: int, dt: float) -> None:
    model, q, v = undamped_free_tree((0.0, 0.0, -9.81))
    errors = []
    for h in (dt, dt / 2):
        traj = simulate(model, q, v, 0.4, h, method=method, every=round(0.02 / h))
        e = total_energy(model, traj)
        errors.append(np.abs(e - e[0]).max())
    assert errors[1] > 0
    ratio = errors[0] / errors[1]
    assert 2**order * 0.7 < ratio < 2**order * 1.4, (errors, ratio)


def test_momentum_of_a_free_floating_tree_is_conserved() -> None:
    model, q, v = undamped_free_tree((0.0, 0.0, 0.0))
    traj = simulate(model, q, v, 0.5, 1e-3)
    p0, h0 = momentum(model, q, v)
    assert np.linalg.norm(p0) > 1 and np.linalg.norm(h0) > 1
    p1, h1 = momentum(model, traj.q[-1], traj.v[-1])
    np.testing.assert_allclose(p1, p0, rtol=0, atol=1e-9 * np.linalg.norm(p0))
    np.testing.assert_allclose(h1, h0, rtol=0, atol=1e-9 * np.linalg.norm(h0))
    # the motion is not trivial: the bodies moved relative to each other
    assert np.abs(traj.q[-1][7:] - q[7:]).max() > 0.05


def test_rk4_agrees_with_the_adaptive_reference() -> None:
    model = tractor_semitrailer()
    rng = np.random.default_rng(7)
    q0 = model.rest_q()
    v0 = 0.2 * rng.normal(size=model.nv)
    rk4 = simulate(model, q0, v0, 0.5, 1e-3, every=50)
    ref = simulate_reference(model, q0, v0, rk4.t, rtol=1e-11, atol=1e-11)
    euler = simulate(model, q0, v0, 0.5, 1e-3, method="euler", every=50)
    err_rk4 = np.abs(rk4.q - ref.q).max()
    err_euler = np.abs(euler.q - ref.q).max()
    assert err_rk4 < 1e-7 < err_euler, (err_rk4, err_euler)
    assert np.abs(ref.q[-1] - q0).max() > 1e-3  # it moved


def test_bias_forces_vanish_at_rest_without_gravity() -> None:
    model, q, v = undamped_free_tree((0.0, 0.0, 0.0))
    assert np.abs(bias_forces(model, q, np.zeros(model.nv))).max() == 0.0
    assert np.abs(bias_forces(model, q, v)).max() > 0.0


def test_dampers_dissipate_energy() -> None:
    model = with_bushings(7, 10, np.random.default_rng(8))
    assert model.arrays.damping.max() > 0 and model.arrays.bu_c.max() > 0
    q, v, _ = random_state(model, np.random.default_rng(9), 0.5)
    traj = simulate(model, q, v, 1.0, 1e-3, every=20)
    e = total_energy(model, traj)
    assert np.all(np.diff(e) < 0), np.diff(e).max()
    assert e[0] - e[-1] > 10.0  # J: far above the integration error


def test_far_from_the_world_origin_the_dynamics_is_unchanged() -> None:
    """The floating origin: a truck 10 km away has the same accelerations to round-off."""
    model = tractor_semitrailer(springs=False)
    rng = np.random.default_rng(10)
    q, v, _ = random_state(model, rng, 0.3)
    tau, fext = rng.normal(size=model.nv), 1e3 * rng.normal(size=(model.nb, 6))
    far = q.copy()
    far[:3] += (8.0e3, -6.0e3, 0.0)
    near_qdd, far_qdd = aba(model, q, v, tau, fext), aba(model, far, v, tau, fext)
    assert np.linalg.norm(far_qdd - near_qdd) <= 1e-12 * np.linalg.norm(near_qdd)
    M_near, M_far = mass_matrix(model, q), mass_matrix(model, far)
    assert np.linalg.norm(M_far - M_near) <= 1e-12 * np.linalg.norm(M_near)


@njit  # not cached: it compiles in kernels of another module
def _sensor(m, d, q, v, tau, fext, qdd, body, x, y, z):
    kinematics(m, d, q, v)
    aba_passes(m, d, tau, fext, qdd)
    return body_point_acceleration(d, body, x, y, z)


def test_sensor_acceleration_includes_gravity_like_an_accelerometer() -> None:
    rng = np.random.default_rng(11)
    model = tractor_semitrailer(springs=False)
    q, v, _ = random_state(model, rng, 0.3)
    tau, fext = rng.normal(size=model.nv), rng.normal(size=(model.nb, 6))
    for body in ("cabin", "wheel_drive_left", "payload_front"):
        point = rng.normal(size=3)
        qdd = np.empty(model.nv)
        sensed = _sensor(model.arrays, model.new_data(), q, v, tau, fext, qdd,
                         model.body_index(body), *point)  # fmt: skip
        _, _, acc = forward_kinematics(model, q, v, qdd).point(body, point)
        np.testing.assert_allclose(sensed, acc - model.arrays.gravity, rtol=1e-10, atol=1e-9)
