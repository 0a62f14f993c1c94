"""Simple tyre models with the Magic Formula's interface, linear and Fiala: their compiled
kernel (the parameter sets: :class:`truckdyn.tyres.model.LinearTyre`, ``FialaTyre``).

Both are load-proportional: at load Fz the slip stiffness is ``kx·Fz/FNOMIN`` [N per unit
slip] and the cornering stiffness ``ky·Fz/FNOMIN`` [N/rad], with signs as in a Magic Formula
file (ISO-W: ``ky`` < 0 means α > 0 gives Fy < 0), so that parameters derived from an MF file
(``LinearTyre.from_mf``, ``FialaTyre.from_mf``) give the MF's forces at small slip
and nominal load. The peak force is μ·Fz (μx, μy, times the road's friction scale).

* Linear: Fx = Kx·κ, Fy = Ky·α, capped together on the friction ellipse of radii μx·Fz,
  μy·Fz; Mz = −t0·Fy (constant pneumatic trail t0).
* Fiala (the brush model as in Chrono's ChFialaTire): μ falls linearly from μ to
  ``slide``·μ with the combined slip min(1, √(κ² + tan²α)); Fx is linear up to
  κc = μFz/(2Kx) and approaches μFz beyond, Fy = μFz(1 − H³) with
  H = 1 − |Ky|·|tan α|/(3μFz) up to full sliding; Mz = 3·t0·μFz(1 − H)H³ (t0 the trail at
  small slip, so that Mz = −t0·Fy there).

Both: My = −fr·R0·Fz (rolling resistance coefficient fr, sign flips with vx), Mx = 0.
"""

from __future__ import annotations

import math

from numba import njit

from .mf import FX, FY, FZ_USED, KXK, KYA, MUX, MUY, MY, MZ, N_OUT, TRAIL
from .params import KIND_LINEAR, P


@njit(cache=True, inline="always")
def simple_point(q, kind, fz, kappa, alpha, vx, mu, out):
    """Linear (``kind`` KIND_LINEAR) or Fiala forces of one point into ``out``."""
    for j in range(N_OUT):
        out[j] = 0.0
    if not fz > 0.0:
        return
    load = fz / q[P.FNOMIN]
    kx = q[P.SIMPLE_KX] * load
    ky = q[P.SIMPLE_KY] * load
    mux = q[P.SIMPLE_MUX] * mu
    muy = q[P.SIMPLE_MUY] * mu
    t0 = q[P.SIMPLE_TRAIL]
    if kind == KIND_LINEAR:
        fx = kx * kappa
        fy = ky * alpha
        ex = fx / (mux * fz)
        ey = fy / (muy * fz)
        r = math.sqrt(ex * ex + ey * ey)
        if r > 1.0:
            fx /= r
            fy /= r
        mz = -t0 * fy
    else:
        ss = min(1.0, math.sqrt(kappa * kappa + math.tan(alpha) ** 2))
        drop = 1.0 - (1.0 - q[P.SIMPLE_SLIDE]) * ss
        ux = mux * drop * fz
        uy = muy * drop * fz
        akx = abs(kx)
        if abs(kappa) * 2.0 * akx <= ux:
            fx = kx * kappa
        else:
            fx = math.copysign(ux - ux * ux / (4.0 * abs(kappa) * akx), kappa * kx)
        ta = abs(math.tan(alpha))
        sy = math.copysign(1.0, ky) * math.copysign(1.0, alpha)
        if abs(ky) * ta < 3.0 * uy:
            h = 1.0 - abs(ky) * ta / (3.0 * uy)
            fy = sy * uy * (1.0 - h * h * h)
            mz = -sy * 3.0 * t0 * uy * (1.0 - h) * h * h * h
        else:
            fy = sy * uy
            mz = 0.0
    my = -q[P.SIMPLE_RR] * q[P.UNLOADED_RADIUS] * fz
    out[FX] = fx
    out[FY] = fy
    out[MZ] = mz
    out[MY] = -my if vx < 0.0 else my
    out[FZ_USED] = fz
    out[KXK] = kx
    out[KYA] = ky
    out[MUX] = mux
    out[MUY] = muy
    out[TRAIL] = t0
