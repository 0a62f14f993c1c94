"""Static rollover threshold (SRT), wheel lift-off and the tilt-table variant.

SRT (STANDARDS.md, PBS): the steady lateral acceleration (in g) at which the combination
loses its stable equilibrium — the roll stiffness left once the inner wheels have lifted is
exhausted, the load transfer ratio of the unit that rolls over at 1. Found by raising a_y
from the static state (each step a steady-state solve, :mod:`truckdyn.steady.model`) and
halving the step whenever no stable equilibrium exists, down to ``tol_g``. An axle's
lift-off is the a_y at which its inner wheels (left, in the left turn) carry no load, found
by bisection to the same tolerance.

Tilt table (SAE J2180, ISO 16333): the same with gravity tilted by θ — g sin θ along the
vehicle's −y, g cos θ vertical — raised until equilibrium is lost; SRT ≈ tan θ (valid
below about 0.5 g).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from truckdyn.spec.statics import G
from truckdyn.spec.vehicle import Combination
from truckdyn.steady.model import SteadyModel, SteadyResult, SteadyStateError, result_of


@dataclass
class RampPoint:
    """One stable equilibrium of a ramp: the ramp parameter and its result (roll at the
    chassis ends, tyre loads)."""

    s: float
    result: SteadyResult


@dataclass
class Ramp:
    """A ramp to the loss of equilibrium: ``limit`` the last stable parameter, ``lift_off``
    the parameter at each axle's lift-off (None if it did not lift), ``points`` the path."""

    limit: float
    lift_off: list[float | None]
    points: list[RampPoint] = field(default_factory=list)


def _inner_load(model: SteadyModel, q: np.ndarray) -> np.ndarray:
    """Load (N) on the inner (left) wheels of every axle."""
    f, _ = model.forces(q)
    return np.array([f[ref.tyres][ref.tyre_y > 0].sum() for ref in model.axles])


def ramp_to_rollover(model: SteadyModel, loads: Callable[[float], tuple[float, float]],
                     step: float, tol: float, s_max: float) -> Ramp:
    """Raise the parameter s from 0 (``loads(s)`` = (a_y, g_v) in m/s²) until no stable
    equilibrium exists; bisect each lift-off and the loss to ``tol``."""
    lifted_at = 1e-9 * model.weight

    def solve(s: float, q0: np.ndarray) -> np.ndarray | None:
        try:
            return model.solve(*loads(s), q0=q0)
        except SteadyStateError:
            return None

    s, q = 0.0, np.zeros(model.n)
    lift: list[float | None] = [None] * len(model.axles)
    points = [RampPoint(0.0, result_of(model, q, *loads(0.0), fields=False))]
    while step >= tol and s + step <= s_max:
        q_new = solve(s + step, q)
        if q_new is None:
            step *= 0.5
            continue
        inner = _inner_load(model, q_new)
        for k in np.nonzero(inner <= lifted_at)[0]:
            if lift[k] is not None:
                continue
            lo, hi, q_lo = s, s + step, q
            while hi - lo > tol:
                mid = 0.5 * (lo + hi)
                q_mid = solve(mid, q_lo)
                if q_mid is not None and _inner_load(model, q_mid)[k] > lifted_at:
                    lo, q_lo = mid, q_mid
                else:
                    hi = mid
            lift[k] = hi
        s, q = s + step, q_new
        points.append(RampPoint(s, result_of(model, q, *loads(s), fields=False)))
    return Ramp(s, lift, points)


@dataclass
class RolloverResult:
    """SRT (g), each axle's lift-off a_y (g; None: still on the ground at rollover), the
    tilt-table angle (deg), and the ramp of the steady turn (for plots)."""

    srt_g: float
    lift_off: list[tuple[str, str, float | None]]
    tilt_table_deg: float | None
    ramp: Ramp
    model: SteadyModel

    def to_dict(self) -> dict:
        """The JSON form of ``truckdyn srt``."""
        return {
            "srt_g": self.srt_g,
            "lift_off": [{"unit": u, "axle": a, "ay_g": v} for u, a, v in self.lift_off],
            "tilt_table_deg": self.tilt_table_deg,
        }


def rollover_threshold(c: Combination, *, tilt_table: bool = True, step_g: float = 0.02,
                       tol_g: float = 2e-4, model: SteadyModel | None = None) -> RolloverResult:
    """Static rollover threshold of ``c`` in a left turn, with each axle's lift-off and
    (``tilt_table``) the tilt-table angle; a_y resolved to ``tol_g`` (g), the tilt angle to
    the same in radians."""
    if not (step_g > 0.0 and tol_g > 0.0):
        raise ValueError("step_g and tol_g must be positive")
    model = model or SteadyModel(c)
    turn = ramp_to_rollover(model, lambda s: (s * G, G), step_g, tol_g, s_max=2.0)
    names = [(c.units[ref.unit].name, ref.axle.name) for ref in model.axles]
    tilt = None
    if tilt_table:
        t = ramp_to_rollover(model, lambda th: (G * math.sin(th), G * math.cos(th)),
                             step_g, tol_g, s_max=math.radians(80.0))
        tilt = math.degrees(t.limit)
    return RolloverResult(turn.limit, [(u, a, v) for (u, a), v in zip(names, turn.lift_off,
                                                                      strict=True)],
                          tilt, turn, model)
