"""The compiled entry points: one call evaluates every tyre of a vehicle, whatever its model.

Each parameter row has a ``kind`` (:data:`KIND_MF`, :data:`KIND_LINEAR`, :data:`KIND_FIALA`)
and is evaluated by that model's point function; all write the same output columns
(:data:`truckdyn.tyres.mf.OUT_NAMES`).

Transient (:func:`transient_step`): each tyre carries the contact-patch deflections
(u, v) [m] as its state, obeying the first-order relaxation equations in deflection form

    du/dt = −Vsx − |Vx|·u/σκ,        dv/dt = Vsy − |Vx|·v/σα,

and the steady-state model is evaluated at κ' = u/σκ, tan α' = v/σα. At constant speed this
is the usual σ/|Vx|·dκ'/dt + κ' = κ; no slip is ever divided by the speed, so a tyre at rest
(Vx = 0) is a spring of stiffness Kxκ/σκ (Kyα/σα) with finite force, and a vehicle starts
from rest without a singularity. The equations are integrated exactly over a step (linear
with constant coefficients), so any step size is stable. Below VXLOW a damping term is added,
κ'' = κ' − τ·w·Vsx/σκ and tan α'' = tan α' + τ·w·Vsy/σα, with w = ½(1 + cos(π|Vx|/VXLOW)):
a damper of coefficient τ times the contact stiffness, which stops a braked vehicle on a slope
without oscillation; at rest du/dt = −Vsx, so it holds without creep. Below VXLOW, too, the
forces and moments at zero slip (ply-steer, conicity, rolling resistance: effects of rolling)
fade out with the same weight w, F = F(κ'', α'') − w·F(0, 0), so a tyre at rest is a spring
and damper about its undeflected state and a parked vehicle stands still.

The deflections are the carcass's, and the carcass cannot be strained beyond the friction
limit: there the contact patch slides. Below VXLOW each deflection is held within
σ·s_lim / w, where s_lim = μ·Fz / K (K = Kxκ, Kyα at zero slip: :func:`slip_limits`) is the
slip at which the linear spring would carry the whole friction force. Above VXLOW the state
is the textbook one, κ' may be the locked wheel's −1 (a stretch of σκ). Without the limit that
stretch was kept as the vehicle stopped, and unwinding it pushed a truck braked to a stop
backwards at 1.1 m/s; with it the carcass springs back by its own deflection, σκ·s_lim
(about 1.5 cm).

Numba's on-disk cache of these entry points is keyed on this file only: after editing
``mf.py``, ``simple.py`` or ``vertical.py``, delete ``__pycache__/kernel.*.nb*`` (or touch this
file), or the old compiled code keeps running. A fresh clone (CI) always compiles anew.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .mf import FX, FY, FZ_USED, KXK, KYA, MUX, MUY, MX, MY, MZ, N_OUT, mf_point
from .params import KIND_FIALA, KIND_LINEAR, KIND_MF, P
from .simple import simple_point
from .vertical import pressure_ratio, relaxation_lengths

__all__ = [
    "KIND_FIALA",
    "KIND_LINEAR",
    "KIND_MF",
    "relax",
    "slip_limits",
    "state_forces",
    "steady",
    "transient_step",
]


@njit(cache=True, inline="always")
def _point(q, kind, version, flags, fz, kappa, alpha, gamma, vx, pressure, mu, out):
    if kind == KIND_MF:
        mf_point(q, version, flags, fz, kappa, alpha, gamma, vx, pressure, mu, out)
    else:
        simple_point(q, kind, fz, kappa, alpha, vx, mu, out)


@njit(cache=True)
def steady(params, kind, version, flags, tyre, fz, kappa, alpha, gamma, vx, pressure, mu, out):
    """Steady state of every point ``i`` with parameter row ``tyre[i]`` into ``out[i, :]``."""
    for i in range(fz.shape[0]):
        k = tyre[i]
        _point(
            params[k],
            kind[k],
            version[k],
            flags[k],
            fz[i],
            kappa[i],
            alpha[i],
            gamma[i],
            vx[i],
            pressure[i],
            mu[i],
            out[i],
        )


@njit(cache=True, inline="always")
def low_speed_weight(q, speed: float) -> float:
    """w = ½(1 + cos(π|Vx|/VXLOW)) below VXLOW, else 0 (see the module docstring)."""
    if speed < q[P.VXLOW]:
        return 0.5 * (1.0 + math.cos(math.pi * speed / q[P.VXLOW]))
    return 0.0


@njit(cache=True, inline="always")
def slip_limits(out) -> tuple:
    """(s_lim,x, s_lim,y): the slips μ·Fz/K at which the linear carcass spring would carry the
    whole friction force, from a force evaluation's outputs ``out`` (:data:`N_OUT`); no limit
    (∞) where the tyre was off the ground or not yet evaluated (``out`` zero)."""
    fz = out[FZ_USED]
    if not fz > 0.0:
        return math.inf, math.inf
    sx = out[MUX] * fz / abs(out[KXK]) if out[KXK] != 0.0 else math.inf
    sy = out[MUY] * fz / abs(out[KYA]) if out[KYA] != 0.0 else math.inf
    return abs(sx), abs(sy)


@njit(cache=True, inline="always")
def relax(q, state, sx, sy, vx, vsx, vsy, dt, limit_x, limit_y):
    """Advance one tyre's deflection state ``state`` (2,) [m] by ``dt`` [s], exactly for
    coefficients held over the step (relaxation lengths ``sx``, ``sy`` [m]), then hold it
    within the sliding limit below VXLOW (``limit_x``, ``limit_y``: :func:`slip_limits` of
    the last evaluation); see the module docstring."""
    speed = abs(vx)
    for j, sigma, drive in ((0, sx, -vsx), (1, sy, vsy)):
        a = speed / sigma
        if a * dt > 1e-9:
            e = math.exp(-a * dt)
            state[j] = state[j] * e + drive * (1.0 - e) / a
        else:
            state[j] = state[j] * (1.0 - a * dt) + drive * dt
    w = low_speed_weight(q, speed)
    if w > 0.0:
        for j, sigma, limit in ((0, sx, limit_x), (1, sy, limit_y)):
            bound = sigma * limit / w
            state[j] = min(max(state[j], -bound), bound)


@njit(cache=True)
def state_forces(
    q, kind, version, flags, state, fz, vx, vsx, vsy, gamma, pressure, mu, tau_low, out, rest
):
    """One tyre's forces and moments (``out``, :data:`truckdyn.tyres.mf.OUT_NAMES`) from its
    deflection state ``state`` (2,) [m], with the low-speed terms; ``rest`` (N_OUT,) is
    scratch. Returns the relaxation lengths (σκ, σα) [m] at this load and the low-speed
    damper's rate against the longitudinal slip speed, −∂Fx/∂Vsx ≈ Kxκ·τ·w/σκ [N s/m] (0
    above VXLOW)."""
    dpi = pressure_ratio(q, version, pressure)
    sx, sy = relaxation_lengths(q, kind, version, max(fz, 0.0), gamma, dpi)
    return _relaxed_forces(
        q, kind, version, flags, state, fz, vx, vsx, vsy, gamma, pressure, mu, tau_low, sx, sy,
        out, rest,
    )  # fmt: skip


@njit(cache=True, inline="always")
def _relaxed_forces(
    q, kind, version, flags, state, fz, vx, vsx, vsy, gamma, pressure, mu, tau_low, sx, sy, out,
    rest,
):  # fmt: skip
    """:func:`state_forces` at the relaxation lengths ``sx``, ``sy`` [m] of this load."""
    w = low_speed_weight(q, abs(vx))
    damp = tau_low * w
    kappa = (state[0] - damp * vsx) / sx
    alpha = math.atan((state[1] + damp * vsy) / sy)
    _point(q, kind, version, flags, fz, kappa, alpha, gamma, vx, pressure, mu, out)
    if w > 0.0:
        _point(q, kind, version, flags, fz, 0.0, 0.0, gamma, vx, pressure, mu, rest)
        for j in (FX, FY, MZ, MX, MY):
            out[j] -= w * rest[j]
    return sx, sy, abs(out[KXK]) * damp / sx


@njit(cache=True)
def transient_step(
    params, kind, version, flags, state, fz, vx, vsx, vsy, gamma, pressure, mu, dt, tau_low, out
):
    """Advance every tyre's deflection state (n, 2) by ``dt`` [s] and write its forces.

    Per tyre: ``fz`` [N], ``vx`` [m/s] longitudinal speed of the wheel centre over the road,
    ``vsx`` = Vx − Ω·Re and ``vsy`` [m/s] the slip speeds of the contact point, ``gamma``
    [rad]; ``tau_low`` [s] the low-speed damping time constant. The forces are those at the
    end of the step; ``out`` holds the last step's on entry (its sliding limits are used).
    """
    rest = np.empty(N_OUT)
    for k in range(fz.shape[0]):
        q = params[k]
        dpi = pressure_ratio(q, version[k], pressure[k])
        sx, sy = relaxation_lengths(q, kind[k], version[k], max(fz[k], 0.0), gamma[k], dpi)
        limit_x, limit_y = slip_limits(out[k])
        relax(q, state[k], sx, sy, vx[k], vsx[k], vsy[k], dt, limit_x, limit_y)
        _relaxed_forces(
            q,
            kind[k],
            version[k],
            flags[k],
            state[k],
            fz[k],
            vx[k],
            vsx[k],
            vsy[k],
            gamma[k],
            pressure[k],
            mu[k],
            tau_low,
            sx,
            sy,
            out[k],
            rest,
        )
