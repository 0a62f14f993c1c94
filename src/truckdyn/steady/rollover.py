"""Static rollover threshold (SRT), wheel lift-off and the tilt-table variant.

SRT (docs/standards.md, PBS): the steady lateral acceleration (in g) at which the combination
loses its stable equilibrium — the roll stiffness left once the inner wheels have lifted is
exhausted, the load transfer ratio of the unit that rolls over at 1. Every force law of the
steady vehicle (:mod:`truckdyn.steady.vehicle`) is piecewise linear and its loads are linear
in a_y, so the equilibrium path is piecewise linear: it is followed exactly from the static
state, kink to kink (a wheel lifting, a bump stop or a coupling's lash taken up), until the
tangent stiffness is no longer positive definite. An axle's lift-off is the kink at which its
inner wheels (left, in the left turn) leave the ground. A small snap-through (a top-heavy
unit taking up its coupling's lash) is followed by one Newton solve.

Tilt table (SAE J2180, ISO 16333): gravity tilted by θ — g sin θ along the vehicle's −y,
g cos θ vertical — raised until no stable equilibrium exists (steady-state solves, the step
halved at each failure down to the tolerance); SRT ≈ tan θ (valid below about 0.5 g).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from truckdyn.chassis import kernel
from truckdyn.constants import G
from truckdyn.describe.vehicle import Combination
from truckdyn.multibody.cholesky import positive_definite_solve
from truckdyn.steady.results import SteadyResult, result_of
from truckdyn.steady.solve import SteadyStateError, equilibrium
from truckdyn.steady.vehicle import SteadyVehicle


@dataclass
class RampPoint:
    """One stable equilibrium of a ramp: the ramp parameter and the vehicle's DOFs."""

    s: float
    q: np.ndarray


@dataclass
class Ramp:
    """A ramp to the loss of equilibrium: ``limit`` the last stable parameter, ``lift_off``
    the parameter at each axle's lift-off (None if it did not lift), ``points`` the path."""

    limit: float
    lift_off: list[float | None]
    points: list[RampPoint] = field(default_factory=list)


def _inner_load(vehicle: SteadyVehicle, q: np.ndarray) -> np.ndarray:
    """Load (N) on the inner (left) wheels of every axle."""
    f, _ = vehicle.forces(q)
    return np.array([f[ref.tyres][ref.tyre_y > 0].sum() for ref in vehicle.axles])


def ramp_to_rollover(
    vehicle: SteadyVehicle,
    loads: Callable[[float], tuple[float, float]],
    step: float,
    tol: float,
    s_max: float,
) -> Ramp:
    """Raise the parameter s from 0 (``loads(s)`` = (a_y, g_v) in m/s²) until no stable
    equilibrium exists; bisect each lift-off and the loss to ``tol``."""
    lifted_at = 1e-9 * vehicle.weight

    def solve(s: float, q0: np.ndarray) -> np.ndarray | None:
        try:
            return equilibrium(vehicle, *loads(s), q0=q0)
        except SteadyStateError:
            return None

    s, q = 0.0, np.zeros(vehicle.n)
    lift: list[float | None] = [None] * len(vehicle.axles)
    points = [RampPoint(0.0, q)]
    while step >= tol and s + step <= s_max:
        q_new = solve(s + step, q)
        if q_new is None:
            step *= 0.5
            continue
        inner = _inner_load(vehicle, q_new)
        for k in np.nonzero(inner <= lifted_at)[0]:
            if lift[k] is not None:
                continue
            lo, hi, q_lo = s, s + step, q
            while hi - lo > tol:
                mid = 0.5 * (lo + hi)
                q_mid = solve(mid, q_lo)
                if q_mid is not None and _inner_load(vehicle, q_mid)[k] > lifted_at:
                    lo, q_lo = mid, q_mid
                else:
                    hi = mid
            lift[k] = hi
        s, q = s + step, q_new
        points.append(RampPoint(s, q))
    return Ramp(s, lift, points)


SNAP = 0.05
"""m or rad: the largest change of any DOF accepted as a snap-through onto another stable
branch; a larger jump (or none) is the loss of equilibrium."""


def trace_turn(vehicle: SteadyVehicle, s_max: float = 2.0, max_kinks: int = 5000) -> Ramp:
    """Follow the steady turn's equilibrium exactly in s = a_y / g from the static state
    to the loss of stability (or ``s_max``); see the module docstring."""
    K, F_static = vehicle.system(0.0)
    rhs = G * (vehicle.system(1.0)[1] - F_static)  # the loads per unit s
    laws = [e.law for e in vehicle.elements]
    A = vehicle.A
    q, s = np.zeros(vehicle.n), 0.0
    delta = A @ q
    branch = np.array([kernel.spring_branch(w.comp, d) for w, d in zip(laws, delta, strict=True)])
    last = np.array([w.comp.size - 2 for w in laws])
    lift: list[float | None] = [None] * len(vehicle.axles)
    points = [RampPoint(0.0, q)]
    for _ in range(max_kinks):
        for _fix in range(len(laws) + 1):  # at a breakpoint, take the piece ahead
            k = np.array(
                [
                    (w.force[j + 1] - w.force[j]) / (w.comp[j + 1] - w.comp[j])
                    for w, j in zip(laws, branch, strict=True)
                ]
            )
            J = K + A.T @ (k[:, None] * A)
            v = positive_definite_solve(J, rhs)
            stable = v is not None
            if not stable:
                break
            rate = A @ v
            edge = [(w.comp[j], w.comp[j + 1]) for w, j in zip(laws, branch, strict=True)]
            lo = np.array([e[0] for e in edge])
            hi = np.array([e[1] for e in edge])
            tol = 1e-12 * (1.0 + np.abs(delta))
            down = (rate < 0) & (delta <= lo + tol) & (branch > 0)
            up = (rate > 0) & (delta >= hi - tol) & (branch < last)
            if not (down.any() or up.any()):
                break
            branch = branch - down + up
        if not stable:
            try:
                q_new = equilibrium(vehicle, (s + 1e-4) * G, G, q)
            except SteadyStateError:
                break
            if np.max(np.abs(q_new - q)) > SNAP:
                break
            q, s = q_new, s + 1e-4
            delta = A @ q
            branch = np.array(
                [kernel.spring_branch(w.comp, d) for w, d in zip(laws, delta, strict=True)]
            )
        else:
            with np.errstate(divide="ignore", invalid="ignore"):
                room = np.where(
                    rate > 0, (hi - delta) / rate, np.where(rate < 0, (lo - delta) / rate, np.inf)
                )
            room[((rate > 0) & (branch == last)) | ((rate < 0) & (branch == 0))] = np.inf
            room = np.maximum(room, 0.0)
            ds = min(float(room.min()), s_max - s)
            q, s = q + ds * v, s + ds
            delta = A @ q
            hit = room <= ds * (1.0 + 1e-9) + 1e-15
            branch = branch + np.where(hit, np.sign(rate).astype(int), 0)
            branch = np.clip(branch, 0, last)
        points.append(RampPoint(s, q))
        for i, ref in enumerate(vehicle.axles):
            inner = [t for t, y in zip(ref.tyres, ref.tyre_y, strict=True) if y > 0]
            if lift[i] is None and all(branch[t] == 0 for t in inner):
                lift[i] = s
        if s >= s_max:
            break
    return Ramp(s, lift, points)


@dataclass
class RolloverResult:
    """SRT (g), each axle's lift-off a_y (g; None: still on the ground at rollover), the
    tilt-table angle (deg), and the ramp of the steady turn (for plots)."""

    srt_g: float
    lift_off: list[tuple[str, str, float | None]]
    tilt_table_deg: float | None
    ramp: Ramp
    vehicle: SteadyVehicle

    def results(self, n: int = 40) -> list[SteadyResult]:
        """Steady results along the turn's ramp (every kink, thinned to about ``n``)."""
        pts = self.ramp.points
        keep = [*pts[:: max(1, len(pts) // n)], pts[-1]]
        return [result_of(self.vehicle, p.q, p.s * G) for p in keep]

    def to_dict(self) -> dict:
        """The JSON form of ``truckdyn srt``."""
        return {
            "srt_g": self.srt_g,
            "lift_off": [{"unit": u, "axle": a, "ay_g": v} for u, a, v in self.lift_off],
            "tilt_table_deg": self.tilt_table_deg,
        }


def rollover_threshold(
    c: Combination,
    *,
    tilt_table: bool = True,
    step_g: float = 0.02,
    tol_g: float = 2e-4,
    compiled: SteadyVehicle | None = None,
) -> RolloverResult:
    """Static rollover threshold of ``c`` in a left turn, with each axle's lift-off and
    (``tilt_table``) the tilt-table angle; a_y resolved to ``tol_g`` (g), the tilt angle to
    the same in radians."""
    if not (step_g > 0.0 and tol_g > 0.0):
        raise ValueError("step_g and tol_g must be positive")
    vehicle = compiled or SteadyVehicle(c)
    turn = trace_turn(vehicle)
    names = [(c.units[ref.unit].name, ref.axle.name) for ref in vehicle.axles]
    tilt = None
    if tilt_table:
        t = ramp_to_rollover(
            vehicle,
            lambda th: (G * math.sin(th), G * math.cos(th)),
            step_g,
            tol_g,
            s_max=math.radians(80.0),
        )
        tilt = math.degrees(t.limit)
    return RolloverResult(
        turn.limit,
        [(u, a, v) for (u, a), v in zip(names, turn.lift_off, strict=True)],
        tilt,
        turn,
        vehicle,
    )
