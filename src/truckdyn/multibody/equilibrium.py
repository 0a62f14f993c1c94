"""Static equilibrium: the coordinates at which the tree rests under gravity, its force elements
and given loads, so that every simulation can start preloaded instead of dropping."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from .dynamics import element_forces, forward_dynamics_kernel, kinematics, rnea_passes
from .joints import integrate_q
from .model import Data, Model, ModelArrays


@njit(cache=True, error_model="numpy")
def static_residual(m: ModelArrays, d: Data, q: np.ndarray, tau: np.ndarray, fext: np.ndarray,
                    out: np.ndarray) -> None:  # fmt: skip
    """Generalised-force imbalance at rest [N, N·m]: gravity minus force elements and loads
    (zero at an equilibrium)."""
    d.qdd[:] = 0.0
    kinematics(m, d, q, d.qdd)
    d.tau[:] = tau
    d.fext[:, :] = fext
    element_forces(m, d, q, d.qdd, d.tau, d.fext)
    rnea_passes(m, d, d.qdd, d.fext, out)
    for a in range(out.shape[0]):
        out[a] -= d.tau[a]


@dataclass(frozen=True)
class Equilibrium:
    """Result of :func:`static_equilibrium`: coordinates ``q``, the largest remaining joint
    acceleration at rest ``max_acceleration`` [m/s² or rad/s²] and Newton ``iterations``."""

    q: np.ndarray
    max_acceleration: float
    iterations: int


def static_equilibrium(model: Model, q0: object | None = None, *, tau: object | None = None,
                       fext: object | None = None, tol: float = 1e-9,
                       max_iterations: int = 50) -> Equilibrium:  # fmt: skip
    """Newton iteration from ``q0`` (default: the springs' rest coordinates) to the coordinates
    where all joint accelerations at rest are below ``tol``. Coordinates nothing resists (a wheel
    spin, a vehicle's position on a frictionless world) keep their start values (minimum-norm
    steps). Raises RuntimeError when it does not converge."""
    m, d = model.arrays, model.new_data()
    nv = model.nv
    q = model.rest_q() if q0 is None else model.check_q(q0).copy()
    tau_a, fext_a = model.check_tau(tau), model.check_fext(fext)
    zero_v = np.zeros(nv)
    r, rp, rm, qt = np.empty(nv), np.empty(nv), np.empty(nv), np.empty(model.nq)
    qdd = np.empty(nv)
    J = np.empty((nv, nv))

    def accel(x: np.ndarray) -> float:
        forward_dynamics_kernel(m, d, x, zero_v, tau_a, fext_a, qdd)
        return float(np.abs(qdd).max()) if nv else 0.0

    def residual_norm(x: np.ndarray) -> float:
        static_residual(m, d, x, tau_a, fext_a, r)
        return float(np.linalg.norm(r))

    e = np.zeros(nv)
    for it in range(max_iterations + 1):
        worst = accel(q)
        if worst <= tol:
            return Equilibrium(q, worst, it)
        if it == max_iterations:
            break
        for k in range(nv):  # central-difference stiffness ∂r/∂δ
            e[k] = h = 1e-6
            integrate_q(m.jtype, m.iq, m.iv, q, e, 1.0, qt)
            static_residual(m, d, qt, tau_a, fext_a, rp)
            integrate_q(m.jtype, m.iq, m.iv, q, e, -1.0, qt)
            static_residual(m, d, qt, tau_a, fext_a, rm)
            J[:, k] = (rp - rm) / (2.0 * h)
            e[k] = 0.0
        norm0 = residual_norm(q)
        step = np.linalg.lstsq(J, -r, rcond=1e-12)[0]
        for _ in range(30):  # backtrack until the imbalance falls
            integrate_q(m.jtype, m.iq, m.iv, q, step, 1.0, qt)
            if residual_norm(qt) < norm0:
                break
            step *= 0.5
        else:
            break
        q = qt.copy()
    raise RuntimeError(
        f"static equilibrium not found: joint accelerations at rest still {worst:.3g} "
        f"(tolerance {tol:g}) after {it} Newton iterations; check that force elements hold "
        "every loaded coordinate"
    )
