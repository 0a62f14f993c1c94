"""Static equilibrium: the coordinates at which the tree rests under gravity, its force elements
and given loads, so that every simulation can start preloaded instead of dropping."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .joints import integrate_q
from .model import Model
from .system import Dynamics, TreeDynamics


@dataclass(frozen=True)
class Equilibrium:
    """Result of :func:`static_equilibrium`: coordinates ``q``, the largest remaining joint
    acceleration at rest ``max_acceleration`` [m/s² or rad/s²] and Newton ``iterations``."""

    q: np.ndarray
    max_acceleration: float
    iterations: int


def static_equilibrium(model: Model, q0: object | None = None, *, tau: object | None = None,
                       fext: object | None = None, tol: float = 1e-9,
                       max_iterations: int = 50, system: Dynamics | None = None
                       ) -> Equilibrium:  # fmt: skip
    """Newton iteration from ``q0`` (default: the springs' rest coordinates) to the coordinates
    where all joint accelerations at rest are below ``tol``. Coordinates nothing resists (a wheel
    spin, a vehicle's position on a frictionless world) keep their start values (minimum-norm
    steps). ``system`` replaces the plain tree (and its ``tau``, ``fext``) by one with more
    force elements, e.g. a vehicle. Raises RuntimeError when it does not converge."""
    if system is None:
        system = TreeDynamics(model, tau, fext)
    elif tau is not None or fext is not None:
        raise ValueError("give tau and fext to the system, not beside it")
    m = model.arrays
    nv = model.nv
    q = model.rest_q() if q0 is None else model.check_q(q0).copy()
    zero_v = np.zeros(nv)
    r, rp, rm, qt = np.empty(nv), np.empty(nv), np.empty(nv), np.empty(model.nq)
    qdd = np.empty(nv)
    J = np.empty((nv, nv))

    def accel(x: np.ndarray) -> float:
        system.accelerations(x, zero_v, qdd)
        return float(np.abs(qdd).max()) if nv else 0.0

    def residual_norm(x: np.ndarray) -> float:
        system.residual(x, r)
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
            system.residual(qt, rp)
            integrate_q(m.jtype, m.iq, m.iv, q, e, -1.0, qt)
            system.residual(qt, rm)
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
