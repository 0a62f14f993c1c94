"""The steady vehicle's stable equilibrium: Newton's method on its energy, and the ramp to a_y."""

from __future__ import annotations

import math

import numpy as np

from truckdyn.constants import G
from truckdyn.describe.vehicle import Combination
from truckdyn.multibody.cholesky import positive_definite_solve

from .results import SteadyResult, result_of
from .vehicle import SteadyVehicle

MAX_STEP = 0.01
"""m or rad: the largest change of any DOF in one Newton step (a trust region: the lash of
a coupling or a lifted wheel can make the tangent system nearly singular)."""

RAMP_STEP = 0.05 * G
"""m/s², the a_y step of the continuation that reaches a steady state from the static one."""


class SteadyStateError(RuntimeError):
    """No stable equilibrium at the requested lateral acceleration (the vehicle rolls over,
    or the Newton iteration could not settle); the message says which."""


def equilibrium(
    vehicle: SteadyVehicle,
    ay: float,
    gv: float = G,
    q0: np.ndarray | None = None,
    max_iter: int = 300,
) -> np.ndarray:
    """The stable equilibrium of ``vehicle`` at lateral acceleration ``ay`` (m/s²) and
    vertical gravity ``gv`` (m/s², G in a steady turn, G cos θ on a tilt table), by Newton's
    method from ``q0`` (None: the static state, which is returned as it is at a_y = 0).

    The step is limited to :data:`MAX_STEP` and backtracked on the energy, with the
    magnitude of the curvature where the tangent stiffness is not positive definite (a
    top-heavy unit in its coupling's lash). An equilibrium is accepted only where the tangent
    stiffness is positive definite: :class:`SteadyStateError` if there is none (rollover)
    or the iteration does not settle."""
    K, F = vehicle.system(ay, gv)
    A, n = vehicle.A, vehicle.n
    tol = 1e-9 * vehicle.weight
    if (
        q0 is None
        and ay == 0.0
        and gv == G
        and np.max(np.abs(F - A.T @ vehicle.forces(np.zeros(n))[0])) <= tol
    ):
        # the design state itself (a top-heavy unit in coupling lash may hold it only
        # as an unstable equilibrium, leaning either way at the slightest a_y)
        return np.zeros(n)
    q = np.zeros(n) if q0 is None else q0.copy()
    for _ in range(max_iter):
        f, k = vehicle.forces(q)
        r = F - K @ q - A.T @ f
        J = K + A.T @ (k[:, None] * A)
        dq = positive_definite_solve(J, r)
        if dq is not None and np.max(np.abs(r)) <= tol:
            return q
        if dq is None:  # not convex here: descend the energy with the curvature's magnitude
            lam, V = np.linalg.eigh(J)
            dq = V @ ((V.T @ r) / np.maximum(np.abs(lam), 1.0))
        dq *= min(1.0, MAX_STEP / max(np.max(np.abs(dq)), 1e-300))
        q = _descend(vehicle, q, dq, r, ay, gv)
        if not np.all(np.isfinite(q)) or np.max(np.abs(q)) > 1.0:
            break
    raise SteadyStateError(
        f"no stable equilibrium at a_y = {ay / G:.4f} g (g_z = {gv:.3f} m/s²): "
        "the combination rolls over (its roll stiffness is exhausted)"
    )


def _descend(vehicle: SteadyVehicle, q, dq, r, ay, gv):
    """Backtrack along ``dq`` until the energy falls enough (Armijo)."""
    e0 = vehicle.energy(q, ay, gv)
    slope = -float(r @ dq)
    t = 1.0
    for _ in range(30):
        qn = q + t * dq
        if vehicle.energy(qn, ay, gv) <= e0 + 1e-4 * t * slope:
            return qn
        t *= 0.5
    return q + t * dq


def ramp(vehicle: SteadyVehicle, ay: float, gv: float = G) -> np.ndarray:
    """The equilibrium at ``ay``, reached from the static state in steps of
    :data:`RAMP_STEP` (each Newton solve starts from the last equilibrium)."""
    q = None
    n = max(1, math.ceil(abs(ay) / RAMP_STEP))
    for a in np.linspace(0.0, ay, n + 1)[1:]:
        q = equilibrium(vehicle, float(a), gv, q)
    return q


def steady_state(
    c: Combination,
    ay: float | None = None,
    *,
    radius: float | None = None,
    speed: float | None = None,
    compiled: SteadyVehicle | None = None,
) -> SteadyResult:
    """Equilibrium of ``c`` in a steady turn at lateral acceleration ``ay`` (m/s², positive
    left), or at ``speed`` (m/s) on ``radius`` (m, positive left): a_y = v²/R. ``compiled``:
    ``c`` as a :class:`~truckdyn.steady.vehicle.SteadyVehicle` already (to reuse it)."""
    if (ay is None) == (radius is None or speed is None):
        raise ValueError("give either ay, or radius and speed")
    if ay is None:
        if radius == 0.0:
            raise ValueError("radius: must not be zero")
        ay = speed**2 / radius
    if not math.isfinite(ay):
        raise ValueError(f"ay: must be finite, got {ay}")
    vehicle = compiled or SteadyVehicle(c)
    return result_of(vehicle, ramp(vehicle, ay), ay)
