"""Compiled force elements of a vehicle, added to the tree's wrenches after kinematics.

* **Strut**: between a point of body a (a chassis) and a point of body b (an axle, a cabin),
  acting along one axis of a's frame. Both points coincide in the design pose; the
  *compression* is c = sign · (e · (p_b − p_a)) with e that axis (sign +1 when b lies below a,
  an axle; −1 when above, a cabin). The force pushing the two apart is
  F = preload + levelling + spring(c) + damper(ċ) + stops(c), and acts on b as −sign · F · e at
  b's point (its reaction on a at the same point, so momentum is kept). ``spring`` and
  ``damper`` are piecewise-linear tables extrapolated with their end slopes; the stops add
  ``rate`` beyond ``bump`` (compression) and ``rebound`` (extension) [m].
* **Load sharing** (interconnected air springs of an axle group, one side): the spring law of
  every member acts on the members' mean compression c̄, so they carry equal forces whatever
  each one's compression (the tandem's or tridem's equal shares).
* **Levelling** (air springs): one valve per axle (per axle group; one for a cabin) senses
  the mean compression c̃ of its springs and moves every one's force offset by
  dL/dt = k₀ c̃ / τ (k₀ the spring's rate at c = 0), so after a load change the ride height
  returns to the design height with the time constant τ, while the roll in a steady turn
  (left against right) is left alone; integrated by the run loop (:func:`levelling_step`).
* **Lash spring**: a joint coordinate φ held by k (|φ| − lash) beyond a dead band ± lash and a
  damper c φ̇ (the fifth wheel's roll, its plate's pitch stops).
* **Tyre**: a wheel body's tyre meets the road under its centre (:func:`truckdyn.road.road_point`:
  height, slopes, friction scale μ): contact frame ISO-W (x along the wheel heading in the
  road plane, z the road normal), deflection ρ = R_Ω − h / cos γ (h the centre's height
  along the normal), vertical force from the tyre's vertical model,
  horizontal forces and moments from its contact-deflection state (:mod:`truckdyn.tyres.kernel`)
  at the contact point. A steered tyre's heading turns by its steer angle about the axle's
  z axis (the wheel body itself does not steer: the steering's gyroscopic terms are left out).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from truckdyn.multibody.dynamics import add_point_force, body_point
from truckdyn.multibody.model import Data
from truckdyn.multibody.spatial import cross
from truckdyn.road.kernel import RoadArrays, road_point
from truckdyn.tyres.kernel import slip_limits, state_forces
from truckdyn.tyres.mf import FX, FY, MX, MY, MZ
from truckdyn.tyres.vertical import (
    pressure_ratio,
    r_omega,
    relaxation_lengths,
    rolling_radius,
    vertical_force,
)

# columns of the strut output (per strut)
ST_C, ST_CDOT, ST_F, ST_CBAR = range(4)
N_STRUT_OUT = 4
# columns of the tyre output (per tyre)
(TY_FX, TY_FY, TY_FZ, TY_MX, TY_MY, TY_MZ, TY_RHO, TY_VX, TY_VSX, TY_VSY, TY_OMEGA, TY_GAMMA,
 TY_PX, TY_PY, TY_PZ, TY_RE, TY_SIGMA_X, TY_SIGMA_Y, TY_SLIP_LIMIT_X, TY_SLIP_LIMIT_Y,
 TY_DAMPER_X) = range(21)  # fmt: skip
N_TYRE_OUT = 21
TYRE_OUT_NAMES = ("fx", "fy", "fz", "mx", "my", "mz", "rho", "vx", "vsx", "vsy", "omega",
                  "gamma", "px", "py", "pz", "re", "sigma_x", "sigma_y", "slip_limit_x",
                  "slip_limit_y", "damper_x")  # fmt: skip
TAU_LOW = 0.03
"""s, the tyres' low-speed damping time constant (:mod:`truckdyn.tyres.kernel`). The damper
it makes, c = Kxκ τ / σκ at the contact, acts on the wheel's spin as c R² against its
inertia I: for a truck wheel (Kxκ ≈ 4e5 N, σκ ≈ 0.3 m, R ≈ 0.52 m, I ≈ 15 kg m²) c R² h / I
is 1.8 at h = 4 ms, beyond what an extrapolated damper holds; the run makes it trapezoidal
(:func:`truckdyn.run.loop.run_steps`)."""


class ElementArrays(NamedTuple):
    """The vehicle's force elements as flat arrays (ns struts, nl lash springs, nt tyres)."""

    st_a: np.ndarray  # int64[ns], the body carrying the axis (a chassis)
    st_b: np.ndarray  # int64[ns]
    st_pa: np.ndarray  # float64[ns, 3], point on a, a's frame [m]
    st_pb: np.ndarray  # float64[ns, 3], point on b, b's frame [m]
    st_axis: np.ndarray  # int64[ns], 0, 1, 2: x, y, z of a's frame
    st_sign: np.ndarray  # float64[ns], +1: b below a; -1: b above a
    st_preload: np.ndarray  # float64[ns], [N] at the design pose
    st_spring: np.ndarray  # int64[ns, 2], (first column, count) in ``tab``; count 0: none
    st_damper: np.ndarray  # int64[ns, 2]
    st_stops: np.ndarray  # float64[ns, 3], bump [m], rebound [m], rate [N/m] (0: none)
    st_share: np.ndarray  # int64[ns], load-sharing group (-1: none)
    st_level: np.ndarray  # float64[ns], levelling time constant [s] (0: none)
    st_valve: np.ndarray  # int64[ns], levelling valve (-1: none)
    st_rate0: np.ndarray  # float64[ns], spring rate at the design pose [N/m]
    tab: np.ndarray  # float64[2, ntab], x row (compression [m] or rate [m/s]), force row [N]
    ls_iq: np.ndarray  # int64[nl], coordinate index
    ls_iv: np.ndarray  # int64[nl], velocity index
    ls_k: np.ndarray  # float64[nl], [N m/rad]
    ls_c: np.ndarray  # float64[nl], [N m s/rad]
    ls_lash: np.ndarray  # float64[nl], [rad]
    ty_body: np.ndarray  # int64[nt], wheel body
    ty_axle: np.ndarray  # int64[nt], the body whose z axis the tyre steers about
    ty_centre: np.ndarray  # float64[nt, 3], tyre centre in the wheel body's frame [m]
    ty_params: np.ndarray  # float64[nt, n_params], parameter row per tyre
    ty_kind: np.ndarray  # int64[nt]
    ty_version: np.ndarray  # int64[nt]
    ty_flags: np.ndarray  # int64[nt]
    ty_tables: np.ndarray  # float64[nt, 4, m], vertical tables (truckdyn.tyres.tables_of)
    ty_counts: np.ndarray  # int64[nt, 2]


@njit(cache=True, inline="always")
def _table(tab, first: int, n: int, x: float) -> float:
    """Piecewise-linear table value at x, extrapolated with the end slopes (n ≥ 2)."""
    if n == 0:
        return 0.0
    k = first
    while k < first + n - 2 and x > tab[0, k + 1]:
        k += 1
    return tab[1, k] + (tab[1, k + 1] - tab[1, k]) * (x - tab[0, k]) / (tab[0, k + 1] - tab[0, k])


@njit(cache=True, inline="always")
def _strut_geometry(ea: ElementArrays, d: Data, mount: np.ndarray, e: int) -> tuple:
    """Strut e's point on b (relative to ``d.origin``), its axis and (c, ċ); a's point is
    displaced by ``mount[e]`` (Δy, Δz [m], a's axes) and the axis turned by φ = mount[e, 2]
    about a's x axis (a deformed beam chassis; zeros otherwise)."""
    a, b, ax = ea.st_a[e], ea.st_b[e], ea.st_axis[e]
    px, py, pz, vbx, vby, vbz = body_point(d, b, ea.st_pb[e, 0], ea.st_pb[e, 1], ea.st_pb[e, 2])
    qx, qy, qz, _, _, _ = body_point(
        d, a, ea.st_pa[e, 0], ea.st_pa[e, 1] + mount[e, 0], ea.st_pa[e, 2] + mount[e, 1]
    )
    wa = cross(d.vel[a, 3], d.vel[a, 4], d.vel[a, 5], px, py, pz)  # a's point at p_b
    ex, ey, ez = d.R[a, 0, ax], d.R[a, 1, ax], d.R[a, 2, ax]
    phi = mount[e, 2]
    tx, ty, tz = cross(d.R[a, 0, 0], d.R[a, 1, 0], d.R[a, 2, 0], ex, ey, ez)
    ex, ey, ez = ex + phi * tx, ey + phi * ty, ez + phi * tz
    sign = ea.st_sign[e]
    c = sign * (ex * (px - qx) + ey * (py - qy) + ez * (pz - qz))
    cdot = sign * (ex * (vbx - d.vel[a, 0] - wa[0]) + ey * (vby - d.vel[a, 1] - wa[1])
                   + ez * (vbz - d.vel[a, 2] - wa[2]))  # fmt: skip
    return px, py, pz, ex, ey, ez, c, cdot


@njit(cache=True, error_model="numpy", inline="always")
def strut_forces(ea: ElementArrays, d: Data, level: np.ndarray, mount: np.ndarray,
                 fext: np.ndarray, out: np.ndarray, points: np.ndarray,
                 forces: np.ndarray) -> None:  # fmt: skip
    """Adds every strut's force to ``fext`` (after kinematics); ``out`` (ns, 4) receives the
    compression [m], its rate [m/s], the force F [N] and the compression the spring law
    acts on (the group mean when shared) of each; ``points`` and ``forces`` (ns, 3) b's
    point (relative to ``d.origin``) and the world-axes force on b."""
    ns = ea.st_a.shape[0]
    for e in range(ns):
        out[e, ST_C] = _strut_geometry(ea, d, mount, e)[6]
    for e in range(ns):
        g = ea.st_share[e]
        if g < 0:
            out[e, ST_CBAR] = out[e, ST_C]
        else:
            total, n = 0.0, 0
            for k in range(ns):
                if ea.st_share[k] == g:
                    total += out[k, ST_C]
                    n += 1
            out[e, ST_CBAR] = total / n
    for e in range(ns):
        px, py, pz, ex, ey, ez, c, cdot = _strut_geometry(ea, d, mount, e)
        cbar = out[e, ST_CBAR]
        f = ea.st_preload[e] + level[e]
        f += _table(ea.tab, ea.st_spring[e, 0], ea.st_spring[e, 1], cbar)
        f += _table(ea.tab, ea.st_damper[e, 0], ea.st_damper[e, 1], cdot)
        bump, rebound, rate = ea.st_stops[e, 0], ea.st_stops[e, 1], ea.st_stops[e, 2]
        if c > bump:
            f += rate * (c - bump)
        elif c < -rebound:
            f += rate * (c + rebound)
        out[e, ST_CDOT], out[e, ST_F] = cdot, f
        fb = -ea.st_sign[e] * f
        points[e, 0], points[e, 1], points[e, 2] = px, py, pz
        forces[e, 0], forces[e, 1], forces[e, 2] = fb * ex, fb * ey, fb * ez
        add_point_force(d, fext, ea.st_b[e], px, py, pz, fb * ex, fb * ey, fb * ez)
        add_point_force(d, fext, ea.st_a[e], px, py, pz, -fb * ex, -fb * ey, -fb * ez)


@njit(cache=True)
def levelling_step(ea: ElementArrays, strut_out: np.ndarray, level: np.ndarray,
                   dt: float) -> None:  # fmt: skip
    """Advances the levelling offsets [N] of the levelled struts by ``dt`` [s]."""
    ns = level.shape[0]
    for e in range(ns):
        g = ea.st_valve[e]
        if g < 0:
            continue
        total, n = 0.0, 0
        for k in range(ns):
            if ea.st_valve[k] == g:
                total += strut_out[k, ST_C]
                n += 1
        level[e] += dt * ea.st_rate0[e] * (total / n) / ea.st_level[e]


@njit(cache=True, inline="always")
def lash_forces(ea: ElementArrays, q: np.ndarray, v: np.ndarray, twist: np.ndarray,
                tau: np.ndarray) -> None:  # fmt: skip
    """Adds the lash springs' joint torques to ``tau``; ``twist`` (nv) [rad] is taken off each
    joint's angle (a beam chassis' deformation at the joint)."""
    for e in range(ea.ls_iq.shape[0]):
        phi = q[ea.ls_iq[e]] - twist[ea.ls_iv[e]]
        gap = abs(phi) - ea.ls_lash[e]
        t = -ea.ls_c[e] * v[ea.ls_iv[e]]
        if gap > 0.0:
            t -= ea.ls_k[e] * math.copysign(gap, phi)
        tau[ea.ls_iv[e]] += t


@njit(cache=True, error_model="numpy", inline="always")
def tyre_forces(ea: ElementArrays, d: Data, road: RoadArrays, contact: np.ndarray,
                state: np.ndarray, steer: np.ndarray,
                fext: np.ndarray, out: np.ndarray, force: np.ndarray,
                rest: np.ndarray) -> None:  # fmt: skip
    """Adds every tyre's contact wrench to ``fext`` (after kinematics) from its contact
    deflection ``state`` (nt, 2) [m] and steer angle ``steer`` (nt) [rad], on the road with
    ``contact`` (nt, 2) added (height [m], no slope) and scaling its friction; ``out`` (nt, 21)
    receives the contact quantities (:data:`TYRE_OUT_NAMES`; forces in ISO-W [N, N m], point
    relative to ``d.origin``, the relaxation lengths, the sliding limits of
    :func:`truckdyn.tyres.kernel.slip_limits`, the low-speed damper's rate of
    :func:`truckdyn.tyres.kernel.state_forces`); ``force`` and
    ``rest`` (N_OUT,) are scratch."""
    for t in range(ea.ty_body.shape[0]):
        i, k = ea.ty_body[t], ea.ty_axle[t]
        q = ea.ty_params[t]
        cx, cy, cz, vcx, vcy, vcz = body_point(
            d, i, ea.ty_centre[t, 0], ea.ty_centre[t, 1], ea.ty_centre[t, 2]
        )
        # spin rate about the wheel's own axis, then the axis turned by the steer angle about
        # the axle's z axis (Rodrigues)
        sx, sy, sz = d.R[i, 0, 1], d.R[i, 1, 1], d.R[i, 2, 1]
        omega = d.vel[i, 3] * sx + d.vel[i, 4] * sy + d.vel[i, 5] * sz
        kx, ky, kz = d.R[k, 0, 2], d.R[k, 1, 2], d.R[k, 2, 2]
        cd, sd = math.cos(steer[t]), math.sin(steer[t])
        kxs = cross(kx, ky, kz, sx, sy, sz)
        kd = (kx * sx + ky * sy + kz * sz) * (1.0 - cd)
        sx, sy, sz = (
            sx * cd + kxs[0] * sd + kx * kd,
            sy * cd + kxs[1] * sd + ky * kd,
            sz * cd + kxs[2] * sd + kz * kd,
        )
        zg, sx_road, sy_road, mu = road_point(road, cx + d.origin[0], cy + d.origin[1])
        zg += contact[t, 0]
        mu *= contact[t, 1]
        nn = math.sqrt(1.0 + sx_road * sx_road + sy_road * sy_road)
        nx, ny, nz = -sx_road / nn, -sy_road / nn, 1.0 / nn
        hx, hy, hz = cross(sx, sy, sz, nx, ny, nz)  # heading in the road plane
        hn = math.sqrt(hx * hx + hy * hy + hz * hz)
        hx, hy, hz = hx / hn, hy / hn, hz / hn
        lx, ly, lz = cross(nx, ny, nz, hx, hy, hz)  # road-plane lateral (ISO-W y)
        ux, uy, uz = cross(hx, hy, hz, sx, sy, sz)  # wheel-plane radial, up
        cos_g = ux * nx + uy * ny + uz * nz
        gamma = math.asin(max(-1.0, min(1.0, sx * nx + sy * ny + sz * nz)))
        height = (cz + d.origin[2] - zg) * nz
        rl = height / cos_g
        rho = r_omega(q, omega) - rl
        px, py, pz = cx - rl * ux, cy - rl * uy, cz - rl * uz
        # the contact point moves with the axle (the spin enters through vsx = vx − Ω Re)
        w = cross(d.vel[k, 3], d.vel[k, 4], d.vel[k, 5], px - cx, py - cy, pz - cz)
        vx = vcx * hx + vcy * hy + vcz * hz
        vsy = (vcx + w[0]) * lx + (vcy + w[1]) * ly + (vcz + w[2]) * lz
        rho_dot = -(vcx * nx + vcy * ny + vcz * nz) / cos_g
        version = ea.ty_version[t]
        fz = vertical_force(
            q, version, ea.ty_tables[t], ea.ty_counts[t], rho, rho_dot, omega, 0.0, 0.0, math.nan
        )
        re = rolling_radius(q, omega, fz, pressure_ratio(q, version, math.nan))
        vsx = vx - omega * re
        if fz > 0.0:
            sigma_x, sigma_y, damper = state_forces(q, ea.ty_kind[t], version, ea.ty_flags[t],
                                                    state[t], fz, vx, vsx, vsy, gamma, math.nan,
                                                    mu, TAU_LOW, force, rest)  # fmt: skip
        else:
            force[:] = 0.0
            damper = 0.0
            sigma_x, sigma_y = relaxation_lengths(
                q, ea.ty_kind[t], version, 0.0, gamma, pressure_ratio(q, version, math.nan)
            )
        fx, fy = force[FX], force[FY]
        add_point_force(
            d,
            fext,
            i,
            px,
            py,
            pz,
            fx * hx + fy * lx + fz * nx,
            fx * hy + fy * ly + fz * ny,
            fx * hz + fy * lz + fz * nz,
        )
        mx, my, mz = force[MX], force[MY], force[MZ]
        fext[i, 3] += mx * hx + my * lx + mz * nx
        fext[i, 4] += mx * hy + my * ly + mz * ny
        fext[i, 5] += mx * hz + my * lz + mz * nz
        o = out[t]
        o[TY_FX], o[TY_FY], o[TY_FZ], o[TY_MX], o[TY_MY], o[TY_MZ] = fx, fy, fz, mx, my, mz
        o[TY_RHO], o[TY_VX], o[TY_VSX], o[TY_VSY] = rho, vx, vsx, vsy
        o[TY_OMEGA], o[TY_GAMMA], o[TY_PX], o[TY_PY], o[TY_PZ] = omega, gamma, px, py, pz
        o[TY_RE] = re
        o[TY_SIGMA_X], o[TY_SIGMA_Y] = sigma_x, sigma_y
        o[TY_SLIP_LIMIT_X], o[TY_SLIP_LIMIT_Y] = slip_limits(force)
        o[TY_DAMPER_X] = damper
