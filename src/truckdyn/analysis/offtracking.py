"""Low-speed offtracking of a tractor semi-trailer in closed form, from each unit's
equivalent wheelbase, and the radius of a recorded path (SI units, ISO 8855, left turns)."""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

from truckdyn.assemble import VehicleModel
from truckdyn.constants import G
from truckdyn.tyres import load_tyre, steady_state


def circle_radius(x: np.ndarray, y: np.ndarray) -> float:
    """Radius of the least-squares circle through the points (Kåsa's algebraic fit)."""
    A = np.column_stack([x, y, np.ones_like(x)])
    c = np.linalg.lstsq(A, x**2 + y**2, rcond=None)[0]
    return float(np.sqrt(c[2] + (c[0] ** 2 + c[1] ** 2) / 4.0))


def _axle_force(vm, fz, axle, alpha, v):
    """An axle's steady lateral force and aligning moment [N, N m] (its tyres' .tir files at
    their static loads, κ = γ = 0) at slip angle ``alpha`` (α = −v_y / v: positive pushes
    left)."""
    spec = next(
        a
        for u in vm.combination.units
        for a in u.axles
        if u.name == axle.unit and a.name == axle.axle
    )
    tyre = load_tyre(spec.tyre.path)
    fy = mz = 0.0
    for side, tyres in (("left", axle.left), ("right", axle.right)):
        for k in tyres:
            p = steady_state(tyre, fz[k], 0.0, -alpha, 0.0, vx=v, side=side)
            fy, mz = fy + p["fy"][0], mz + p["mz"][0]
    return fy, mz


def offtracking_radius(vm: VehicleModel, r1: float, v: float) -> float:
    """Path radius of the tridem's middle axle for the steer axle on radius ``r1`` at speed
    ``v``, from each unit's *equivalent wheelbase* (the station of its point with no lateral
    velocity, which the unit turns about):

    * trailer, pinned at the kingpin (no yaw moment there): its axles at d_i behind the
      kingpin slip by α_i = (d_i − d_0)/R, and Σ(d_i Fy_i − Mz_i) = d_2 m_2 a_y fixes d_0. With
      equal linear cornering stiffness and v → 0 this is Winkler's / Fancher & Winkler's
      (SAE J695) effective wheelbase d_0 = Σd_i² / Σd_i = d_c + 2s²/(3d_c) for a tridem of
      spread s (7.780 m here, 0.150 m behind the tridem's centre);
    * tractor: the tridem's scrub leaves a lateral kingpin force F = m_2 a_y − ΣFy_i (8.5 kN
      outwards on the tractor at 25 m), which the drive axle resists by slipping:
      α_r = (L1 − s_0)/R from the moment balance about the steer axle,
      −L1 Fy_r + s_k F + ΣMz − K_tw/R = −s_1 m_1 a_y (K_tw: the twin pairs' scrub,
      Σ C_κ s_tw²/2; the steer axle takes the rest of the lateral force at whatever δ);
      linear and at v → 0, s_0 = L1 − (s_k F R − K_tw)/(L1 C_r) = 3.564 m, not L1 = 3.80 m.

    Geometry then as docs/standards.md's closed form with those stations: R² = R1² − s_0² +
    (s_k − s_0)² − d_0² + (d_c − d_0)². At R = 25 m the tridem's outer axles slip by ~3°,
    beyond the tyres' linear range, so the forces are the .tir files' steady curves
    (linear equal-stiffness wheelbases give 1.504 m, 3 % high); a_y = v²/R1 (the v² terms,
    ~1.3 % of the offtracking at 1.5 m/s) kept."""
    c = vm.combination
    tractor, trailer = c.units
    fw = c.couplings[0]
    fz = vm.equilibrium().tyre_loads()
    axles = {(a.unit, a.axle): a for a in vm.axles}
    steer, drive = (
        axles[(tractor.name, tractor.axles[0].name)],
        axles[(tractor.name, tractor.axles[1].name)],
    )
    group = [axles[(trailer.name, a.name)] for a in trailer.axles]
    x0 = tractor.axles[0].x
    l1, sk = tractor.axles[1].x - x0, fw.x_towing - x0
    d = np.array([a.x - fw.x_towed for a in trailer.axles])
    m1, m2 = (u.mass for u in vm.units)
    w = {k: fz[list(a.left + a.right)].sum() for k, a in axles.items()}
    kingpin = m2 * G - sum(w[(trailer.name, a.name)] for a in trailer.axles)
    s1 = (w[(tractor.name, tractor.axles[1].name)] * l1 - kingpin * sk) / (m1 * G)
    d2 = sum(w[(trailer.name, a.name)] * di for a, di in zip(trailer.axles, d, strict=True)) / (
        m2 * G
    )
    tyre = load_tyre(tractor.axles[1].tyre.path)
    k_tw = (
        sum(
            (p["fx"][1] - p["fx"][0]) / 2e-3
            for p in (
                steady_state(tyre, fz[k], np.array([-1e-3, 1e-3]), 0.0, 0.0, vx=v)
                for k in drive.left + drive.right
            )
        )
        * tractor.axles[1].twin_spacing ** 2
        / 2
    )
    ay = v * v / r1

    def on_trailer(d0):
        forces = [_axle_force(vm, fz, a, (di - d0) / r1, v) for a, di in zip(group, d, strict=True)]
        return forces

    def trailer_moment(d0):
        return d2 * m2 * ay + sum(
            -di * fy + mz for (fy, mz), di in zip(on_trailer(d0), d, strict=True)
        )

    d0 = brentq(trailer_moment, d[0], d[-1], xtol=1e-7)
    f = m2 * ay - sum(fy for fy, _ in on_trailer(d0))

    def tractor_moment(s0):
        fy_r, mz_r = _axle_force(vm, fz, drive, (l1 - s0) / r1, v)
        fy_f = m1 * ay + f - fy_r
        a_f = brentq(lambda a: _axle_force(vm, fz, steer, a, v)[0] - fy_f, -0.3, 0.3, xtol=1e-9)
        mz_f = _axle_force(vm, fz, steer, a_f, v)[1]
        return -l1 * fy_r + sk * f + mz_r + mz_f - k_tw / r1 + s1 * m1 * ay

    s0 = brentq(tractor_moment, 0.5 * l1, 1.5 * l1, xtol=1e-7)
    dc = d.mean()
    return math.sqrt(r1**2 - s0**2 + (sk - s0) ** 2 - d0**2 + (dc - d0) ** 2)
