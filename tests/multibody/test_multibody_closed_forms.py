"""Closed forms: pendulum, spring–mass, two-DOF eigenproblem, the spring-suspended rigid body;
static equilibrium and mode labels on the truck."""

from __future__ import annotations

import numpy as np
import pytest

from truckdyn.constants import G
from truckdyn.multibody import (
    TreeBuilder,
    forward_dynamics,
    forward_kinematics,
    modes,
    simulate,
    static_equilibrium,
)
from truckdyn.multibody.examples import tractor_semitrailer


def zero_crossing_period(t: np.ndarray, x: np.ndarray) -> float:
    """Mean period from the upward zero crossings (linear interpolation)."""
    s = np.flatnonzero((x[:-1] < 0) & (x[1:] >= 0))
    tc = t[s] - x[s] * (t[s + 1] - t[s]) / (x[s + 1] - x[s])
    assert len(tc) >= 3
    return float(np.diff(tc).mean())


def test_pendulum_small_amplitude_period() -> None:
    m, L, k_cm = 2.0, 0.8, 0.01  # compact bob: inertia about its centre m k²
    b = TreeBuilder()
    # a pivot about the world y axis, bob hanging below
    b.add_body("bob", "world", "revolute", axis=(0.0, 1.0, 0.0), mass=m, com=(0.0, 0.0, -L),
               inertia=m * k_cm**2 * np.ones(3), translation=(0.0, 0.0, 2.0))  # fmt: skip
    model = b.build()
    expected = 2 * np.pi * np.sqrt((L**2 + k_cm**2) / (G * L))
    traj = simulate(model, [1e-4], [0.0], 10.0, 1e-3)
    assert zero_crossing_period(traj.t, traj.q[:, 0]) == pytest.approx(expected, rel=1e-6)
    (f,) = modes(model, [0.0]).frequencies_hz
    assert f == pytest.approx(1 / expected, rel=1e-7)


@pytest.mark.parametrize("method", ["rk4", "euler"])
def test_spring_mass_sag_and_frequency(method: str) -> None:
    m, k = 50.0, 2.0e4
    b = TreeBuilder()
    b.add_body("mass", "world", "prismatic", axis=(0.0, 0.0, 1.0), mass=m, inertia=(1, 1, 1),
               stiffness=k)  # fmt: skip
    model = b.build()
    eq = static_equilibrium(model)
    assert eq.q[0] == pytest.approx(-m * G / k, rel=1e-12)
    traj = simulate(model, eq.q + 0.01, [0.0], 5.0, 1e-4, method=method)
    period = zero_crossing_period(traj.t, traj.q[:, 0] - eq.q[0])
    assert period == pytest.approx(2 * np.pi * np.sqrt(m / k), rel=1e-5)


def test_two_dof_eigenproblem() -> None:
    """Two masses in series on vertical prismatic joints (the second relative to the first)."""
    m1, m2, k1, k2, c1 = 400.0, 40.0, 2.0e5, 1.6e5, 300.0
    b = TreeBuilder()
    b.add_body("lower", "world", "prismatic", axis=(0, 0, 1), mass=m1, inertia=(1, 1, 1),
               stiffness=k1, damping=c1)  # fmt: skip
    b.add_body("upper", "lower", "prismatic", axis=(0, 0, 1), mass=m2, inertia=(1, 1, 1),
               stiffness=k2)  # fmt: skip
    model = b.build()
    eq = static_equilibrium(model)
    res = modes(model, eq.q)
    # absolute coordinates x1 = q1, x2 = q1 + q2: M = diag(m1, m2), K = [[k1+k2, -k2], [-k2, k2]]
    Ma = np.diag([m1, m2])
    Ka = np.array([[k1 + k2, -k2], [-k2, k2]])
    Ca = np.array([[c1, 0.0], [0.0, 0.0]])
    A = np.block([[np.zeros((2, 2)), np.eye(2)],
                  [-np.linalg.solve(Ma, Ka), -np.linalg.solve(Ma, Ca)]])  # fmt: skip
    lam = np.linalg.eigvals(A)
    lam = lam[lam.imag > 0][np.argsort(np.abs(lam[lam.imag > 0]))]
    np.testing.assert_allclose(res.eigenvalues, lam, rtol=1e-7)
    # undamped closed form for the frequencies, to a damping-sized tolerance
    a, bb = (k1 + k2) / m1 + k2 / m2, k1 * k2 / (m1 * m2)
    w2 = np.array([a - np.sqrt(a * a - 4 * bb), a + np.sqrt(a * a - 4 * bb)]) / 2
    np.testing.assert_allclose(res.frequencies_hz, np.sqrt(w2) / (2 * np.pi), rtol=2e-3)
    # mode shapes in absolute coordinates: x2/x1 = (k1 + k2 − ω² m1)/k2
    for k in range(2):
        x1, x2 = res.shapes[0, k], res.shapes[0, k] + res.shapes[1, k]
        assert (x2 / x1).real == pytest.approx((k1 + k2 - w2[k] * m1) / k2, rel=5e-3)
    # low mode: both masses on the lower spring; high mode: the upper mass on its own spring
    assert res.dominant_joints(0)[0][0] == "lower" and res.dominant_joints(1)[0][0] == "upper"


def suspended_body(kz: float, kx: float, ky: float, c: float):
    """A box on a free joint, hanging level on four corner bushings to the world at its centre
    of mass height (so roll, pitch, bounce, surge, sway and yaw decouple)."""
    m, J, a, w = 1200.0, np.array([500.0, 1800.0, 2000.0]), 1.6, 0.9
    b = TreeBuilder()
    b.add_body("body", "world", "free", mass=m, inertia=J, translation=(10.0, -3.0, 1.0))
    for sx in (1, -1):
        for sy in (1, -1):
            corner = (sx * a, sy * w, 0.0)
            b.add_bushing(f"corner_{sx}{sy}", "world", np.add(corner, (10.0, -3.0, 1.0)), "body",
                          corner, (kx, ky, kz), (c, c, c))  # fmt: skip
    return b.build(), m, J, a, w


def test_spring_suspended_rigid_body_eigenfrequencies() -> None:
    kz, kx, ky, c = 4.0e4, 1.0e4, 2.0e4, 200.0
    model, m, J, a, w = suspended_body(kz, kx, ky, c)
    eq = static_equilibrium(model)
    assert eq.max_acceleration <= 1e-9
    assert eq.q[2] == pytest.approx(-m * G / (4 * kz), rel=1e-9)  # the sag
    res = modes(model, eq.q)
    omega2 = {
        "surge": 4 * kx / m, "sway": 4 * ky / m, "bounce": 4 * kz / m,
        "roll": 4 * kz * w**2 / J[0], "pitch": 4 * kz * a**2 / J[1],
        "yaw": 4 * (kx * w**2 + ky * a**2) / J[2],
    }  # fmt: skip
    crad = {"surge": 4 * c / m, "sway": 4 * c / m, "bounce": 4 * c / m,
            "roll": 4 * c * w**2 / J[0], "pitch": 4 * c * a**2 / J[1],
            "yaw": 4 * c * (w**2 + a**2) / J[2]}  # fmt: skip
    expected = sorted((np.sqrt(omega2[n]) / (2 * np.pi), crad[n] / (2 * np.sqrt(omega2[n])))
                      for n in omega2)  # fmt: skip
    assert len(res.frequencies_hz) == 6
    np.testing.assert_allclose(res.frequencies_hz, [f for f, _ in expected], rtol=1e-7)
    np.testing.assert_allclose(res.damping_ratios, [z for _, z in expected], rtol=1e-6)


def test_truck_equilibrium_and_labelled_modes() -> None:
    truck = tractor_semitrailer()
    eq = static_equilibrium(truck)
    qdd = forward_dynamics(truck, eq.q, np.zeros(truck.nv))
    assert np.abs(qdd).max() <= 1e-9
    rest = forward_kinematics(truck, truck.rest_q()).position
    loaded = forward_kinematics(truck, eq.q).position
    sag = rest[:, 2] - loaded[:, 2]
    assert sag[truck.body_index("payload_rear")] > 1e-3  # it is preloaded, not at design height
    # a simulation started there stays there
    traj = simulate(truck, eq.q, np.zeros(truck.nv), 1.0, 1e-3, method="euler", every=1000)
    assert np.abs(traj.q[-1] - eq.q).max() < 1e-10
    res = modes(truck, eq.q)
    assert np.all(np.diff(res.frequencies_hz) >= 0)
    assert np.all((res.damping_ratios > 0) & (res.damping_ratios < 1))
    # the cabin on its mounts has modes dominated by the cabin joint
    assert any(lbl.startswith("cabin") for lbl in res.labels)
    assert all(lbl for lbl in res.labels)
    np.testing.assert_allclose(res.energy_shares.sum(axis=1), 1.0)


def test_gyroscope_linearised_about_its_spin() -> None:
    """A spinning rotor in a spring-restrained pitch/yaw gimbal, linearised about steady spin:
    nutation and precession at ω± = (√(H² + 4Ak) ± H) / 2A, H = C Ω (no gravity)."""
    A_g, C, A_r, k, spin = 0.3, 0.8, 0.5, 40.0, 30.0
    b = TreeBuilder(gravity=(0.0, 0.0, 0.0))
    b.add_body("gimbal", "world", "pitch_yaw", mass=2.0, inertia=(0.4, A_g, A_g), stiffness=k)
    b.add_body("rotor", "gimbal", "revolute", axis=(1.0, 0.0, 0.0), mass=5.0,
               inertia=(C, A_r, A_r))  # fmt: skip
    model = b.build()
    A, H = A_g + A_r, C * spin
    expected = np.sort([(np.sqrt(H * H + 4 * A * k) + s * H) / (2 * A) for s in (-1, 1)])
    res = modes(model, np.zeros(3), [0.0, 0.0, spin])
    np.testing.assert_allclose(res.frequencies_hz, expected / (2 * np.pi), rtol=1e-7)
    # without spin both are √(k/A)
    still = modes(model, np.zeros(3))
    np.testing.assert_allclose(still.frequencies_hz, np.sqrt(k / A) / (2 * np.pi), rtol=1e-7)


def test_a_controller_at_every_step_equals_the_joint_spring_it_imitates() -> None:
    """Zero-order hold at every step of semi-implicit Euler (forces evaluated at the step's
    start) makes a PD controller identical to the joint spring/damper with the same gains."""
    k, c, target = 300.0, 4.0, 0.3

    def pendulum(spring: bool):
        b = TreeBuilder()
        sd = {"stiffness": k, "damping": c, "q_rest": [target]} if spring else {}
        b.add_body("arm", "world", "revolute", axis=(0.0, 1.0, 0.0), mass=2.0, com=(0, 0, -0.5),
                   inertia=(0.01, 0.01, 0.01), **sd)  # fmt: skip
        return b.build()

    calls = []

    def pd(t: float, q: np.ndarray, v: np.ndarray):
        calls.append(t)
        return -k * (q - target) - c * v, None

    sprung = simulate(pendulum(True), [0.0], [0.0], 2.0, 1e-3, method="euler", every=10)
    controlled = simulate(pendulum(False), [0.0], [0.0], 2.0, 1e-3, method="euler", every=10,
                          controller=pd, control_every=1)  # fmt: skip
    assert len(calls) == 2000 and calls[1] == pytest.approx(1e-3)
    np.testing.assert_allclose(controlled.q, sprung.q, rtol=0, atol=1e-12)
    assert abs(sprung.q[-1, 0] - target) < 0.05  # it did swing over to the target
    # a slower controller (every 10 ms) is a different, still stable, closed loop
    slow = simulate(pendulum(False), [0.0], [0.0], 2.0, 1e-3, method="euler", every=10,
                    controller=pd, control_every=10)  # fmt: skip
    assert 1e-6 < np.abs(slow.q - sprung.q).max() < 0.1
    # control periods need not line up with the outputs, nor divide the run
    odd = simulate(pendulum(False), [0.0], [0.0], 2.0, 1e-3, method="euler", every=10,
                   controller=pd, control_every=7)  # fmt: skip
    assert odd.q.shape == sprung.q.shape and 1e-6 < np.abs(odd.q - sprung.q).max() < 0.1
    with pytest.raises(ValueError, match="control_every must be a positive integer, got 0"):
        simulate(pendulum(False), [0.0], [0.0], 2.0, 1e-3, controller=pd, control_every=0)
    with pytest.raises(ValueError, match=r"the controller must return \(tau, fext\), got 1.0"):
        simulate(pendulum(False), [0.0], [0.0], 2.0, 1e-3, controller=lambda t, q, v: 1.0,
                 control_every=10)  # fmt: skip
    with pytest.raises(ValueError, match="control_every needs a controller"):
        simulate(pendulum(False), [0.0], [0.0], 2.0, 1e-3, control_every=10)
