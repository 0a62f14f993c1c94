"""The beam chassis inside the multibody model, compiled (floating frame; docs/physics.md;
built by :mod:`.beam_build`).

A unit whose chassis is ``beam`` is one body of the tree, its *floating frame*, carrying
the whole unit's frame masses. Each step, after the dynamics:

1. The loads on the frame are collected where they act: every strut's and bushing's force
   at its point, the wrench through every joint of a body hung on the frame (axles, cabin,
   engine, a kingpin) at that body's origin, the frame's own coupling joint, and the
   d'Alembert loads −m (a − g) of the frame's masses lumped at the beam's nodes (with their
   offsets from the neutral axis, turned by the last solve's twist — the roll feedback of
   §2.4 — and their roll inertia). They balance up to the lumping of
   the masses; the remainder is spread over the nodes by mass (``imbalance`` records it).
2. The error estimate (§2.5): the beam is linear in its loads, so the solve would move the
   kept deformation by S (F − F_e), F the collected loads, F_e those the deformation answers
   (a run extrapolates both from its last two solves) and S the solve below. A bound,
   Σ_j w_j |F_j − F_e,j| with w_j the largest deformation the unit load j makes at any node
   in the frames' tolerances (``deflection_tol`` [m], ``twist_tol_deg``), keeps the
   deformation while it is at most 1; otherwise the beam is re-solved (``resolves``).
3. A solve marches the free–free beam (§2.2, §2.3: vertical and lateral bending, twist about
   the neutral axis) and removes the rigid motion by the *reference conditions*: zero
   deflection at the unit's first and last support stations (its coupling or first axle
   group, its last axle group; nodes of the beam) and zero mean twist there. The springs
   on the chassis answer its deformation at once (a mount that moves by δ along its axis
   changes its load by −k δ; a joint rotating about the frame's x axis — an axle's roll with
   its anti-roll bar, the fifth wheel's roll with its lash, the cabin's roll — answers the
   twist φ at its station through its spring), so the solve is implicit in them: with G the
   mounts' compliance (precomputed per frame, each unit load balanced by the frame's
   d'Alembert loads) and K their stiffness (a joint between two frames couples them), the
   mount displacements solve (I + G K) δ = δ₀ + G K δ_last over all frames at once, δ₀
   those of the collected loads, and the loads are corrected by −K (δ − δ_last) before the
   final march. (A lagged,
   explicit coupling diverges once the beam's twist compliance times the suspension's roll
   stiffness exceeds one, as on a long trailer.) What the mount solve leaves out — how the
   changed mount loads change the bodies' accelerations, hence the loads passed through the
   joints and the frames' d'Alembert loads — is converged within the step in a run
   (:func:`truckdyn.assemble.kernel.coupled_beam_step`: the dynamics re-evaluated on the new
   deformation until it stops moving, relaxed by Aitken's factor).
4. The struts' chassis points then move with the deformation at their stations (vertical and
   lateral deflection; the twist moves them about the neutral axis and turns their axes), so
   the forces act on the deformed chassis (in a run, the step's own deformation once the
   coupling is converged; at rest, the equilibrium's rounds). The joints' springs
   and lash act on the angle to the deformed frame (``joint_twist``: the twist at the
   joint's station, taken off the joint's coordinate); the joints themselves (the axles'
   bounce + roll, couplings) stay at their undeformed places, so the deflections at an axle
   are not passed to it, and the joint dampers see no twist rate (the beam is quasi-static).

Stations s run rearward from the chassis front; twist φ is about the frame's forward x axis,
dφ/ds = −T/GJ with T the torque ahead of the station (as in :mod:`truckdyn.chassis.kernel`).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from truckdyn.multibody.dynamics import body_point_acceleration, bushing_force, rnea_passes
from truckdyn.multibody.model import Data, ModelArrays

# columns of the nodal loads: vertical force, couple about y, lateral force, couple about z,
# torque about x [N, N m], frame axes
PV, CY, PL, CZ, TX = range(5)
# columns of the nodal deformation: vertical, lateral deflection [m], twist [rad]
DW, DV, DPHI = range(3)
STRUT_MOUNT, JOINT_MOUNT = 0, 1


class BeamArrays(NamedTuple):
    """The beam frames of a vehicle (nf of them, nn nodes in all), flat."""

    body: np.ndarray  # int64[nf], the frame body
    c: np.ndarray  # float64[nf], station of the body frame's x = 0: s = c − x
    z_na: np.ndarray  # float64[nf], neutral axis height in the body frame [m]
    ptr: np.ndarray  # int64[nf + 1], node range of each frame
    s: np.ndarray  # float64[nn], node stations [m]
    inv_eiv: np.ndarray  # float64[nn], 1/EI vertical of the segment after each node
    inv_eil: np.ndarray  # float64[nn], 1/EI lateral
    inv_gj: np.ndarray  # float64[nn], 1/GJ
    m: np.ndarray  # float64[nn], lumped mass [kg]
    my: np.ndarray  # float64[nn], Σ m y [kg m]
    mz: np.ndarray  # float64[nn], Σ m (z − z_na) [kg m]
    j: np.ndarray  # float64[nn], roll inertia about the neutral axis [kg m²]
    ref: np.ndarray  # float64[nf, 2], reference stations
    tol: np.ndarray  # float64[nf, 3], deformation tolerances: deflection [m], twist [rad];
    #                  the roll feedback's couple [N m]
    weight: np.ndarray  # float64[nn, 5], the error estimate's weights [1/N, 1/(N m)]: the
    #                     largest deformation a unit nodal load makes anywhere, in tolerances
    strut_frame: np.ndarray  # int64[ns], frame index of the strut's body a (-1: none)
    mount_ptr: np.ndarray  # int64[nf + 1], range of each frame's mounts
    mount_kind: np.ndarray  # int64[nm], STRUT_MOUNT (a spring along y or z), JOINT_MOUNT
    mount_ref: np.ndarray  # int64[nm], the strut, or the jt_* row of the joint rotation
    mount_k: np.ndarray  # float64[nm], a strut's rate [N/m] (joints: from the joint)
    mount_node: np.ndarray  # int64[nm], the node before the mount's station
    mount_t: np.ndarray  # float64[nm], the station's fraction of that segment
    mount_c: np.ndarray  # float64[nm, 3], its displacement = c · (w, v, φ) there; a unit
    #                      load there is c · (vertical, lateral force, torque)
    g_ptr: np.ndarray  # int64[nf + 1], start of each frame's compliance block in ``g``
    g: np.ndarray  # float64[Σ nm_f²], mount compliance [m/N, rad/(N m)] (row: displaced,
    #                col: loaded)
    body_frame: np.ndarray  # int64[nb], frame index of the body's parent (-1: none)
    frame_of: np.ndarray  # int64[nb], frame index of the body itself (-1: not a frame)
    jt_dof: np.ndarray  # int64[nj], a joint rotation about a frame's x axis (its v index)
    jt_frame: np.ndarray  # int64[nj], that frame
    jt_station: np.ndarray  # float64[nj], the joint's station on it [m]
    jt_sign: np.ndarray  # float64[nj], +1: the frame carries the joint, −1: it is the child


class BeamWork(NamedTuple):
    """Per-run beam state: nodal ``deformation`` (nn, 3); ``expected`` (nn, 5) the loads it
    answers (a solve's loads corrected by its mounts' response, whose march it is; or
    extrapolated with it by :func:`truckdyn.assemble.kernel.predict_beam`); ``solved`` and
    ``shape`` the loads and deformation of a run's last solve, ``older`` and ``older_shape``
    those of the solve before, ``solved_at`` (2,) the step counts of the two (older, last);
    scratch ``loads`` (nn, 5); each strut's chassis-point ``mount`` displacement (ns, 3: Δy,
    Δz [m], φ [rad], frame axes), ``imbalance`` (nf,) the largest balance correction [N];
    ``joint_twist`` (nv) the deformation's roll at the joints' stations as seen by their
    rotation coordinates [rad]; scratch ``tau`` (nv), ``k`` (nm, nm) and ``b`` (nm, 2) of
    the mount solve, whose factorised I + G K is kept in ``lu`` and ``pivot`` with the K it
    was factorised for, ``k_lu`` (refactorised only when a lash engages or lets go);
    ``inertia`` (nb, 6, 6) and ``bias`` (nb, 6), the bodies' inertias and bias forces of the
    last kinematics, kept before the forward dynamics overwrites them (empty without a
    frame: :func:`keep_body_terms`); ``couple`` (nb) the roll feedback's resultant on each
    frame body, about its x axis [N m] (:func:`collect_loads`; zero on other bodies),
    ``couple_last`` (nb) the one of the step before and ``couple_used`` (nb) the one the
    last evaluation of the dynamics used; ``residual`` (nn, 3) the last coupling
    iteration's deformation change, scaled by the tolerances, and ``omega`` (1,) its
    relaxation factor (kept from step to step); ``counts`` (3): steps, re-solves, coupling
    iterations of a run; ``error`` (1,) the last error estimate (the bound on the kept
    deformation's error, in tolerances)."""

    deformation: np.ndarray
    solved: np.ndarray
    shape: np.ndarray
    older: np.ndarray
    older_shape: np.ndarray
    solved_at: np.ndarray
    expected: np.ndarray
    loads: np.ndarray
    mount: np.ndarray
    counts: np.ndarray
    imbalance: np.ndarray
    tau: np.ndarray
    b: np.ndarray
    previous: np.ndarray
    joint_twist: np.ndarray
    k: np.ndarray
    lu: np.ndarray
    pivot: np.ndarray
    k_lu: np.ndarray
    inertia: np.ndarray
    bias: np.ndarray
    couple: np.ndarray
    couple_last: np.ndarray
    couple_used: np.ndarray
    residual: np.ndarray
    omega: np.ndarray
    error: np.ndarray


def new_beam_work(ba: BeamArrays, ns: int, nb: int, nv: int) -> BeamWork:
    nn, nm = ba.s.shape[0], ba.mount_kind.shape[0]
    kept = nb if ba.body.shape[0] > 0 else 0
    return BeamWork(
        deformation=np.zeros((nn, 3)),
        solved=np.zeros((nn, 5)),
        shape=np.zeros((nn, 3)),
        older=np.zeros((nn, 5)),
        older_shape=np.zeros((nn, 3)),
        solved_at=np.zeros(2),
        expected=np.full((nn, 5), np.inf),  # nothing solved yet: the first step solves
        loads=np.zeros((nn, 5)),
        mount=np.zeros((ns, 3)),
        counts=np.zeros(3, dtype=np.int64),
        imbalance=np.zeros(ba.body.shape[0]),
        tau=np.zeros(nv),
        b=np.zeros((nm, 2)),
        previous=np.zeros((nn, 3)),
        joint_twist=np.zeros(nv),
        k=np.zeros((nm, nm)),
        lu=np.zeros((nm, nm)),
        pivot=np.zeros(nm, dtype=np.int64),
        k_lu=np.full((nm, nm), np.nan),  # never factorised
        inertia=np.zeros((kept, 6, 6)),
        bias=np.zeros((kept, 6)),
        couple=np.zeros(kept),
        couple_last=np.zeros(kept),
        couple_used=np.zeros(kept),
        residual=np.zeros((nn, 3)),
        omega=np.ones(1),
        error=np.zeros(1),
    )


@njit(cache=True, inline="always")
def keep_body_terms(d: Data, bw: BeamWork) -> None:
    """Keeps the bodies' inertias and bias forces of the last kinematics (the forward
    dynamics turns them into articulated ones; :func:`beam_step`'s RNEA needs them)."""
    for i in range(bw.bias.shape[0]):
        for a in range(6):
            bw.bias[i, a] = d.pa[i, a]
            for b in range(6):
                bw.inertia[i, a, b] = d.IA[i, a, b]


@njit(cache=True, inline="always")
def _locate(nodes: np.ndarray, lo: int, hi: int, s: float) -> tuple:
    """Segment index and fraction of station s among the node stations ``nodes[lo:hi]``
    (clamped to them). The helpers here take arrays, not the BeamArrays tuple: a compiled
    call passing the tuple costs ≈ 0.5 µs in reference counting."""
    hi -= 1
    if s <= nodes[lo]:
        return lo, 0.0
    if s >= nodes[hi]:
        return hi - 1, 1.0
    while hi - lo > 1:  # bisection: nodes[lo] < s <= nodes[hi]
        mid = (lo + hi) >> 1
        if nodes[mid] < s:
            lo = mid
        else:
            hi = mid
    return lo, (s - nodes[lo]) / (nodes[lo + 1] - nodes[lo])


@njit(cache=True, inline="always")
def _add_load(ba: BeamArrays, d: Data, f: int, loads: np.ndarray, deformation: np.ndarray,
              px: float, py: float, pz: float, fx: float, fy: float, fz: float, nx: float,
              ny: float, nz: float) -> float:  # fmt: skip
    """A world-axes force at the point p (relative to ``d.origin``) of the undeformed frame
    plus a couple n, on frame f: the point turned with the section's twist (see
    :func:`_add_local`, whose feedback torque it returns)."""
    i = ba.body[f]
    R = d.R[i]
    rx, ry, rz = px - d.r[i, 0], py - d.r[i, 1], pz - d.r[i, 2]
    lx = R[0, 0] * rx + R[1, 0] * ry + R[2, 0] * rz
    ly = R[0, 1] * rx + R[1, 1] * ry + R[2, 1] * rz
    lz = R[0, 2] * rx + R[1, 2] * ry + R[2, 2] * rz - ba.z_na[f]
    gx = R[0, 0] * fx + R[1, 0] * fy + R[2, 0] * fz
    gy = R[0, 1] * fx + R[1, 1] * fy + R[2, 1] * fz
    gz = R[0, 2] * fx + R[1, 2] * fy + R[2, 2] * fz
    return _add_local(
        ba,
        f,
        loads,
        deformation,
        1.0,
        lx,
        ly,
        lz,
        gx,
        gy,
        gz,
        R[0, 0] * nx + R[1, 0] * ny + R[2, 0] * nz,
        R[0, 1] * nx + R[1, 1] * ny + R[2, 1] * nz,
        R[0, 2] * nx + R[1, 2] * ny + R[2, 2] * nz,
    )


@njit(cache=True, inline="always")
def _add_local(ba: BeamArrays, f: int, loads: np.ndarray, deformation: np.ndarray,
               turn: float, lx: float, ly: float, lz: float, gx: float, gy: float, gz: float,
               nx: float, ny: float, nz: float) -> float:  # fmt: skip
    """As :func:`_add_load`, in frame axes: the force g and couple n at the undeformed
    point (lx, ly, lz above the neutral axis), split between the two nodes around its
    station. With ``turn`` 1 the point turns with the section's twist φ (``deformation``)
    about the neutral axis, to (ly − lz φ, lz + ly φ): the roll feedback of §2.4 for the
    loads the frame carries (a suspension's at its roll centre: −W (h − z_na) φ); 0: the
    point is already where the deformation put it. Returns the torque about x the turn
    added [N m]."""
    k, t = _locate(ba.s, ba.ptr[f], ba.ptr[f + 1], ba.c[f] - lx)
    phi = turn * ((1.0 - t) * deformation[k, DPHI] + t * deformation[k + 1, DPHI])
    feedback = -phi * (lz * gz + ly * gy)
    ly, lz = ly - lz * phi, lz + ly * phi
    cx = nx + ly * gz - lz * gy
    cy = ny + lz * gx
    cz = nz - ly * gx
    for node, w in ((k, 1.0 - t), (k + 1, t)):
        loads[node, PV] += w * gz
        loads[node, PL] += w * gy
        loads[node, TX] += w * cx
        loads[node, CY] += w * cy
        loads[node, CZ] += w * cz
    return feedback


@njit(cache=True, inline="always")
def collect_loads(m: ModelArrays, ba: BeamArrays, d: Data, st_pa: np.ndarray,
                  strut_points: np.ndarray, strut_force: np.ndarray,
                  bw: BeamWork) -> None:  # fmt: skip
    """Step 1 of the module docstring, after :func:`rnea_passes` (joint wrenches in ``d.pa``,
    accelerations with gravity in ``d.acc``): every frame's nodal loads into ``bw.loads``.
    ``st_pa`` (ns, 3) are the struts' chassis points (body a's axes, undeformed),
    ``strut_points`` and ``strut_force`` (ns, 3) their points on body b and world-axes
    forces on it: on the frame they act at the chassis point, where the deformation moved
    it (``bw.mount``). The roll feedback's resultant on each frame (the torque the twist
    adds: the masses' turned arms, the joints' turned points, the struts' moved points) goes
    into ``bw.couple``, for the frame body's dynamics (:func:`apply_feedback`): the
    multibody tree has its loads on the undeformed frame."""
    loads = bw.loads
    loads[:, :] = 0.0
    bw.couple[:] = 0.0
    for e in range(strut_force.shape[0]):
        f = ba.strut_frame[e]
        if f >= 0:
            i = ba.body[f]
            R = d.R[i]
            fx, fy, fz = -strut_force[e, 0], -strut_force[e, 1], -strut_force[e, 2]
            gy = R[0, 1] * fx + R[1, 1] * fy + R[2, 1] * fz
            gz = R[0, 2] * fx + R[1, 2] * fy + R[2, 2] * fz
            ly, lz = st_pa[e, 1] + bw.mount[e, 0], st_pa[e, 2] + bw.mount[e, 1] - ba.z_na[f]
            _add_local(
                ba,
                f,
                loads,
                bw.deformation,
                0.0,
                st_pa[e, 0],
                ly,
                lz,
                R[0, 0] * fx + R[1, 0] * fy + R[2, 0] * fz,
                gy,
                gz,
                0.0,
                0.0,
                0.0,
            )
            rx = strut_points[e, 0] - d.r[i, 0]
            ry = strut_points[e, 1] - d.r[i, 1]
            rz = strut_points[e, 2] - d.r[i, 2]
            by = R[0, 1] * rx + R[1, 1] * ry + R[2, 1] * rz  # the tree's point, b's
            bz = R[0, 2] * rx + R[1, 2] * ry + R[2, 2] * rz - ba.z_na[f]
            bw.couple[i] += (ly - by) * gz - (lz - bz) * gy
    for e in range(m.bu_a.shape[0]):
        for body, sign in ((m.bu_a[e], -1.0), (m.bu_b[e], 1.0)):
            if body >= 0 and ba.frame_of[body] >= 0:
                px, py, pz, fx, fy, fz, _ = bushing_force(m, d, e)
                bw.couple[body] += _add_load(
                    ba,
                    d,
                    ba.frame_of[body],
                    loads,
                    bw.deformation,
                    px,
                    py,
                    pz,
                    sign * fx,
                    sign * fy,
                    sign * fz,
                    0.0,
                    0.0,
                    0.0,
                )
    for c in range(m.parent.shape[0]):
        for f, sign in ((ba.body_frame[c], -1.0), (ba.frame_of[c] if m.parent[c] >= 0 else -1,
                                                    1.0)):  # fmt: skip
            if f < 0:
                continue
            F0, F1, F2 = sign * d.pa[c, 0], sign * d.pa[c, 1], sign * d.pa[c, 2]
            rx, ry, rz = d.r[c, 0], d.r[c, 1], d.r[c, 2]
            n0 = sign * d.pa[c, 3] - (ry * F2 - rz * F1)
            n1 = sign * d.pa[c, 4] - (rz * F0 - rx * F2)
            n2 = sign * d.pa[c, 5] - (rx * F1 - ry * F0)
            bw.couple[ba.body[f]] += _add_load(
                ba, d, f, loads, bw.deformation, rx, ry, rz, F0, F1, F2, n0, n1, n2
            )
    for f in range(ba.body.shape[0]):
        i = ba.body[f]
        R = d.R[i]
        al = R[0, 0] * d.acc[i, 3] + R[1, 0] * d.acc[i, 4] + R[2, 0] * d.acc[i, 5]
        # a rigid body's point acceleration is affine in the point: at the neutral axis it
        # is g0 + x·g1 (frame axes) with x = c − s
        g0 = _frame_acceleration(d, i, R, 0.0, ba.z_na[f])
        g1 = _frame_acceleration(d, i, R, 1.0, ba.z_na[f])
        for n in range(ba.ptr[f], ba.ptr[f + 1]):
            x = ba.c[f] - ba.s[n]
            gx = g0[0] + x * (g1[0] - g0[0])
            gy = g0[1] + x * (g1[1] - g0[1])
            gz = g0[2] + x * (g1[2] - g0[2])
            loads[n, PV] -= ba.m[n] * gz
            loads[n, PL] -= ba.m[n] * gy
            loads[n, TX] += -ba.my[n] * gz + ba.mz[n] * gy - ba.j[n] * al
            # roll feedback (MODEL §2.4): the section's masses turn with its twist φ about
            # the neutral axis, so their weight and inertia act on moved arms
            feedback = bw.deformation[n, DPHI] * (ba.mz[n] * gz + ba.my[n] * gy)
            loads[n, TX] += feedback
            bw.couple[i] += feedback
            loads[n, CY] -= ba.mz[n] * gx
            loads[n, CZ] += ba.my[n] * gx
        _balance(ba, f, bw)


@njit(cache=True, inline="always")
def apply_feedback(d: Data, bw: BeamWork, fext: np.ndarray) -> None:
    """Adds each frame body's roll-feedback couple (``bw.couple``, of the last collection)
    to its wrench in ``fext``: the twisted frame's loads, resultant on the rigid body."""
    for i in range(bw.couple.shape[0]):
        c = bw.couple[i]
        if c != 0.0:
            fext[i, 3] += c * d.R[i, 0, 0]
            fext[i, 4] += c * d.R[i, 1, 0]
            fext[i, 5] += c * d.R[i, 2, 0]


@njit(cache=True, inline="always")
def _frame_acceleration(d: Data, i: int, R: np.ndarray, x: float, z: float) -> tuple:
    """Body i's point (x, 0, z) of its frame: acceleration with gravity, in its axes."""
    ax, ay, az = body_point_acceleration(d, i, x, 0.0, z)
    return (R[0, 0] * ax + R[1, 0] * ay + R[2, 0] * az, R[0, 1] * ax + R[1, 1] * ay
            + R[2, 1] * az, R[0, 2] * ax + R[1, 2] * ay + R[2, 2] * az)  # fmt: skip


@njit(cache=True)
def _balance(ba: BeamArrays, f: int, bw: BeamWork) -> None:
    """Spreads the unbalanced resultant of frame f's loads over its nodes by mass (a load
    m (α + β s) per plane that cancels the force and the moment about s = 0; the torque by
    roll inertia), as the d'Alembert loads of the frame's rigid acceleration would."""
    loads = bw.loads
    lo, hi = ba.ptr[f], ba.ptr[f + 1]
    worst = 0.0
    for p, c, sgn in ((PV, CY, -1.0), (PL, CZ, 1.0)):
        F, M, m0, m1, m2 = 0.0, 0.0, 0.0, 0.0, 0.0
        for n in range(lo, hi):
            F += loads[n, p]
            M += loads[n, p] * ba.s[n] - sgn * loads[n, c]
            m0 += ba.m[n]
            m1 += ba.m[n] * ba.s[n]
            m2 += ba.m[n] * ba.s[n] ** 2
        det = m0 * m2 - m1 * m1
        alpha = (F * m2 - M * m1) / det
        beta = (M * m0 - F * m1) / det
        for n in range(lo, hi):
            loads[n, p] -= ba.m[n] * (alpha + beta * ba.s[n])
        worst = max(worst, abs(F))
    T, J, M = 0.0, 0.0, 0.0
    for n in range(lo, hi):
        T += loads[n, TX]
        J += ba.j[n]
        M += ba.m[n]
    for n in range(lo, hi):
        loads[n, TX] -= T * (ba.j[n] / J if J > 0.0 else ba.m[n] / M)
    bw.imbalance[f] = worst


@njit(cache=True, inline="always")
def _value_at(nodes: np.ndarray, lo: int, hi: int, col: int, deformation: np.ndarray,
              s: float) -> float:  # fmt: skip
    """Column ``col`` of the deformation at station s, linear between the nodes."""
    k, t = _locate(nodes, lo, hi, s)
    return (1.0 - t) * deformation[k, col] + t * deformation[k + 1, col]


@njit(cache=True, inline="always")
def march(ba: BeamArrays, f: int, loads: np.ndarray, deformation: np.ndarray) -> None:
    """Step 3: frame f's free–free deflections and twist from its nodal loads, less the rigid
    motion of the reference conditions, into ``deformation``."""
    lo, hi = ba.ptr[f], ba.ptr[f + 1]
    for p, c, col, inv, sgn in ((PV, CY, DW, ba.inv_eiv, -1.0), (PL, CZ, DV, ba.inv_eil, 1.0)):
        V, M, th, w = 0.0, 0.0, 0.0, 0.0
        for n in range(lo, hi):
            deformation[n, col] = w
            V += loads[n, p]
            M += sgn * loads[n, c]
            if n < hi - 1:
                ell = ba.s[n + 1] - ba.s[n]
                w += th * ell + (M * ell**2 / 2.0 + V * ell**3 / 6.0) * inv[n]
                th += (M * ell + V * ell**2 / 2.0) * inv[n]
                M += V * ell
    T, phi = 0.0, 0.0
    for n in range(lo, hi):
        deformation[n, DPHI] = phi
        T += loads[n, TX]
        if n < hi - 1:
            phi -= T * (ba.s[n + 1] - ba.s[n]) * ba.inv_gj[n]
    r1, r2 = ba.ref[f, 0], ba.ref[f, 1]
    for col in (DW, DV):
        w1 = _value_at(ba.s, lo, hi, col, deformation, r1)
        w2 = _value_at(ba.s, lo, hi, col, deformation, r2)
        for n in range(lo, hi):
            deformation[n, col] -= w1 + (w2 - w1) * (ba.s[n] - r1) / (r2 - r1)
    mean = 0.5 * (_value_at(ba.s, lo, hi, DPHI, deformation, r1)
                  + _value_at(ba.s, lo, hi, DPHI, deformation, r2))  # fmt: skip
    for n in range(lo, hi):
        deformation[n, DPHI] -= mean


@njit(cache=True, inline="always")
def move_mounts(ba: BeamArrays, st_pa: np.ndarray, bw: BeamWork) -> None:
    """Step 4: each strut's chassis-point displacement (Δy, Δz, φ) from the deformation, and
    the twist each joint rotating about a frame's x axis sees at its station (the joint's
    springs and lash act on the relative angle to the deformed frame)."""
    bw.joint_twist[:] = 0.0
    for k in range(ba.jt_dof.shape[0]):
        f = ba.jt_frame[k]
        bw.joint_twist[ba.jt_dof[k]] += ba.jt_sign[k] * _value_at(
            ba.s, ba.ptr[f], ba.ptr[f + 1], DPHI, bw.deformation, ba.jt_station[k]
        )
    for e in range(st_pa.shape[0]):
        f = ba.strut_frame[e]
        if f < 0:
            continue
        s = ba.c[f] - st_pa[e, 0]
        lo, hi = ba.ptr[f], ba.ptr[f + 1]
        w = _value_at(ba.s, lo, hi, DW, bw.deformation, s)
        v = _value_at(ba.s, lo, hi, DV, bw.deformation, s)
        phi = _value_at(ba.s, lo, hi, DPHI, bw.deformation, s)
        bw.mount[e, 0] = v - (st_pa[e, 2] - ba.z_na[f]) * phi
        bw.mount[e, 1] = w + st_pa[e, 1] * phi
        bw.mount[e, 2] = phi


@njit(cache=True, inline="always")
def _measure(ba: BeamArrays, i: int, deformation: np.ndarray) -> float:
    """Mount i's displacement: a strut's chassis point along its axis [m] (y or z), a joint
    rotation's twist at its station [rad]."""
    k, t = ba.mount_node[i], ba.mount_t[i]
    out = 0.0
    for col, dof in ((0, DW), (1, DV), (2, DPHI)):
        out += ba.mount_c[i, col] * ((1.0 - t) * deformation[k, dof]
                                     + t * deformation[k + 1, dof])  # fmt: skip
    return out


@njit(cache=True, inline="always")
def _mount_load(ba: BeamArrays, i: int, scale: float, loads: np.ndarray) -> None:
    """Adds ``scale`` at mount i: N along a strut's axis at its chassis point, N m about the
    frame's x axis at a joint rotation's station (the reciprocal of :func:`_measure`)."""
    k, t = ba.mount_node[i], ba.mount_t[i]
    for node, w in ((k, 1.0 - t), (k + 1, t)):
        loads[node, PV] += w * scale * ba.mount_c[i, 0]
        loads[node, PL] += w * scale * ba.mount_c[i, 1]
        loads[node, TX] += w * scale * ba.mount_c[i, 2]


@njit(cache=True)
def _mount_stiffness(m: ModelArrays, ba: BeamArrays, ea, q: np.ndarray, bw: BeamWork,
                     lash: bool) -> None:  # fmt: skip
    """The mounts' stiffness K into ``bw.k``: a strut's rate on the diagonal; a joint
    rotation's spring (and, with ``lash``, its lash spring when engaged) k on
    θ = q − Σ u φ(station), the sum over the frames it touches (u = ±1): k u_a u_b."""
    k = bw.k
    k[:, :] = 0.0
    nm = ba.mount_kind.shape[0]
    for i in range(nm):
        if ba.mount_kind[i] != JOINT_MOUNT:
            k[i, i] = ba.mount_k[i]
            continue
        dof = ba.jt_dof[ba.mount_ref[i]]
        rate = m.stiffness[dof]
        for e in range(ea.ls_iv.shape[0]):
            if (lash and ea.ls_iv[e] == dof
                    and abs(q[ea.ls_iq[e]] - bw.joint_twist[dof]) > ea.ls_lash[e]):  # fmt: skip
                rate += ea.ls_k[e]
        for j in range(nm):
            if ba.mount_kind[j] == JOINT_MOUNT and ba.jt_dof[ba.mount_ref[j]] == dof:
                k[i, j] = rate * ba.jt_sign[ba.mount_ref[i]] * ba.jt_sign[ba.mount_ref[j]]


@njit(cache=True)
def _factorise(ba: BeamArrays, bw: BeamWork) -> None:
    """I + G K into ``bw.lu`` as its LU factors with partial pivoting (``bw.pivot``: the row
    swapped into each column), for the K in ``bw.k``, which ``bw.k_lu`` keeps."""
    nm = ba.mount_kind.shape[0]
    a, k = bw.lu, bw.k
    a[:, :] = 0.0
    for f in range(ba.body.shape[0]):  # G is block-diagonal, one block per frame
        lo, hi, g0 = ba.mount_ptr[f], ba.mount_ptr[f + 1], ba.g_ptr[f]
        n = hi - lo
        for col in range(lo, hi):
            for j in range(nm):
                kv = k[col, j]
                if kv != 0.0:  # K is sparse: the struts' diagonal, a joint's few entries
                    for i in range(lo, hi):
                        a[i, j] += ba.g[g0 + (i - lo) * n + (col - lo)] * kv
    for i in range(nm):
        a[i, i] += 1.0
        for j in range(nm):
            bw.k_lu[i, j] = k[i, j]
    for c in range(nm):
        p = c
        for r in range(c + 1, nm):
            if abs(a[r, c]) > abs(a[p, c]):
                p = r
        bw.pivot[c] = p
        for col in range(nm):
            a[c, col], a[p, col] = a[p, col], a[c, col]
        for r in range(c + 1, nm):
            w = a[r, c] / a[c, c]
            a[r, c] = w
            if w != 0.0:  # the frames' blocks stay apart unless a joint couples them
                for col in range(c + 1, nm):
                    a[r, col] -= w * a[c, col]


@njit(cache=True)
def _solve_mounts(m: ModelArrays, ba: BeamArrays, ea, q: np.ndarray, bw: BeamWork,
                  lash: bool) -> None:  # fmt: skip
    """Step 3's mount solve over every frame at once (a joint may join two frames):
    corrects ``bw.loads`` by −K (δ − δ_last), δ from (I + G K) δ = δ₀ + G K δ_last
    (δ_last: the mounts' displacement by ``bw.previous``)."""
    nm = ba.mount_kind.shape[0]
    if nm == 0:
        return
    b, k, a = bw.b, bw.k, bw.lu
    _mount_stiffness(m, ba, ea, q, bw, lash)
    same = True
    for i in range(nm):
        for j in range(nm):
            if k[i, j] != bw.k_lu[i, j]:
                same = False
    if not same:
        _factorise(ba, bw)
    for f in range(ba.body.shape[0]):
        march(ba, f, bw.loads, bw.deformation)
        for i in range(ba.mount_ptr[f], ba.mount_ptr[f + 1]):
            b[i, 0] = _measure(ba, i, bw.deformation)
            b[i, 1] = _measure(ba, i, bw.previous)
    x = b[:, 0]  # δ₀ + G K δ_last, solved in place; b[:, 1] (δ_last) is left as it is
    for f in range(ba.body.shape[0]):
        lo, hi, g0 = ba.mount_ptr[f], ba.mount_ptr[f + 1], ba.g_ptr[f]
        n = hi - lo
        for col in range(lo, hi):
            kd = 0.0
            for j in range(nm):
                kd += k[col, j] * b[j, 1]
            if kd != 0.0:
                for i in range(lo, hi):
                    x[i] += ba.g[g0 + (i - lo) * n + (col - lo)] * kd
    for c in range(nm):  # the factorisation's row swaps (whole rows, L's too), in order
        p = bw.pivot[c]
        x[c], x[p] = x[p], x[c]
    for c in range(nm):  # then forward substitution with L
        for r in range(c + 1, nm):
            x[r] -= a[r, c] * x[c]
    for c in range(nm - 1, -1, -1):
        t = x[c]
        for col in range(c + 1, nm):
            t -= a[c, col] * x[col]
        x[c] = t / a[c, c]
    for f in range(ba.body.shape[0]):
        for i in range(ba.mount_ptr[f], ba.mount_ptr[f + 1]):
            dF = 0.0
            for j in range(nm):
                dF -= k[i, j] * (x[j] - b[j, 1])
            _mount_load(ba, i, dF, bw.loads)
        imbalance = bw.imbalance[f]
        _balance(ba, f, bw)  # the corrections, like G's unit loads, balanced by d'Alembert
        bw.imbalance[f] = imbalance


@njit(cache=True)
def solve_beam(m: ModelArrays, ba: BeamArrays, ea, q: np.ndarray, bw: BeamWork,
               lash: bool) -> None:  # fmt: skip
    """Step 3 on the collected ``bw.loads`` at the deformation ``bw.previous``: the mount
    solve, then the march of the corrected loads into ``bw.deformation``."""
    _solve_mounts(m, ba, ea, q, bw, lash)
    for f in range(ba.body.shape[0]):
        march(ba, f, bw.loads, bw.deformation)


@njit(cache=True)
def error_estimate(ba: BeamArrays, bw: BeamWork) -> float:
    """The error estimate (§2.5): a bound on how far the present deformation is from the
    solve of the collected loads, in tolerances (≤ 1: within them at every node). For the
    linear beam the solve's change is S (F − F_e), F the collected loads and F_e those the
    deformation answers (``bw.expected``), S the solve with the mounts' springs; so
    |Δ deformation_i| / tol_i ≤ Σ_j w_j |F_j − F_e,j| with w_j = max_i |S_ij| / tol_i
    (``ba.weight``). Stops adding once past 1."""
    e = 0.0
    loads, expected, w = bw.loads, bw.expected, ba.weight
    for n in range(loads.shape[0]):
        for c in range(5):
            e += w[n, c] * abs(loads[n, c] - expected[n, c])
        if not e <= 1.0:  # nan (nothing solved yet) too
            return np.inf
    return e


@njit(cache=True, inline="always")
def beam_step(m: ModelArrays, ba: BeamArrays, ea, d: Data, q: np.ndarray, v: np.ndarray,
              qdd: np.ndarray, strut_points: np.ndarray, strut_force: np.ndarray,
              fext: np.ndarray, bw: BeamWork, force: bool) -> bool:  # fmt: skip
    """Steps 1–4 after an evaluation of the dynamics at (q, v) (``fext`` its total external
    wrenches, ``qdd`` its accelerations; ``ea`` the vehicle's ElementArrays). Re-solves when
    the error estimate is beyond the tolerances (or ``force``); returns whether it did."""
    if ba.body.shape[0] == 0:
        return False
    for i in range(bw.bias.shape[0]):  # the forward dynamics left articulated terms there
        for a in range(6):
            d.pa[i, a] = bw.bias[i, a]
            for b in range(6):
                d.IA[i, a, b] = bw.inertia[i, a, b]
    rnea_passes(m, d, qdd, fext, bw.tau)
    collect_loads(m, ba, d, ea.st_pa, strut_points, strut_force, bw)
    bw.error[0] = error_estimate(ba, bw)
    if not force and bw.error[0] <= 1.0:
        return False
    bw.previous[:, :] = bw.deformation
    solve_beam(m, ba, ea, q, bw, True)
    bw.expected[:, :] = bw.loads
    move_mounts(ba, ea.st_pa, bw)
    return True


@njit(cache=True)
def influence_weights(m: ModelArrays, ba: BeamArrays, ea, q: np.ndarray, bw: BeamWork) -> None:
    """The error estimate's weights into ``ba.weight``: for each nodal load component, the
    largest deformation the solve of that unit load (balanced by its frame's d'Alembert
    loads, with the mounts' springs of the pose q, no lash engaged) makes at any node of any
    frame, each in its frame's tolerances."""
    bw.previous[:, :] = 0.0
    for f in range(ba.body.shape[0]):
        for n in range(ba.ptr[f], ba.ptr[f + 1]):
            for c in range(5):
                bw.loads[:, :] = 0.0
                bw.loads[n, c] = 1.0
                _balance(ba, f, bw)
                solve_beam(m, ba, ea, q, bw, False)
                worst = 0.0
                for g in range(ba.body.shape[0]):
                    for i in range(ba.ptr[g], ba.ptr[g + 1]):
                        worst = max(worst, abs(bw.deformation[i, DW]) / ba.tol[g, 0],
                                    abs(bw.deformation[i, DV]) / ba.tol[g, 0],
                                    abs(bw.deformation[i, DPHI]) / ba.tol[g, 1])  # fmt: skip
                ba.weight[n, c] = worst
    bw.deformation[:, :] = 0.0
