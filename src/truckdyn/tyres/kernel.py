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

Numba's on-disk cache of these entry points is keyed on this file only: after editing
``mf.py``, ``simple.py`` or ``vertical.py``, delete ``__pycache__/kernel.*.nb*`` (or touch this
file), or the old compiled code keeps running. A fresh clone (CI) always compiles anew.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .mf import FX, FY, MX, MY, MZ, N_OUT, mf_point
from .params import KIND_FIALA, KIND_LINEAR, KIND_MF, P
from .simple import simple_point
from .vertical import pressure_ratio, relaxation_lengths

__all__ = ["KIND_FIALA", "KIND_LINEAR", "KIND_MF", "relax", "state_forces", "steady",
           "transient_step"]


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
        _point(params[k], kind[k], version[k], flags[k], fz[i], kappa[i], alpha[i], gamma[i],
               vx[i], pressure[i], mu[i], out[i])


@njit(cache=True, inline="always")
def relax(q, kind, version, state, fz, vx, vsx, vsy, gamma, pressure, dt):
    """Advance one tyre's deflection state ``state`` (2,) [m] by ``dt`` [s], exactly for
    coefficients held over the step (see the module docstring)."""
    dpi = pressure_ratio(q, version, pressure)
    sx, sy = relaxation_lengths(q, kind, version, max(fz, 0.0), gamma, dpi)
    speed = abs(vx)
    for j, sigma, drive in ((0, sx, -vsx), (1, sy, vsy)):
        a = speed / sigma
        if a * dt > 1e-9:
            e = math.exp(-a * dt)
            state[j] = state[j] * e + drive * (1.0 - e) / a
        else:
            state[j] = state[j] * (1.0 - a * dt) + drive * dt


@njit(cache=True)
def state_forces(q, kind, version, flags, state, fz, vx, vsx, vsy, gamma, pressure, mu,
                 tau_low, out, rest):
    """One tyre's forces and moments (``out``, :data:`truckdyn.tyres.mf.OUT_NAMES`) from its
    deflection state ``state`` (2,) [m], with the low-speed terms; ``rest`` (N_OUT,) is
    scratch."""
    dpi = pressure_ratio(q, version, pressure)
    sx, sy = relaxation_lengths(q, kind, version, max(fz, 0.0), gamma, dpi)
    speed = abs(vx)
    w = 0.0
    if speed < q[P.VXLOW]:
        w = 0.5 * (1.0 + math.cos(math.pi * speed / q[P.VXLOW]))
    damp = tau_low * w
    kappa = (state[0] - damp * vsx) / sx
    alpha = math.atan((state[1] + damp * vsy) / sy)
    _point(q, kind, version, flags, fz, kappa, alpha, gamma, vx, pressure, mu, out)
    if w > 0.0:
        _point(q, kind, version, flags, fz, 0.0, 0.0, gamma, vx, pressure, mu, rest)
        for j in (FX, FY, MZ, MX, MY):
            out[j] -= w * rest[j]


@njit(cache=True)
def transient_step(params, kind, version, flags, state, fz, vx, vsx, vsy, gamma, pressure, mu,
                   dt, tau_low, out):
    """Advance every tyre's deflection state (n, 2) by ``dt`` [s] and write its forces.

    Per tyre: ``fz`` [N], ``vx`` [m/s] longitudinal speed of the wheel centre over the road,
    ``vsx`` = Vx − Ω·Re and ``vsy`` [m/s] the slip speeds of the contact point, ``gamma``
    [rad]; ``tau_low`` [s] the low-speed damping time constant. The forces are those at the
    end of the step.
    """
    rest = np.empty(N_OUT)
    for k in range(fz.shape[0]):
        relax(params[k], kind[k], version[k], state[k], fz[k], vx[k], vsx[k], vsy[k], gamma[k],
              pressure[k], dt)
        state_forces(params[k], kind[k], version[k], flags[k], state[k], fz[k], vx[k], vsx[k],
                     vsy[k], gamma[k], pressure[k], mu[k], tau_low, out[k], rest)
