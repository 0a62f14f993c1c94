"""A slow, readable, vectorised NumPy copy of the Magic Formula steady state (docs/tyres.md).

Used only as a test oracle for the compiled kernel and as the benchmark's reference; it
covers the default path (limit checks on, Pacejka combined slip, no mirroring) of
:func:`truckdyn.tyres.mf.mf_point` and returns ``fx, fy, mz, mx, my`` [N, N m].
"""

from __future__ import annotations

import numpy as np

from .params import PARAM_NAMES

EPS = 1e-6
EPS_V = 1e-6


def _sgn(x):
    return np.where(x >= 0.0, 1.0, -1.0)


def _core(B, C, E, x):
    return C * np.arctan(B * x - E * (B * x - np.arctan(B * x)))


def mf_reference(params: np.ndarray, version: int, fz, kappa, alpha, gamma, vx, pressure):
    """Combined-slip forces and moments for arrays of points of one tyre (see module doc)."""
    c = dict(zip(PARAM_NAMES, params, strict=True))
    v6 = version != 52
    fz = np.minimum(np.asarray(fz, float), c["FZMAX"])
    kappa_in = np.asarray(kappa, float)
    kappa = np.clip(kappa_in, c["KPUMIN"], c["KPUMAX"])
    alpha = np.clip(alpha, c["ALPMIN"], c["ALPMAX"])
    gamma = np.clip(gamma, c["CAMMIN"], c["CAMMAX"])
    p = np.clip(pressure, c["PRESMIN"], c["PRESMAX"])
    fzl = np.maximum(fz, c["FZMIN"])
    fz0 = c["FNOMIN"]
    fz0p = c["LFZO"] * fz0
    dfz = (fz - fz0p) / fz0p
    dpi = (p - c["NOMPRES"]) / c["NOMPRES"] if v6 else 0.0 * fz
    r0 = c["UNLOADED_RADIUS"]

    shx = (c["PHX1"] + c["PHX2"] * dfz) * c["LHX"]
    svx = fz * (c["PVX1"] + c["PVX2"] * dfz) * c["LVX"] * c["LMUX"]
    kx = kappa + shx
    cx = c["PCX1"] * c["LCX"]
    mux = (
        (c["PDX1"] + c["PDX2"] * dfz)
        * (1 + c["PPX3"] * dpi + c["PPX4"] * dpi**2)
        * (1 - c["PDX3"] * gamma**2)
        * c["LMUX"]
    )
    dx = mux * fz
    ex = (
        (c["PEX1"] + c["PEX2"] * dfz + c["PEX3"] * dfz**2)
        * (1 - c["PEX4"] * np.sign(kx))
        * c["LEX"]
    )
    kxk = (
        fz
        * (c["PKX1"] + c["PKX2"] * dfz)
        * np.exp(c["PKX3"] * dfz)
        * (1 + c["PPX1"] * dpi + c["PPX2"] * dpi**2)
        * c["LKX"]
    )
    bx = kxk / (cx * dx + EPS * _sgn(dx))
    fx0 = dx * np.sin(_core(bx, cx, ex, kx)) + svx

    def lateral(g):
        kya = (
            c["PKY1"]
            * fz0p
            * (1 + c["PPY1"] * dpi)
            * (1 - c["PKY3"] * np.abs(g))
            * np.sin(
                c["PKY4"]
                * np.arctan((fz / fz0p) / ((c["PKY2"] + c["PKY5"] * g**2) * (1 + c["PPY2"] * dpi)))
            )
            * c["LKY"]
        )
        svyg = fz * (c["PVY3"] + c["PVY4"] * dfz) * g * c["LKYC"] * c["LMUY"]
        shy = (c["PHY1"] + c["PHY2"] * dfz) * c["LHY"]
        if v6:
            kyg0 = fz * (c["PKY6"] + c["PKY7"] * dfz) * (1 + c["PPY5"] * dpi) * c["LKYC"]
            shy = shy + (kyg0 * g - svyg) / (kya + EPS * _sgn(kya))
        else:
            shy = shy + c["PHY3"] * g * c["LKYC"]
        svy = fz * (c["PVY1"] + c["PVY2"] * dfz) * c["LVY"] * c["LMUY"] + svyg
        ay = alpha + shy
        cy = c["PCY1"] * c["LCY"]
        muy = (
            (c["PDY1"] + c["PDY2"] * dfz)
            * (1 + c["PPY3"] * dpi + c["PPY4"] * dpi**2)
            * (1 - c["PDY3"] * g**2)
            * c["LMUY"]
        )
        dy = muy * fz
        ey = np.minimum(
            (c["PEY1"] + c["PEY2"] * dfz)
            * (1 + c["PEY5"] * g**2 - (c["PEY3"] + c["PEY4"] * g) * np.sign(ay))
            * c["LEY"],
            1.0,
        )
        by = kya / (cy * dy + EPS * _sgn(dy))
        return dy * np.sin(_core(by, cy, ey, ay)) + svy, muy, kya, shy, svy, by, cy

    fy0, muy, kya, shy, svy, by, cy = lateral(gamma)

    def weight(B, C, E, x, shift):
        return np.cos(_core(B, C, E, x)) / np.cos(_core(B, C, E, shift))

    bxa = (c["RBX1"] + c["RBX3"] * gamma**2) * np.cos(np.arctan(c["RBX2"] * kappa)) * c["LXAL"]
    fx = fx0 * weight(bxa, c["RCX1"], c["REX1"] + c["REX2"] * dfz, alpha + c["RHX1"], c["RHX1"])
    byk = (
        (c["RBY1"] + c["RBY4"] * gamma**2)
        * np.cos(np.arctan(c["RBY2"] * (alpha - c["RBY3"])))
        * c["LYKA"]
    )
    shyk = c["RHY1"] + c["RHY2"] * dfz
    gyk = weight(byk, c["RCY1"], np.minimum(c["REY1"] + c["REY2"] * dfz, 1.0), kappa + shyk, shyk)
    dvyk = (
        muy
        * fz
        * (c["RVY1"] + c["RVY2"] * dfz + c["RVY3"] * gamma)
        * np.cos(np.arctan(c["RVY4"] * alpha))
    )
    svyk = dvyk * np.sin(c["RVY5"] * np.arctan(c["RVY6"] * kappa)) * c["LVYKA"]
    fy = gyk * fy0 + svyk

    vc = np.sqrt(vx**2 + (np.tan(alpha) * np.abs(vx)) ** 2)
    cos_ap = vx / (vc + EPS_V)
    at = alpha + c["QHZ1"] + c["QHZ2"] * dfz + (c["QHZ3"] + c["QHZ4"] * dfz) * gamma
    kyap = kya + EPS * _sgn(kya)
    ar = alpha + shy + svy / kyap
    bt = (
        (c["QBZ1"] + c["QBZ2"] * dfz + c["QBZ3"] * dfz**2)
        * (1 + c["QBZ4"] * gamma + c["QBZ5"] * np.abs(gamma))
        * c["LKY"]
        / c["LMUY"]
    )
    ct = c["QCZ1"]
    dt = (
        fzl
        * (c["QDZ1"] + c["QDZ2"] * dfz)
        * (1 - c["PPZ1"] * dpi)
        * (1 + c["QDZ3"] * gamma + c["QDZ4"] * gamma**2)
        * (r0 / fz0p)
        * c["LTR"]
        * _sgn(vx)
    )
    et = np.minimum(
        (c["QEZ1"] + c["QEZ2"] * dfz + c["QEZ3"] * dfz**2)
        * (1 + (c["QEZ4"] + c["QEZ5"] * gamma) * (2 / np.pi) * np.arctan(bt * ct * at)),
        1.0,
    )
    br = c["QBZ9"] * c["LKY"] / c["LMUY"] + c["QBZ10"] * by * cy
    dr = (
        fzl
        * r0
        * (
            (c["QDZ6"] + c["QDZ7"] * dfz) * c["LRES"]
            + (
                (c["QDZ8"] + c["QDZ9"] * dfz) * (1 + c["PPZ2"] * dpi)
                + (c["QDZ10"] + c["QDZ11"] * dfz) * np.abs(gamma)
            )
            * gamma
            * c["LKZC"]
        )
        * c["LMUY"]
        * _sgn(vx)
        * np.cos(alpha)
    )
    kr2 = ((kxk / kyap) * kappa) ** 2
    at_eq = np.arctan(np.sqrt(np.tan(at) ** 2 + kr2)) * _sgn(at)
    ar_eq = np.arctan(np.sqrt(np.tan(ar) ** 2 + kr2)) * _sgn(ar)
    t = dt * np.cos(_core(bt, ct, et, at_eq)) * cos_ap * c["LFZO"]
    mzr = dr * np.cos(np.arctan(br * ar_eq))
    s = r0 * (c["SSZ1"] + c["SSZ2"] * fy / fz0 + (c["SSZ3"] + c["SSZ4"] * dfz) * gamma) * c["LS"]
    if v6:
        mz = -t * gyk * lateral(0.0 * gamma)[0] + mzr + s * fx
    else:
        mz = -t * (fy - svyk) + mzr + s * fx

    fyr = fy / fz0
    mx = r0 * fz * c["LMX"] * (
        c["QSX1"] * c["LVMX"]
        - c["QSX2"] * gamma * (1 + c["PPMX1"] * dpi)
        + c["QSX3"] * fyr
        + c["QSX4"]
        * np.cos(c["QSX5"] * np.arctan((c["QSX6"] * fz / fz0) ** 2))
        * np.sin(c["QSX7"] * gamma + c["QSX8"] * np.arctan(c["QSX9"] * fyr))
        + c["QSX10"] * np.arctan(c["QSX11"] * fz / fz0) * gamma
    ) + r0 * c["LMX"] * (
        fy * (c["QSX13"] + c["QSX14"] * np.abs(gamma)) - fz * c["QSX12"] * gamma * np.abs(gamma)
    )

    vr = vx / c["LONGVL"]
    base = c["QSY1"] + c["QSY2"] * fx / fz0 + c["QSY3"] * np.abs(vr) + c["QSY4"] * vr**4
    fzm = np.where(fz < c["FZMIN"], fz**2 / np.where(c["FZMIN"] > 0, c["FZMIN"], 1.0), fz)
    if v6:
        my = (
            -r0
            * fz0
            * c["LMY"]
            * (base + (c["QSY5"] + c["QSY6"] * fzm / fz0) * gamma**2)
            * (fzm / fz0) ** c["QSY7"]
            * (p / c["NOMPRES"]) ** c["QSY8"]
        )
    else:
        my = -r0 * fzm * c["LMY"] * base
    with np.errstate(divide="ignore"):
        hi = c["VXLOW"] / np.abs(vx) - 1.0
    lo = -1.0 - c["VXLOW"] - hi
    fade = (kappa_in >= lo) & (kappa_in <= hi)
    my = np.where(fade, my * np.sin(0.5 * np.pi * (kappa_in + 1) / (hi + 1)), my)
    my = np.where(vx < 0, -my, my)
    return {"fx": fx, "fy": fy, "mz": mz, "mx": mx, "my": my}
