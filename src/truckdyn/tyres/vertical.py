"""Compiled vertical tyre model: force from deflection, loaded and effective rolling radius,
relaxation lengths (docs/tyres.md, MF-Tyre / MFeval equations).

Deflection ρ [m] is the radial compression at the contact point (ρ ≤ 0: off the ground).

* MF 6.x: Fz = (1 + Q_V2·|Ω|R0/V0 − (Q_FCX·Fx/Fz0)² − (Q_FCY·Fy/Fz0)²)
  · (Q_FZ1·ρ/R0 + Q_FZ2·(ρ/R0)²)·(1 + PFZ1·dpi)·Fz0, with Q_FZ1 = √((Cz·R0/Fz0)² − 4·Q_FZ2)
  when the file does not give it (agrees with MFeval's ρ to 1e-15).
* MF 5.2 and the simple models: the [DEFLECTION_LOAD_CURVE] table when the file has one
  (linear between points, the last slope beyond), else Cz·ρ.
* Bottoming: the [BOTTOMING_CURVE] table is added; MF 6.x's BOTTOM_STIFF acts once ρ exceeds
  R0 − RIM_RADIUS − BOTTOM_OFFST.
* Damping: + VERTICAL_DAMPING·dρ/dt, and the total is never negative (a tyre lifts off; it
  does not pull the wheel down).

Radii: R_Ω = R0·(Q_RE0 + Q_V1·(Ω·R0/V0)²); loaded radius Rl = R_Ω − ρ; effective rolling
radius Re = R_Ω − ρFz0·(DREFF·atan(BREFF·Fz/Fz0) + FREFF·Fz/Fz0), ρFz0 = Fz0/(Cz(1 + PFZ1·dpi)).
"""

from __future__ import annotations

import math

from numba import njit

from .mf import cornering_stiffness, slip_stiffness
from .params import KIND_MF, P

# columns of vertical_state's output
RHO, RL, RE, SIGMA_X, SIGMA_Y = range(5)
N_VERT = 5
VERT_NAMES = ("rho", "rl", "re", "sigma_x", "sigma_y")
# rows of a tyre's table array
DEFL_PEN, DEFL_FZ, BOTTOM_PEN, BOTTOM_FZ = range(4)
# relaxation lengths when a file has no relaxation data, as fractions of R0
SIGMA_X_DEFAULT = 0.5
SIGMA_Y_DEFAULT = 1.0


@njit(cache=True, inline="always")
def pressure_ratio(q, version, pressure: float) -> float:
    """dpi = (p − NOMPRES)/NOMPRES for MF 6.x (NaN pressure: INFLPRES), 0 otherwise."""
    if version < 60:
        return 0.0
    p = q[P.INFLPRES] if math.isnan(pressure) else pressure
    p = min(max(p, q[P.PRESMIN]), q[P.PRESMAX])
    return (p - q[P.NOMPRES]) / q[P.NOMPRES]


@njit(cache=True)
def _interp(x_row, y_row, n, x):
    """Piecewise-linear table value at x: the first value below, the last slope beyond."""
    if x <= x_row[0]:
        return y_row[0]
    for i in range(1, n):
        if x <= x_row[i]:
            w = (x - x_row[i - 1]) / (x_row[i] - x_row[i - 1])
            return y_row[i - 1] + w * (y_row[i] - y_row[i - 1])
    slope = (y_row[n - 1] - y_row[n - 2]) / (x_row[n - 1] - x_row[n - 2]) if n > 1 else 0.0
    return y_row[n - 1] + slope * (x - x_row[n - 1])


@njit(cache=True)
def elastic_force(q, version, tab, ntab, rho, omega, fx, fy, dpi):
    """Elastic vertical force [N] at deflection ``rho`` [m] (no damping, may be 0)."""
    if not rho > 0.0:
        return 0.0
    r0 = q[P.UNLOADED_RADIUS]
    fz0 = q[P.FNOMIN]
    if version >= 60:
        qfz1 = q[P.Q_FZ1]
        if qfz1 == 0.0:
            c = q[P.VERTICAL_STIFFNESS] * r0 / fz0
            qfz1 = math.sqrt(c * c - 4.0 * q[P.Q_FZ2])
        ax = q[P.Q_FCX] * fx / fz0
        ay = q[P.Q_FCY] * fy / fz0
        speed = 1.0 + q[P.Q_V2] * abs(omega) * r0 / q[P.LONGVL] - ax * ax - ay * ay
        x = rho / r0
        f = speed * (qfz1 * x + q[P.Q_FZ2] * x * x) * (1.0 + q[P.PFZ1] * dpi) * fz0
        if q[P.BOTTOM_STIFF] > 0.0 and q[P.RIM_RADIUS] > 0.0:
            gap = r0 - q[P.RIM_RADIUS] - q[P.BOTTOM_OFFST]
            if rho > gap:
                f += q[P.BOTTOM_STIFF] * (rho - gap)
    elif ntab[0] > 0:
        f = _interp(tab[DEFL_PEN], tab[DEFL_FZ], ntab[0], rho)
    else:
        f = q[P.VERTICAL_STIFFNESS] * rho
    if ntab[1] > 0:
        f += _interp(tab[BOTTOM_PEN], tab[BOTTOM_FZ], ntab[1], rho)
    return f


@njit(cache=True)
def vertical_force(q, version, tab, ntab, rho, rho_dot, omega, fx, fy, pressure):
    """Fz [N] from deflection and its rate: elastic + damping, 0 when off the ground."""
    if not rho > 0.0:
        return 0.0
    dpi = pressure_ratio(q, version, pressure)
    f = elastic_force(q, version, tab, ntab, rho, omega, fx, fy, dpi)
    return max(0.0, f + q[P.VERTICAL_DAMPING] * rho_dot)


@njit(cache=True)
def deflection(q, version, tab, ntab, fz, omega, fx, fy, dpi):
    """The deflection [m] at which the elastic force equals ``fz`` (0 for fz ≤ 0)."""
    if not fz > 0.0:
        return 0.0
    lo = 0.0
    hi = fz / q[P.VERTICAL_STIFFNESS]
    for _ in range(200):
        if elastic_force(q, version, tab, ntab, hi, omega, fx, fy, dpi) >= fz:
            break
        lo = hi
        hi *= 2.0
    f_lo = elastic_force(q, version, tab, ntab, lo, omega, fx, fy, dpi) - fz
    f_hi = elastic_force(q, version, tab, ntab, hi, omega, fx, fy, dpi) - fz
    for _ in range(200):  # regula falsi (Illinois) with bisection safeguard
        x = hi - f_hi * (hi - lo) / (f_hi - f_lo) if f_hi != f_lo else 0.5 * (lo + hi)
        if not lo < x < hi:
            x = 0.5 * (lo + hi)
        f = elastic_force(q, version, tab, ntab, x, omega, fx, fy, dpi) - fz
        if f == 0.0 or hi - lo <= 1e-15 * hi:
            return x
        if f > 0.0:
            hi, f_hi = x, f
            f_lo *= 0.5
        else:
            lo, f_lo = x, f
            f_hi *= 0.5
    return 0.5 * (lo + hi)


@njit(cache=True, inline="always")
def r_omega(q, omega: float) -> float:
    """Free radius at wheel speed Ω [rad/s] (centrifugal growth)."""
    r0 = q[P.UNLOADED_RADIUS]
    w = omega * r0 / q[P.LONGVL]
    return r0 * (q[P.Q_RE0] + q[P.Q_V1] * w * w)


@njit(cache=True, inline="always")
def rolling_radius(q, omega: float, fz: float, dpi: float) -> float:
    """Effective rolling radius Re [m] at wheel speed Ω [rad/s] and load ``fz`` [N]."""
    fz0 = q[P.FNOMIN]
    rho_fz0 = fz0 / (q[P.VERTICAL_STIFFNESS] * (1.0 + q[P.PFZ1] * dpi))
    load = max(fz, 0.0) / fz0
    return r_omega(q, omega) - rho_fz0 * (
        q[P.DREFF] * math.atan(q[P.BREFF] * load) + q[P.FREFF] * load
    )


@njit(cache=True)
def relaxation_lengths(q, kind, version, fz, gamma, dpi):
    """(σκ, σα) [m] at load ``fz``: MF 5.2 PTX/PTY, MF 6.x |Kxκ/Cx|, |Kyα/Cy|, simple models
    their own; a file without relaxation data gets 0.5·R0 and 1.0·R0."""
    r0 = q[P.UNLOADED_RADIUS]
    fz0p = q[P.LFZO] * q[P.FNOMIN]
    dfz = (fz - fz0p) / fz0p
    if kind != KIND_MF:
        sx = q[P.SIMPLE_SIGMA_X]
        sy = q[P.SIMPLE_SIGMA_Y]
    elif version >= 60:
        cx = (
            q[P.LONGITUDINAL_STIFFNESS]
            * (1.0 + q[P.PCFX1] * dfz + q[P.PCFX2] * dfz * dfz)
            * (1.0 + q[P.PCFX3] * dpi)
        )
        cy = (
            q[P.LATERAL_STIFFNESS]
            * (1.0 + q[P.PCFY1] * dfz + q[P.PCFY2] * dfz * dfz)
            * (1.0 + q[P.PCFY3] * dpi)
        )
        sx = abs(slip_stiffness(q, fz, dfz, dpi) / cx) if cx != 0.0 else 0.0
        sy = abs(cornering_stiffness(q, fz, gamma, dpi) / cy) if cy != 0.0 else 0.0
    else:
        sx = (
            (q[P.PTX1] + q[P.PTX2] * dfz)
            * math.exp(-q[P.PTX3] * dfz)
            * q[P.LSGKP]
            * r0
            * fz
            / q[P.FNOMIN]
        )
        sy = 0.0
        if q[P.PTY2] != 0.0:
            sy = (
                q[P.PTY1]
                * math.sin(2.0 * math.atan(fz / (q[P.PTY2] * fz0p)))
                * (1.0 - q[P.PKY3] * abs(gamma))
                * r0
                * q[P.LFZO]
                * q[P.LSGAL]
            )
    if not sx > 0.0:
        sx = SIGMA_X_DEFAULT * r0
    if not sy > 0.0:
        sy = SIGMA_Y_DEFAULT * r0
    return sx, sy


@njit(cache=True)
def vertical_state(
    params, kind, version, tabs, ntabs, tyre, fz, omega, fx, fy, gamma, pressure, out
):
    """For each point: deflection, loaded and effective radius, relaxation lengths at load
    ``fz`` and wheel speed ``omega`` into ``out[i, :]`` (columns :data:`VERT_NAMES`)."""
    for i in range(fz.shape[0]):
        k = tyre[i]
        q = params[k]
        dpi = pressure_ratio(q, version[k], pressure[i])
        rho = deflection(q, version[k], tabs[k], ntabs[k], fz[i], omega[i], fx[i], fy[i], dpi)
        out[i, RHO] = rho
        out[i, RL] = r_omega(q, omega[i]) - rho
        out[i, RE] = rolling_radius(q, omega[i], fz[i], dpi)
        sx, sy = relaxation_lengths(q, kind[k], version[k], max(fz[i], 0.0), gamma[i], dpi)
        out[i, SIGMA_X] = sx
        out[i, SIGMA_Y] = sy


@njit(cache=True)
def vertical_forces(params, version, tabs, ntabs, tyre, rho, rho_dot, omega, fx, fy, pressure, out):
    """Fz [N] of every point from its deflection and deflection rate into ``out[i]``."""
    for i in range(rho.shape[0]):
        k = tyre[i]
        out[i] = vertical_force(
            params[k],
            version[k],
            tabs[k],
            ntabs[k],
            rho[i],
            rho_dot[i],
            omega[i],
            fx[i],
            fy[i],
            pressure[i],
        )
