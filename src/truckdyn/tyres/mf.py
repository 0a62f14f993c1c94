"""Compiled Magic Formula kernels: MF 5.2 / PAC2002 and MF 6.1 / 6.2, steady state.

The equations are those of docs/tyres.md (as implemented by MFeval 4.3 with ``useMode`` 111:
combined slip, no turn slip, α* = α). One kernel serves both families; the version only
switches the terms that differ (pressure, camber stiffness, Mz combination, My).

Axes and units: ISO-W contact-point axes (x forward in the wheel plane, y left, z up), SI,
radians. κ = −Vsx/|Vcx| (κ > 0 driving, −1 locked), tan α = Vcy/|Vcx|, γ positive by
rotation about +x. Fz ≤ 0 means the tyre is off the ground: every force and moment is 0.

Per evaluated point (:func:`mf_point`; :func:`truckdyn.tyres.kernel.steady` loops over all
tyres of a vehicle in one call), inputs are ``fz, kappa, alpha, gamma, vx, pressure`` (NaN
pressure means the file's INFLPRES) and ``mu`` (road friction scale, multiplies LMUX and
LMUY). Each tyre's parameter row carries its version and flags:

* ``LIMITS`` — clip κ, α, γ, pressure to the file's ranges and Fz to FZMAX, and use
  max(Fz, FZMIN) in the Mz peak factors (MF-Tyre's limit checks);
* ``ELLIPSE`` — combine with the friction ellipse (FE_METHOD) instead of Pacejka's
  weighting functions;
* ``MIRROR`` — the tyre is mounted on the side opposite to the one the file was measured
  on: it is evaluated at (−α, −γ) and Fy, Mx, Mz change sign.
"""

from __future__ import annotations

import math

from numba import njit

from .params import P

LIMITS = 1
ELLIPSE = 2
MIRROR = 4

# output columns
FX, FY, MZ, MX, MY, FZ_USED, KXK, KYA, MUX, MUY, TRAIL, MZR = range(12)
N_OUT = 12
OUT_NAMES = ("fx", "fy", "mz", "mx", "my", "fz_used", "kxk", "kya", "mux", "muy", "t", "mzr")

EPS = 1e-6  # ε of the stiffness divisions (docs/tyres.md)
EPS_V = 1e-6  # ε of the contact-speed division in cos α'


@njit(cache=True, inline="always")
def _sgn(x: float) -> float:
    """Sign with sgn(0) = +1 (used inside the ε terms)."""
    return 1.0 if x >= 0.0 else -1.0


@njit(cache=True, inline="always")
def _mf(B: float, C: float, E: float, x: float) -> float:
    """The Magic Formula core C·atan{B·x − E(B·x − atan(B·x))} (its sine or cosine is taken)."""
    bx = B * x
    return C * math.atan(bx - E * (bx - math.atan(bx)))


@njit(cache=True, inline="always")
def _cos_atan(x: float) -> float:
    """cos(atan(x)) without trigonometry."""
    return 1.0 / math.sqrt(1.0 + x * x)


@njit(cache=True, inline="always")
def _weight(B: float, C: float, E: float, x: float, shift: float) -> float:
    """Combined-slip weighting G(x)/G(shift) with G = cos(Magic Formula core) (4.E51, 4.E59)."""
    g = math.cos(_mf(B, C, E, x))
    return g if shift == 0.0 else g / math.cos(_mf(B, C, E, shift))


@njit(cache=True, inline="always")
def slip_stiffness(q, fz: float, dfz: float, dpi: float) -> float:
    """Longitudinal slip stiffness Kxκ [N per unit slip] (4.E15)."""
    return (
        fz
        * (q[P.PKX1] + q[P.PKX2] * dfz)
        * math.exp(q[P.PKX3] * dfz)
        * (1.0 + q[P.PPX1] * dpi + q[P.PPX2] * dpi * dpi)
        * q[P.LKX]
    )


@njit(cache=True, inline="always")
def _kya_load(q, fz: float, gamma: float, dpi: float) -> float:
    """The load factor sin(PKY4·atan(…)) of Kyα (4.E25): independent of γ when PKY5 = 0."""
    fz0p = q[P.LFZO] * q[P.FNOMIN]
    return math.sin(
        q[P.PKY4]
        * math.atan(
            (fz / fz0p) / ((q[P.PKY2] + q[P.PKY5] * gamma * gamma) * (1.0 + q[P.PPY2] * dpi))
        )
    )


@njit(cache=True, inline="always")
def _kya(q, gamma: float, dpi: float, load: float) -> float:
    """Kyα [N/rad] from its load factor ``load`` (:func:`_kya_load`)."""
    fz0p = q[P.LFZO] * q[P.FNOMIN]
    return (
        q[P.PKY1]
        * fz0p
        * (1.0 + q[P.PPY1] * dpi)
        * (1.0 - q[P.PKY3] * abs(gamma))
        * load
        * q[P.LKY]
    )


@njit(cache=True, inline="always")
def cornering_stiffness(q, fz: float, gamma: float, dpi: float) -> float:
    """Cornering stiffness Kyα [N/rad] (4.E25; MF 5.2 is the same form without PKY5, PPY)."""
    return _kya(q, gamma, dpi, _kya_load(q, fz, gamma, dpi))


@njit(cache=True, inline="always")
def _lateral(q, v6, fz, dfz, dpi, alpha, gamma, lmuy, kya_load):
    """Pure lateral slip (4.E19–4.E30) with Kyα's load factor ``kya_load`` (at this γ):
    Fy0, μy, Kyα, SHy, SVy, By, Cy."""
    kya = _kya(q, gamma, dpi, kya_load)
    svyg = fz * (q[P.PVY3] + q[P.PVY4] * dfz) * gamma * q[P.LKYC] * lmuy
    shy = (q[P.PHY1] + q[P.PHY2] * dfz) * q[P.LHY]
    if v6:
        kyg0 = fz * (q[P.PKY6] + q[P.PKY7] * dfz) * (1.0 + q[P.PPY5] * dpi) * q[P.LKYC]
        shy += (kyg0 * gamma - svyg) / (kya + EPS * _sgn(kya))
    else:
        shy += q[P.PHY3] * gamma * q[P.LKYC]
    svy = fz * (q[P.PVY1] + q[P.PVY2] * dfz) * q[P.LVY] * lmuy + svyg
    ay = alpha + shy
    cy = q[P.PCY1] * q[P.LCY]
    muy = (
        (q[P.PDY1] + q[P.PDY2] * dfz)
        * (1.0 + q[P.PPY3] * dpi + q[P.PPY4] * dpi * dpi)
        * (1.0 - q[P.PDY3] * gamma * gamma)
        * lmuy
    )
    dy = muy * fz
    sa = 0.0 if ay == 0.0 else (1.0 if ay > 0.0 else -1.0)
    ey = (
        (q[P.PEY1] + q[P.PEY2] * dfz)
        * (1.0 + q[P.PEY5] * gamma * gamma - (q[P.PEY3] + q[P.PEY4] * gamma) * sa)
        * q[P.LEY]
    )
    ey = min(ey, 1.0)
    by = kya / (cy * dy + EPS * _sgn(dy))
    fy0 = dy * math.sin(_mf(by, cy, ey, ay)) + svy
    return fy0, muy, kya, shy, svy, by, cy


@njit(cache=True, inline="always")
def mf_point(q, version, flags, fz_in, kappa, alpha, gamma, vx, pressure, mu, out):
    """Steady-state MF forces and moments of one point into ``out`` (length :data:`N_OUT`)."""
    for j in range(N_OUT):
        out[j] = 0.0
    if not fz_in > 0.0:
        return
    v6 = version != 52
    if flags & MIRROR:
        alpha = -alpha
        gamma = -gamma
    p = q[P.INFLPRES] if math.isnan(pressure) else pressure
    fz = fz_in
    kappa_in = kappa
    if flags & LIMITS:
        kappa = min(max(kappa, q[P.KPUMIN]), q[P.KPUMAX])
        alpha = min(max(alpha, q[P.ALPMIN]), q[P.ALPMAX])
        gamma = min(max(gamma, q[P.CAMMIN]), q[P.CAMMAX])
        fz = min(fz, q[P.FZMAX])
        p = min(max(p, q[P.PRESMIN]), q[P.PRESMAX])
        fzl = max(fz, q[P.FZMIN])
    else:
        fzl = fz
    fz0 = q[P.FNOMIN]
    fz0p = q[P.LFZO] * fz0
    dfz = (fz - fz0p) / fz0p
    dpi = (p - q[P.NOMPRES]) / q[P.NOMPRES] if v6 else 0.0
    lmux = q[P.LMUX] * mu
    lmuy = q[P.LMUY] * mu
    r0 = q[P.UNLOADED_RADIUS]
    g2 = gamma * gamma

    # pure longitudinal slip (4.E9–4.E18)
    shx = (q[P.PHX1] + q[P.PHX2] * dfz) * q[P.LHX]
    svx = fz * (q[P.PVX1] + q[P.PVX2] * dfz) * q[P.LVX] * lmux
    kx = kappa + shx
    cx = q[P.PCX1] * q[P.LCX]
    mux = (
        (q[P.PDX1] + q[P.PDX2] * dfz)
        * (1.0 + q[P.PPX3] * dpi + q[P.PPX4] * dpi * dpi)
        * (1.0 - q[P.PDX3] * g2)
        * lmux
    )
    dx = mux * fz
    sk = 0.0 if kx == 0.0 else (1.0 if kx > 0.0 else -1.0)
    ex = (q[P.PEX1] + q[P.PEX2] * dfz + q[P.PEX3] * dfz * dfz) * (1.0 - q[P.PEX4] * sk) * q[P.LEX]
    kxk = slip_stiffness(q, fz, dfz, dpi)
    bx = kxk / (cx * dx + EPS * _sgn(dx))
    fx0 = dx * math.sin(_mf(bx, cx, ex, kx)) + svx

    # pure lateral slip
    kya_load = _kya_load(q, fz, gamma, dpi)
    fy0, muy, kya, shy, svy, by, cy = _lateral(q, v6, fz, dfz, dpi, alpha, gamma, lmuy, kya_load)
    dy = muy * fz
    kyap = kya + EPS * _sgn(kya)
    ar = alpha + shy + svy / kyap  # αr of Mz (4.E38)

    # combined slip
    svyk = 0.0
    if flags & ELLIPSE:
        # friction ellipse (ADAMS FE_METHOD, as in Chrono ChPac02Tire), with
        # tan β = |sin αc|/|κc| multiplied through so that κc = 0 needs no special case
        akc = abs(kappa + shx + svx / (kxk + EPS * _sgn(kxk)))
        asa = abs(math.sin(ar))
        mux_act = abs(fx0 - svx) / fz
        muy_act = abs(fy0 - svy) / fz
        fx = fx0
        fy = fy0
        if akc + asa > 0.0 and dx != 0.0 and dy != 0.0:
            den_x = math.hypot(akc, asa * mux_act / (abs(dy) / fz))
            den_y = math.hypot(akc * muy_act / (abs(dx) / fz), asa)
            fx = fx0 * akc / den_x if den_x > 0.0 else 0.0
            fy = fy0 * asa / den_y if den_y > 0.0 else 0.0
        gyk = fy / fy0 if fy0 != 0.0 else 1.0
    else:
        bxa = (q[P.RBX1] + q[P.RBX3] * g2) * _cos_atan(q[P.RBX2] * kappa) * q[P.LXAL]
        exa = q[P.REX1] + q[P.REX2] * dfz
        shxa = q[P.RHX1]
        fx = _weight(bxa, q[P.RCX1], exa, alpha + shxa, shxa) * fx0
        byk = (q[P.RBY1] + q[P.RBY4] * g2) * _cos_atan(q[P.RBY2] * (alpha - q[P.RBY3])) * q[P.LYKA]
        eyk = min(q[P.REY1] + q[P.REY2] * dfz, 1.0)
        shyk = q[P.RHY1] + q[P.RHY2] * dfz
        gyk = _weight(byk, q[P.RCY1], eyk, kappa + shyk, shyk)
        dvyk = muy * fz * (q[P.RVY1] + q[P.RVY2] * dfz + q[P.RVY3] * gamma)
        if dvyk != 0.0:
            svyk = (
                dvyk
                * _cos_atan(q[P.RVY4] * alpha)
                * math.sin(q[P.RVY5] * math.atan(q[P.RVY6] * kappa))
                * q[P.LVYKA]
            )
        fy = gyk * fy0 + svyk

    # aligning moment (docs/tyres.md)
    cos_a = math.cos(alpha)
    cos_ap = vx / (abs(vx) / abs(cos_a) + EPS_V)  # Vc = |Vcx|·sqrt(1 + tan²α)
    sgn_vx = _sgn(vx)
    ag = abs(gamma)
    sht = q[P.QHZ1] + q[P.QHZ2] * dfz + (q[P.QHZ3] + q[P.QHZ4] * dfz) * gamma
    at = alpha + sht
    bt = (
        (q[P.QBZ1] + q[P.QBZ2] * dfz + q[P.QBZ3] * dfz * dfz)
        * (1.0 + q[P.QBZ4] * gamma + q[P.QBZ5] * ag)
        * q[P.LKY]
        / lmuy
    )
    ct = q[P.QCZ1]
    dt = (
        fzl
        * (q[P.QDZ1] + q[P.QDZ2] * dfz)
        * (1.0 - q[P.PPZ1] * dpi)
        * (1.0 + q[P.QDZ3] * gamma + q[P.QDZ4] * g2)
        * (r0 / fz0p)
        * q[P.LTR]
        * sgn_vx
    )
    et = (q[P.QEZ1] + q[P.QEZ2] * dfz + q[P.QEZ3] * dfz * dfz) * (
        1.0 + (q[P.QEZ4] + q[P.QEZ5] * gamma) * (2.0 / math.pi) * math.atan(bt * ct * at)
    )
    et = min(et, 1.0)
    br = q[P.QBZ9] * q[P.LKY] / lmuy + q[P.QBZ10] * by * cy
    dr = (
        fzl
        * r0
        * (
            (q[P.QDZ6] + q[P.QDZ7] * dfz) * q[P.LRES]
            + (
                (q[P.QDZ8] + q[P.QDZ9] * dfz) * (1.0 + q[P.PPZ2] * dpi)
                + (q[P.QDZ10] + q[P.QDZ11] * dfz) * ag
            )
            * gamma
            * q[P.LKZC]
        )
        * lmuy
        * sgn_vx
        * cos_a
    )
    kr = (kxk / kyap) * kappa
    kr2 = kr * kr
    tat = math.tan(at)
    tar = math.tan(ar)
    at_eq = math.atan(math.sqrt(tat * tat + kr2)) * _sgn(at)
    ar_eq = math.atan(math.sqrt(tar * tar + kr2)) * _sgn(ar)
    t = dt * math.cos(_mf(bt, ct, et, at_eq)) * cos_ap * q[P.LFZO]
    mzr = dr * _cos_atan(br * ar_eq)
    s = r0 * (q[P.SSZ1] + q[P.SSZ2] * fy / fz0 + (q[P.SSZ3] + q[P.SSZ4] * dfz) * gamma) * q[P.LS]
    if v6:
        if gamma == 0.0:
            fy0_g0 = fy0
        else:
            load_g0 = kya_load if q[P.PKY5] == 0.0 else _kya_load(q, fz, 0.0, dpi)
            fy0_g0 = _lateral(q, v6, fz, dfz, dpi, alpha, 0.0, lmuy, load_g0)[0]
        mz = -t * gyk * fy0_g0 + mzr + s * fx
    else:
        mz = -t * (fy - svyk) + mzr + s * fx

    # overturning couple (MF 6.2 manual form; QSX12–14 the alternative set)
    fyr = fy / fz0
    mxs = q[P.QSX1] * q[P.LVMX] - q[P.QSX2] * gamma * (1.0 + q[P.PPMX1] * dpi) + q[P.QSX3] * fyr
    if q[P.QSX4] != 0.0:
        z6 = q[P.QSX6] * fz / fz0
        mxs += (
            q[P.QSX4]
            * math.cos(q[P.QSX5] * math.atan(z6 * z6))
            * math.sin(q[P.QSX7] * gamma + q[P.QSX8] * math.atan(q[P.QSX9] * fyr))
        )
    if q[P.QSX10] != 0.0:
        mxs += q[P.QSX10] * math.atan(q[P.QSX11] * fz / fz0) * gamma
    mx = r0 * fz * q[P.LMX] * mxs + r0 * q[P.LMX] * (
        fy * (q[P.QSX13] + q[P.QSX14] * ag) - fz * q[P.QSX12] * gamma * ag
    )

    # rolling resistance moment
    vr = vx / q[P.LONGVL]
    base = q[P.QSY1] + q[P.QSY2] * fx / fz0 + q[P.QSY3] * abs(vr) + q[P.QSY4] * (vr * vr) ** 2
    fzm = fz * fz / q[P.FZMIN] if (flags & LIMITS) and fz < q[P.FZMIN] else fz
    if v6:
        powers = (fzm / fz0) ** q[P.QSY7] if q[P.QSY7] != 0.0 else 1.0
        if q[P.QSY8] != 0.0 and p != q[P.NOMPRES]:
            powers *= (p / q[P.NOMPRES]) ** q[P.QSY8]
        my = -r0 * fz0 * q[P.LMY] * (base + (q[P.QSY5] + q[P.QSY6] * fzm / fz0) * g2) * powers
    else:
        my = -r0 * fzm * q[P.LMY] * base
    hi = q[P.VXLOW] / abs(vx) - 1.0 if vx != 0.0 else math.inf
    lo = -1.0 - q[P.VXLOW] - hi
    if lo <= kappa_in <= hi:  # fade towards a locked wheel (MFeval: the unclipped κ)
        my *= math.sin(0.5 * math.pi * (kappa_in + 1.0) / (hi + 1.0))
    if vx < 0.0:
        my = -my

    sign = -1.0 if flags & MIRROR else 1.0
    out[FX] = fx
    out[FY] = sign * fy
    out[MZ] = sign * mz
    out[MX] = sign * mx
    out[MY] = my
    out[FZ_USED] = fz
    out[KXK] = kxk
    out[KYA] = kya
    out[MUX] = mux
    out[MUY] = muy
    out[TRAIL] = t
    out[MZR] = mzr
