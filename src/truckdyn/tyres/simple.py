"""Simple tyre models with the Magic Formula's interface: linear and Fiala (TYRES.md §5).

Both are load-proportional: at load Fz the slip stiffness is ``kx·Fz/FNOMIN`` [N per unit
slip] and the cornering stiffness ``ky·Fz/FNOMIN`` [N/rad], with signs as in a Magic Formula
file (ISO-W: ``ky`` < 0 means α > 0 gives Fy < 0), so that parameters derived from an MF file
(:meth:`LinearTyre.from_mf`, :meth:`FialaTyre.from_mf`) give the MF's forces at small slip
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
from dataclasses import dataclass

import numpy as np
from numba import njit

from .mf import FX, FY, FZ_USED, KXK, KYA, MUX, MUY, MY, MZ, N_OUT, TRAIL
from .params import DEFAULTS, KIND_FIALA, KIND_LINEAR, PARAM_NAMES, P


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


@dataclass(frozen=True, eq=False)
class _SimpleTyre:
    """Common part of the simple models: a parameter vector in the shared layout."""

    params: np.ndarray
    version = 0
    tyreside = "UNKNOWN"
    fe_method = False

    @classmethod
    def of(cls, *, fnomin: float, kx: float, ky: float, mu_x: float, mu_y: float,
           unloaded_radius: float, vertical_stiffness: float, vertical_damping: float = 0.0,
           trail: float = 0.0, rolling_resistance: float = 0.0, slide: float = 1.0,
           relaxation_x: float = 0.0, relaxation_y: float = 0.0, longvl: float = 16.7,
           vxlow: float = 1.0):
        """A model from its parameters (SI; stiffnesses at load ``fnomin``, signed as in ISO-W)."""
        values = {"FNOMIN": fnomin, "SIMPLE_KX": kx, "SIMPLE_KY": ky, "SIMPLE_MUX": mu_x,
                  "SIMPLE_MUY": mu_y, "UNLOADED_RADIUS": unloaded_radius,
                  "VERTICAL_STIFFNESS": vertical_stiffness, "VERTICAL_DAMPING": vertical_damping,
                  "SIMPLE_TRAIL": trail, "SIMPLE_RR": rolling_resistance, "SIMPLE_SLIDE": slide,
                  "SIMPLE_SIGMA_X": relaxation_x, "SIMPLE_SIGMA_Y": relaxation_y,
                  "LONGVL": longvl, "VXLOW": vxlow}
        for name, value in (("fnomin", fnomin), ("mu_x", mu_x), ("mu_y", mu_y),
                            ("unloaded_radius", unloaded_radius),
                            ("vertical_stiffness", vertical_stiffness), ("longvl", longvl)):
            if not value > 0:
                raise ValueError(f"{name} must be positive, got {value}")
        if not 0.0 < slide <= 1.0:
            raise ValueError(f"slide must be in (0, 1], got {slide}")
        params = np.array([DEFAULTS[n] for n in PARAM_NAMES], dtype=float)
        for name, value in values.items():
            params[P[name]] = float(value)
        return cls(params)

    @classmethod
    def from_mf(cls, tyre, fz: float | None = None):
        """Parameters derived from a Magic Formula tyre at load ``fz`` (default FNOMIN): the
        MF's slopes dFx/dκ, dFy/dα and the trail −dMz/dFy at zero slip, its peak friction
        μx, μy, its vertical, rolling-resistance and relaxation data; so both have the same
        slopes at small slip at that load (the MF's offsets SHx, SVy, … are not carried)."""
        from .model import steady_state, vertical_parameters

        fz = tyre["FNOMIN"] if fz is None else float(fz)
        h = 1e-7
        r = steady_state(tyre, fz, [-h, h, 0.0, 0.0], [0.0, 0.0, -h, h], 0.0,
                         combined="pacejka", limits=False)
        fnom = tyre["FNOMIN"]
        kx = (r["fx"][1] - r["fx"][0]) / (2 * h)
        ky = (r["fy"][3] - r["fy"][2]) / (2 * h)
        dmz = (r["mz"][3] - r["mz"][2]) / (2 * h)
        vert = vertical_parameters(tyre)
        return cls.of(
            fnomin=fnom, kx=kx * fnom / fz, ky=ky * fnom / fz,
            mu_x=abs(r["mux"][0]), mu_y=abs(r["muy"][0]),
            unloaded_radius=tyre["UNLOADED_RADIUS"],
            vertical_stiffness=tyre["VERTICAL_STIFFNESS"],
            vertical_damping=tyre["VERTICAL_DAMPING"], trail=-dmz / ky if ky != 0 else 0.0,
            rolling_resistance=-r["my"][0] / (tyre["UNLOADED_RADIUS"] * fz),
            relaxation_x=vert["sigma_x"], relaxation_y=vert["sigma_y"],
            longvl=tyre["LONGVL"], vxlow=tyre["VXLOW"],
        )

    def __getitem__(self, name: str) -> float:
        return float(self.params[P[name]])


class LinearTyre(_SimpleTyre):
    """Linear tyre with a friction-ellipse cap (see the module docstring)."""

    kind = KIND_LINEAR


class FialaTyre(_SimpleTyre):
    """Fiala brush tyre (see the module docstring)."""

    kind = KIND_FIALA

