"""Recursive rigid-body dynamics of a tree: kinematics, mass matrix (CRBA), inverse dynamics
(RNEA), forward dynamics (ABA), force elements, energies and momentum.

Formulation: every spatial quantity is expressed in world axes at a *floating origin*, the current
position of body 0's origin (re-centred on every call, so precision does not degrade far from the
world origin). With that choice no coordinate transforms are needed between bodies: articulated
and composite inertias are simply added to the parent's. Spatial vectors are ``[linear; angular]``
(motion: velocity of the body point at the floating origin, angular velocity; force: force, moment
about the floating origin).

The ``*_kernel`` / pass functions are compiled (Numba) and write into a :class:`~.model.Data`
workspace; the functions without an underscore are the checked Python API.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from .cholesky import cholesky, cholesky_solve
from .joints import (
    BOUNCE_ROLL,
    FREE,
    JOINT_KINDS,
    PITCH_YAW,
    PRISMATIC,
    REVOLUTE,
    joint_frame,
    spring,
)
from .model import Data, Model, ModelArrays
from .spatial import cross, mul33, mul33v

if any(k.nv > 2 and k.code != FREE for k in JOINT_KINDS.values()):
    raise ImportError("aba_passes handles joints of 0, 1 or 2 axes and the free joint only")


@njit(cache=True, inline="always")
def _column(S: np.ndarray, i: int, c: int, s0: float, s1: float, s2: float, s3: float,
            s4: float, s5: float, qd: float, vJ: tuple) -> tuple:  # fmt: skip
    """Stores motion-subspace column c of body i; returns vJ + column · q̇."""
    S[i, 0, c], S[i, 1, c], S[i, 2, c] = s0, s1, s2
    S[i, 3, c], S[i, 4, c], S[i, 5, c] = s3, s4, s5
    return (vJ[0] + s0 * qd, vJ[1] + s1 * qd, vJ[2] + s2 * qd, vJ[3] + s3 * qd, vJ[4] + s4 * qd,
            vJ[5] + s5 * qd)  # fmt: skip


@njit(cache=True, error_model="numpy")
def kinematics(m: ModelArrays, d: Data, q: np.ndarray, v: np.ndarray) -> None:
    """Pass 1: poses, motion subspaces, velocities, velocity-product accelerations; ``IA`` := body
    inertia (upper triangle; :func:`_mirror` completes it for the kernels that need all of it),
    ``pa`` := gyroscopic bias force ``v ×* I v``."""
    nb = m.parent.shape[0]
    for i in range(nb):
        lam = m.parent[i]
        k, j = m.iq[i], m.iv[i]
        jt = m.jtype[i]
        ax, ay, az = m.axis[i, 0], m.axis[i, 1], m.axis[i, 2]
        RJ, tJ = joint_frame(jt, ax, ay, az, q, k)
        Rpl = (m.plac_rot[i, 0, 0], m.plac_rot[i, 0, 1], m.plac_rot[i, 0, 2],
               m.plac_rot[i, 1, 0], m.plac_rot[i, 1, 1], m.plac_rot[i, 1, 2],
               m.plac_rot[i, 2, 0], m.plac_rot[i, 2, 1], m.plac_rot[i, 2, 2])  # fmt: skip
        if lam < 0:
            if i == 0:
                t0 = mul33v(Rpl, tJ[0], tJ[1], tJ[2])
                for a in range(3):
                    d.origin[a] = m.plac_t[0, a] + t0[a]
            P = Rpl
            ox = m.plac_t[i, 0] - d.origin[0]
            oy = m.plac_t[i, 1] - d.origin[1]
            oz = m.plac_t[i, 2] - d.origin[2]
            vl0 = vl1 = vl2 = vl3 = vl4 = vl5 = 0.0
        else:
            Rl = (d.R[lam, 0, 0], d.R[lam, 0, 1], d.R[lam, 0, 2],
                  d.R[lam, 1, 0], d.R[lam, 1, 1], d.R[lam, 1, 2],
                  d.R[lam, 2, 0], d.R[lam, 2, 1], d.R[lam, 2, 2])  # fmt: skip
            P = mul33(Rl, Rpl)
            o = mul33v(Rl, m.plac_t[i, 0], m.plac_t[i, 1], m.plac_t[i, 2])
            ox, oy, oz = d.r[lam, 0] + o[0], d.r[lam, 1] + o[1], d.r[lam, 2] + o[2]
            vl0, vl1, vl2 = d.vel[lam, 0], d.vel[lam, 1], d.vel[lam, 2]
            vl3, vl4, vl5 = d.vel[lam, 3], d.vel[lam, 4], d.vel[lam, 5]
        R = mul33(P, RJ)
        t = mul33v(P, tJ[0], tJ[1], tJ[2])
        rx, ry, rz = ox + t[0], oy + t[1], oz + t[2]
        for a in range(3):
            for b in range(3):
                d.R[i, a, b] = R[3 * a + b]
        d.r[i, 0], d.r[i, 1], d.r[i, 2] = rx, ry, rz

        # motion subspace (world axes, at the floating origin) and joint velocity vJ = S q̇
        S = d.S
        vJ = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
        if jt == FREE:
            for c in range(3):
                ex, ey, ez = R[c], R[3 + c], R[6 + c]
                w = cross(rx, ry, rz, ex, ey, ez)
                vJ = _column(S, i, c, ex, ey, ez, 0.0, 0.0, 0.0, v[j + c], vJ)
                vJ = _column(S, i, 3 + c, w[0], w[1], w[2], ex, ey, ez, v[j + 3 + c], vJ)
        elif jt == REVOLUTE:
            e = mul33v(P, ax, ay, az)
            w = cross(rx, ry, rz, e[0], e[1], e[2])
            vJ = _column(S, i, 0, w[0], w[1], w[2], e[0], e[1], e[2], v[j], vJ)
        elif jt == PRISMATIC:
            e = mul33v(P, ax, ay, az)
            vJ = _column(S, i, 0, e[0], e[1], e[2], 0.0, 0.0, 0.0, v[j], vJ)
        elif jt == BOUNCE_ROLL:
            vJ = _column(S, i, 0, P[2], P[5], P[8], 0.0, 0.0, 0.0, v[j], vJ)
            w = cross(rx, ry, rz, P[0], P[3], P[6])
            vJ = _column(S, i, 1, w[0], w[1], w[2], P[0], P[3], P[6], v[j + 1], vJ)
        elif jt == PITCH_YAW:
            w = cross(rx, ry, rz, P[1], P[4], P[7])
            vJ = _column(S, i, 0, w[0], w[1], w[2], P[1], P[4], P[7], v[j], vJ)
            w = cross(rx, ry, rz, R[2], R[5], R[8])
            vJ = _column(S, i, 1, w[0], w[1], w[2], R[2], R[5], R[8], v[j + 1], vJ)
        vJ0, vJ1, vJ2, vJ3, vJ4, vJ5 = vJ
        v0, v1, v2 = vl0 + vJ0, vl1 + vJ1, vl2 + vJ2
        w0, w1, w2 = vl3 + vJ3, vl4 + vJ4, vl5 + vJ5
        d.vel[i, 0], d.vel[i, 1], d.vel[i, 2] = v0, v1, v2
        d.vel[i, 3], d.vel[i, 4], d.vel[i, 5] = w0, w1, w2
        # Ṡ q̇ = v_parent ×m vJ (+ (s0 q̇0) ×m (s1 q̇1) for the two-axis chains)
        a1 = cross(vl3, vl4, vl5, vJ0, vJ1, vJ2)
        a2 = cross(vl0, vl1, vl2, vJ3, vJ4, vJ5)
        a3 = cross(vl3, vl4, vl5, vJ3, vJ4, vJ5)
        c0, c1, c2 = a1[0] + a2[0], a1[1] + a2[1], a1[2] + a2[2]
        c3, c4, c5 = a3[0], a3[1], a3[2]
        if jt == BOUNCE_ROLL or jt == PITCH_YAW:
            q0, q1 = v[j], v[j + 1]
            # bias of the intermediate frame (after the first axis): v_parent ×m s0 q̇0
            f1 = cross(vl3, vl4, vl5, S[i, 0, 0], S[i, 1, 0], S[i, 2, 0])
            f2 = cross(vl0, vl1, vl2, S[i, 3, 0], S[i, 4, 0], S[i, 5, 0])
            f3 = cross(vl3, vl4, vl5, S[i, 3, 0], S[i, 4, 0], S[i, 5, 0])
            d.cm[i, 0], d.cm[i, 1], d.cm[i, 2] = (
                q0 * (f1[0] + f2[0]),
                q0 * (f1[1] + f2[1]),
                q0 * (f1[2] + f2[2]),
            )
            d.cm[i, 3], d.cm[i, 4], d.cm[i, 5] = q0 * f3[0], q0 * f3[1], q0 * f3[2]
            b1 = cross(S[i, 3, 0], S[i, 4, 0], S[i, 5, 0], S[i, 0, 1], S[i, 1, 1], S[i, 2, 1])
            b2 = cross(S[i, 0, 0], S[i, 1, 0], S[i, 2, 0], S[i, 3, 1], S[i, 4, 1], S[i, 5, 1])
            b3 = cross(S[i, 3, 0], S[i, 4, 0], S[i, 5, 0], S[i, 3, 1], S[i, 4, 1], S[i, 5, 1])
            qq = q0 * q1
            c0 += qq * (b1[0] + b2[0])
            c1 += qq * (b1[1] + b2[1])
            c2 += qq * (b1[2] + b2[2])
            c3 += qq * b3[0]
            c4 += qq * b3[1]
            c5 += qq * b3[2]
        d.cb[i, 0], d.cb[i, 1], d.cb[i, 2] = c0, c1, c2
        d.cb[i, 3], d.cb[i, 4], d.cb[i, 5] = c3, c4, c5

        # body inertia at the floating origin, world axes
        M = m.mass[i]
        cc = mul33v(R, m.com[i, 0], m.com[i, 1], m.com[i, 2])
        cx, cy, cz = rx + cc[0], ry + cc[1], rz + cc[2]
        Ib = (m.inertia[i, 0, 0], m.inertia[i, 0, 1], m.inertia[i, 0, 2],
              m.inertia[i, 1, 0], m.inertia[i, 1, 1], m.inertia[i, 1, 2],
              m.inertia[i, 2, 0], m.inertia[i, 2, 1], m.inertia[i, 2, 2])  # fmt: skip
        RI = mul33(R, Ib)
        Rt = (R[0], R[3], R[6], R[1], R[4], R[7], R[2], R[5], R[8])
        Ic = mul33(RI, Rt)
        IA = d.IA
        c2sum = cx * cx + cy * cy + cz * cz
        mcx, mcy, mcz = M * cx, M * cy, M * cz
        IA[i, 0, 0], IA[i, 0, 1], IA[i, 0, 2] = M, 0.0, 0.0
        IA[i, 1, 1], IA[i, 1, 2] = M, 0.0
        IA[i, 2, 2] = M
        # top right −m[c]× (the upper triangle only: see _mirror)
        IA[i, 0, 3], IA[i, 0, 4], IA[i, 0, 5] = 0.0, mcz, -mcy
        IA[i, 1, 3], IA[i, 1, 4], IA[i, 1, 5] = -mcz, 0.0, mcx
        IA[i, 2, 3], IA[i, 2, 4], IA[i, 2, 5] = mcy, -mcx, 0.0
        IA[i, 3, 3] = Ic[0] + M * (c2sum - cx * cx)
        IA[i, 3, 4] = Ic[1] - mcx * cy
        IA[i, 3, 5] = Ic[2] - mcx * cz
        IA[i, 4, 4] = Ic[4] + M * (c2sum - cy * cy)
        IA[i, 4, 5] = Ic[5] - mcy * cz
        IA[i, 5, 5] = Ic[8] + M * (c2sum - cz * cz)
        # momentum h = I v, bias pa = v ×* h
        wc = cross(w0, w1, w2, cx, cy, cz)
        h0, h1, h2 = M * (v0 + wc[0]), M * (v1 + wc[1]), M * (v2 + wc[2])
        ch = cross(cx, cy, cz, h0, h1, h2)
        Iw = mul33v(Ic, w0, w1, w2)
        h3, h4, h5 = ch[0] + Iw[0], ch[1] + Iw[1], ch[2] + Iw[2]
        f = cross(w0, w1, w2, h0, h1, h2)
        g = cross(w0, w1, w2, h3, h4, h5)
        e = cross(v0, v1, v2, h0, h1, h2)
        d.pa[i, 0], d.pa[i, 1], d.pa[i, 2] = f[0], f[1], f[2]
        d.pa[i, 3], d.pa[i, 4], d.pa[i, 5] = g[0] + e[0], g[1] + e[1], g[2] + e[2]


@njit(cache=True, inline="always")
def _mirror(d: Data, nb: int) -> None:
    """Completes the body inertias' lower triangles after :func:`kinematics`."""
    for i in range(nb):
        for a in range(6):
            for b in range(a + 1, 6):
                d.IA[i, b, a] = d.IA[i, a, b]


@njit(cache=True, inline="always")
def _wrench_at_origin(d: Data, fext: np.ndarray, i: int) -> tuple:
    """Body i's external wrench (force at its origin, moment; world axes) about the floating
    origin."""
    fx, fy, fz = fext[i, 0], fext[i, 1], fext[i, 2]
    n = cross(d.r[i, 0], d.r[i, 1], d.r[i, 2], fx, fy, fz)
    return fx, fy, fz, fext[i, 3] + n[0], fext[i, 4] + n[1], fext[i, 5] + n[2]


@njit(cache=True, inline="always")
def _axis_acc(
    d: Data,
    i: int,
    k: int,
    jq: int,
    qdd: np.ndarray,
    a0: float,
    a1: float,
    a2: float,
    a3: float,
    a4: float,
    a5: float,
) -> tuple:
    """Pass 3 across axis k of body i: q̈ = u/D − (U/D)ᵀ a (into ``qdd[jq]``); returns a + s q̈."""
    UD, S = d.UD, d.S
    s = d.ud[i, k] - (UD[i, 0, k] * a0 + UD[i, 1, k] * a1 + UD[i, 2, k] * a2 + UD[i, 3, k] * a3
                      + UD[i, 4, k] * a4 + UD[i, 5, k] * a5)  # fmt: skip
    qdd[jq] = s
    return (a0 + S[i, 0, k] * s, a1 + S[i, 1, k] * s, a2 + S[i, 2, k] * s, a3 + S[i, 3, k] * s,
            a4 + S[i, 4, k] * s, a5 + S[i, 5, k] * s)  # fmt: skip


@njit(cache=True, inline="always")
def _aba_step(
    d: Data,
    i: int,
    k: int,
    src: int,
    dst: int,
    tau_k: float,
    c0: float,
    c1: float,
    c2: float,
    c3: float,
    c4: float,
    c5: float,
    arm: float,
) -> None:
    """One 1-DOF step of pass 2 (hand-fused; reads the upper triangle of ``IA[src]``): with
    s = S[i][:, k], U = I s, D = sᵀ U + ``arm``, u = τ − sᵀ p (I, p of slot ``src``), stores U/D in
    ``UD[i][:, k]`` and u/D in ``ud[i][k]``, and adds I − U Uᵀ/D (upper triangle) and
    p + I c + U (u − Uᵀ c)/D to slot ``dst``."""
    IA, pA, S = d.IA, d.pa, d.S
    I00, I01, I02, I03, I04, I05 = (
        IA[src, 0, 0],
        IA[src, 0, 1],
        IA[src, 0, 2],
        IA[src, 0, 3],
        IA[src, 0, 4],
        IA[src, 0, 5],
    )
    I11, I12, I13, I14, I15, I22 = (
        IA[src, 1, 1],
        IA[src, 1, 2],
        IA[src, 1, 3],
        IA[src, 1, 4],
        IA[src, 1, 5],
        IA[src, 2, 2],
    )
    I23, I24, I25, I33, I34, I35 = (
        IA[src, 2, 3],
        IA[src, 2, 4],
        IA[src, 2, 5],
        IA[src, 3, 3],
        IA[src, 3, 4],
        IA[src, 3, 5],
    )
    I44, I45, I55 = IA[src, 4, 4], IA[src, 4, 5], IA[src, 5, 5]
    s0, s1, s2 = S[i, 0, k], S[i, 1, k], S[i, 2, k]
    s3, s4, s5 = S[i, 3, k], S[i, 4, k], S[i, 5, k]
    p0, p1, p2 = pA[src, 0], pA[src, 1], pA[src, 2]
    p3, p4, p5 = pA[src, 3], pA[src, 4], pA[src, 5]
    U0 = I00 * s0 + I01 * s1 + I02 * s2 + I03 * s3 + I04 * s4 + I05 * s5
    U1 = I01 * s0 + I11 * s1 + I12 * s2 + I13 * s3 + I14 * s4 + I15 * s5
    U2 = I02 * s0 + I12 * s1 + I22 * s2 + I23 * s3 + I24 * s4 + I25 * s5
    U3 = I03 * s0 + I13 * s1 + I23 * s2 + I33 * s3 + I34 * s4 + I35 * s5
    U4 = I04 * s0 + I14 * s1 + I24 * s2 + I34 * s3 + I44 * s4 + I45 * s5
    U5 = I05 * s0 + I15 * s1 + I25 * s2 + I35 * s3 + I45 * s4 + I55 * s5
    Dinv = 1.0 / (U0 * s0 + U1 * s1 + U2 * s2 + U3 * s3 + U4 * s4 + U5 * s5 + arm)
    u = tau_k - (s0 * p0 + s1 * p1 + s2 * p2 + s3 * p3 + s4 * p4 + s5 * p5)
    d.ud[i, k] = Dinv * u
    d.UD[i, 0, k], d.UD[i, 1, k], d.UD[i, 2, k] = U0 * Dinv, U1 * Dinv, U2 * Dinv
    d.UD[i, 3, k], d.UD[i, 4, k], d.UD[i, 5, k] = U3 * Dinv, U4 * Dinv, U5 * Dinv
    g = Dinv * (u - (U0 * c0 + U1 * c1 + U2 * c2 + U3 * c3 + U4 * c4 + U5 * c5))
    pA[dst, 0] += p0 + U0 * g + I00 * c0 + I01 * c1 + I02 * c2 + I03 * c3 + I04 * c4 + I05 * c5
    pA[dst, 1] += p1 + U1 * g + I01 * c0 + I11 * c1 + I12 * c2 + I13 * c3 + I14 * c4 + I15 * c5
    pA[dst, 2] += p2 + U2 * g + I02 * c0 + I12 * c1 + I22 * c2 + I23 * c3 + I24 * c4 + I25 * c5
    pA[dst, 3] += p3 + U3 * g + I03 * c0 + I13 * c1 + I23 * c2 + I33 * c3 + I34 * c4 + I35 * c5
    pA[dst, 4] += p4 + U4 * g + I04 * c0 + I14 * c1 + I24 * c2 + I34 * c3 + I44 * c4 + I45 * c5
    pA[dst, 5] += p5 + U5 * g + I05 * c0 + I15 * c1 + I25 * c2 + I35 * c3 + I45 * c4 + I55 * c5
    V = U0 * Dinv
    IA[dst, 0, 0] += I00 - V * U0
    IA[dst, 0, 1] += I01 - V * U1
    IA[dst, 0, 2] += I02 - V * U2
    IA[dst, 0, 3] += I03 - V * U3
    IA[dst, 0, 4] += I04 - V * U4
    IA[dst, 0, 5] += I05 - V * U5
    V = U1 * Dinv
    IA[dst, 1, 1] += I11 - V * U1
    IA[dst, 1, 2] += I12 - V * U2
    IA[dst, 1, 3] += I13 - V * U3
    IA[dst, 1, 4] += I14 - V * U4
    IA[dst, 1, 5] += I15 - V * U5
    V = U2 * Dinv
    IA[dst, 2, 2] += I22 - V * U2
    IA[dst, 2, 3] += I23 - V * U3
    IA[dst, 2, 4] += I24 - V * U4
    IA[dst, 2, 5] += I25 - V * U5
    V = U3 * Dinv
    IA[dst, 3, 3] += I33 - V * U3
    IA[dst, 3, 4] += I34 - V * U4
    IA[dst, 3, 5] += I35 - V * U5
    V = U4 * Dinv
    IA[dst, 4, 4] += I44 - V * U4
    IA[dst, 4, 5] += I45 - V * U5
    V = U5 * Dinv
    IA[dst, 5, 5] += I55 - V * U5


@njit(cache=True, error_model="numpy")
def aba_passes(m: ModelArrays, d: Data, tau: np.ndarray, fext: np.ndarray, qdd: np.ndarray) -> None:
    """Passes 2 and 3 of the articulated-body algorithm after :func:`kinematics`: joint
    accelerations ``qdd`` for generalised forces ``tau`` and external wrenches ``fext``.

    Articulated inertias are kept in their upper triangle; slot nb of ``IA``/``pa`` holds the
    massless intermediate frame of a two-axis joint (two 1-DOF steps, bias ``cm`` before the
    second axis), slot nb + 1 receives what roots pass to the world. A free joint (S invertible)
    passes on Ia = 0 and pa = S⁻ᵀ τ; its body's acceleration is I⁻¹ (pa − p). ``d.armature``
    is added to the D of each 1- and 2-axis joint (M + diag(armature): zero for the plain
    dynamics). Written without array views: each view costs reference counting.
    """
    nb = m.parent.shape[0]
    IA, pA, R, ud = d.IA, d.pa, d.R, d.ud
    for a in range(6):  # the world's sink
        pA[nb + 1, a] = 0.0
        for b in range(6):
            IA[nb + 1, a, b] = 0.0
    for i in range(nb - 1, -1, -1):
        lam = m.parent[i]
        dst = lam if lam >= 0 else nb + 1
        j = m.iv[i]
        n = m.iv[i + 1] - j
        fw = _wrench_at_origin(d, fext, i)
        for a in range(6):
            pA[i, a] -= fw[a]
        if m.jtype[i] == FREE:
            # joint wrench in world axes at the floating origin: S⁻ᵀ τ
            F0 = R[i, 0, 0] * tau[j] + R[i, 0, 1] * tau[j + 1] + R[i, 0, 2] * tau[j + 2]
            F1 = R[i, 1, 0] * tau[j] + R[i, 1, 1] * tau[j + 1] + R[i, 1, 2] * tau[j + 2]
            F2 = R[i, 2, 0] * tau[j] + R[i, 2, 1] * tau[j + 1] + R[i, 2, 2] * tau[j + 2]
            n0 = R[i, 0, 0] * tau[j + 3] + R[i, 0, 1] * tau[j + 4] + R[i, 0, 2] * tau[j + 5]
            n1 = R[i, 1, 0] * tau[j + 3] + R[i, 1, 1] * tau[j + 4] + R[i, 1, 2] * tau[j + 5]
            n2 = R[i, 2, 0] * tau[j + 3] + R[i, 2, 1] * tau[j + 4] + R[i, 2, 2] * tau[j + 5]
            rf = cross(d.r[i, 0], d.r[i, 1], d.r[i, 2], F0, F1, F2)
            n0, n1, n2 = n0 + rf[0], n1 + rf[1], n2 + rf[2]
            pA[dst, 0] += F0
            pA[dst, 1] += F1
            pA[dst, 2] += F2
            pA[dst, 3] += n0
            pA[dst, 4] += n1
            pA[dst, 5] += n2
            ud[i, 0], ud[i, 1], ud[i, 2] = F0 - pA[i, 0], F1 - pA[i, 1], F2 - pA[i, 2]
            ud[i, 3], ud[i, 4], ud[i, 5] = n0 - pA[i, 3], n1 - pA[i, 4], n2 - pA[i, 5]
            L, x = d.W, d.u6  # body acceleration I⁻¹ (S⁻ᵀ τ − p), used in pass 3
            for a in range(6):
                x[a] = ud[i, a]
                for b in range(a, 6):
                    L[b, a] = IA[i, a, b]
            cholesky(L, 6)
            cholesky_solve(L, 6, x)
            for a in range(6):
                ud[i, a] = x[a]
        elif n == 1:
            _aba_step(d, i, 0, i, dst, tau[j], d.cb[i, 0], d.cb[i, 1], d.cb[i, 2], d.cb[i, 3],
                      d.cb[i, 4], d.cb[i, 5], d.armature[j])  # fmt: skip
        elif n == 2:  # second axis into the massless intermediate frame (slot nb), then the first
            for a in range(6):
                pA[nb, a] = 0.0
                for b in range(6):
                    IA[nb, a, b] = 0.0
            cm, cb = d.cm, d.cb
            _aba_step(d, i, 1, i, nb, tau[j + 1], cb[i, 0] - cm[i, 0], cb[i, 1] - cm[i, 1],
                      cb[i, 2] - cm[i, 2], cb[i, 3] - cm[i, 3], cb[i, 4] - cm[i, 4],
                      cb[i, 5] - cm[i, 5], d.armature[j + 1])  # fmt: skip
            _aba_step(d, i, 0, nb, dst, tau[j], cm[i, 0], cm[i, 1], cm[i, 2], cm[i, 3], cm[i, 4],
                      cm[i, 5], d.armature[j])  # fmt: skip
        else:  # fixed (n = 0)
            for a in range(6):
                pA[dst, a] += pA[i, a]
                for b in range(a, 6):
                    IA[dst, a, b] += IA[i, a, b]
    g0, g1, g2 = m.gravity[0], m.gravity[1], m.gravity[2]
    acc, cb, cm = d.acc, d.cb, d.cm
    for i in range(nb):
        lam = m.parent[i]
        j = m.iv[i]
        n = m.iv[i + 1] - j
        if lam < 0:
            a0, a1, a2, a3, a4, a5 = -g0, -g1, -g2, 0.0, 0.0, 0.0
        else:
            a0, a1, a2 = acc[lam, 0], acc[lam, 1], acc[lam, 2]
            a3, a4, a5 = acc[lam, 3], acc[lam, 4], acc[lam, 5]
        if m.jtype[i] == FREE:  # q̈ = S⁻¹ (a_i − a_parent − c), a_i from pass 2
            e0, e1, e2 = (
                ud[i, 0] - a0 - cb[i, 0],
                ud[i, 1] - a1 - cb[i, 1],
                ud[i, 2] - a2 - cb[i, 2],
            )
            e3, e4, e5 = (
                ud[i, 3] - a3 - cb[i, 3],
                ud[i, 4] - a4 - cb[i, 4],
                ud[i, 5] - a5 - cb[i, 5],
            )
            wr = cross(e3, e4, e5, d.r[i, 0], d.r[i, 1], d.r[i, 2])
            e0, e1, e2 = e0 + wr[0], e1 + wr[1], e2 + wr[2]
            for c in range(3):
                qdd[j + c] = R[i, 0, c] * e0 + R[i, 1, c] * e1 + R[i, 2, c] * e2
                qdd[j + 3 + c] = R[i, 0, c] * e3 + R[i, 1, c] * e4 + R[i, 2, c] * e5
            for a in range(6):
                acc[i, a] = ud[i, a]
            continue
        if n == 2:
            a0, a1, a2 = a0 + cm[i, 0], a1 + cm[i, 1], a2 + cm[i, 2]
            a3, a4, a5 = a3 + cm[i, 3], a4 + cm[i, 4], a5 + cm[i, 5]
            a0, a1, a2, a3, a4, a5 = _axis_acc(d, i, 0, j, qdd, a0, a1, a2, a3, a4, a5)
            a0, a1, a2 = a0 - cm[i, 0], a1 - cm[i, 1], a2 - cm[i, 2]
            a3, a4, a5 = a3 - cm[i, 3], a4 - cm[i, 4], a5 - cm[i, 5]
        a0, a1, a2 = a0 + cb[i, 0], a1 + cb[i, 1], a2 + cb[i, 2]
        a3, a4, a5 = a3 + cb[i, 3], a4 + cb[i, 4], a5 + cb[i, 5]
        if n >= 1:
            a0, a1, a2, a3, a4, a5 = _axis_acc(d, i, n - 1, j + n - 1, qdd, a0, a1, a2, a3, a4, a5)
        acc[i, 0], acc[i, 1], acc[i, 2] = a0, a1, a2
        acc[i, 3], acc[i, 4], acc[i, 5] = a3, a4, a5


@njit(cache=True, error_model="numpy")
def rnea_passes(
    m: ModelArrays, d: Data, qdd: np.ndarray, fext: np.ndarray, tau: np.ndarray
) -> None:
    """Recursive Newton–Euler after :func:`kinematics`: the generalised forces ``tau`` that give
    accelerations ``qdd`` under gravity and external wrenches ``fext``. Leaves the spatial
    accelerations (gravity included as a fictitious upward acceleration) in ``acc``."""
    nb = m.parent.shape[0]
    _mirror(d, nb)
    for i in range(nb):
        lam = m.parent[i]
        j = m.iv[i]
        n = m.iv[i + 1] - j
        A = d.acc[i]
        if lam < 0:
            for a in range(6):
                A[a] = d.cb[i, a]
            for a in range(3):
                A[a] -= m.gravity[a]
        else:
            for a in range(6):
                A[a] = d.acc[lam, a] + d.cb[i, a]
        for c in range(n):
            for a in range(6):
                A[a] += d.S[i, a, c] * qdd[j + c]
        fw = _wrench_at_origin(d, fext, i)
        Ii = d.IA[i]
        for a in range(6):
            s = d.pa[i, a] - fw[a]
            for b in range(6):
                s += Ii[a, b] * A[b]
            d.pa[i, a] = s
    for i in range(nb - 1, -1, -1):
        lam = m.parent[i]
        j = m.iv[i]
        for c in range(m.iv[i + 1] - j):
            s = 0.0
            for a in range(6):
                s += d.S[i, a, c] * d.pa[i, a]
            tau[j + c] = s
        if lam >= 0:
            for a in range(6):
                d.pa[lam, a] += d.pa[i, a]


@njit(cache=True, error_model="numpy")
def crba_passes(m: ModelArrays, d: Data, M: np.ndarray) -> None:
    """Composite-rigid-body algorithm after :func:`kinematics`: the joint-space mass matrix
    ``M`` (nv × nv). Turns ``IA`` into composite inertias."""
    nb = m.parent.shape[0]
    _mirror(d, nb)
    for i in range(nb - 1, -1, -1):
        lam = m.parent[i]
        if lam >= 0:
            for a in range(6):
                for b in range(6):
                    d.IA[lam, a, b] += d.IA[i, a, b]
    M[:, :] = 0.0
    W = d.W
    for i in range(nb):
        j = m.iv[i]
        n = m.iv[i + 1] - j
        for c in range(n):  # F = Ic S
            for a in range(6):
                s = 0.0
                for b in range(6):
                    s += d.IA[i, a, b] * d.S[i, b, c]
                W[a, c] = s
        k = i
        while k >= 0:
            jk = m.iv[k]
            for r in range(m.iv[k + 1] - jk):
                for c in range(n):
                    s = 0.0
                    for a in range(6):
                        s += d.S[k, a, r] * W[a, c]
                    M[jk + r, j + c] = s
                    M[j + c, jk + r] = s
            k = m.parent[k]


@njit(cache=True, error_model="numpy")
def acceleration_pass(m: ModelArrays, d: Data, qdd: np.ndarray) -> None:
    """Spatial accelerations ``acc`` (no gravity) for joint accelerations ``qdd``, after
    :func:`kinematics`."""
    for i in range(m.parent.shape[0]):
        lam = m.parent[i]
        j = m.iv[i]
        for a in range(6):
            d.acc[i, a] = d.cb[i, a] + (d.acc[lam, a] if lam >= 0 else 0.0)
        for c in range(m.iv[i + 1] - j):
            for a in range(6):
                d.acc[i, a] += d.S[i, a, c] * qdd[j + c]


@njit(cache=True, inline="always")
def body_point(d: Data, i: int, x: float, y: float, z: float) -> tuple:
    """For force elements, after :func:`kinematics`: the point (x, y, z) [m] of body i's frame
    as (position relative to ``d.origin`` [m], velocity [m/s]), world axes (6-tuple)."""
    R = d.R
    px = d.r[i, 0] + R[i, 0, 0] * x + R[i, 0, 1] * y + R[i, 0, 2] * z
    py = d.r[i, 1] + R[i, 1, 0] * x + R[i, 1, 1] * y + R[i, 1, 2] * z
    pz = d.r[i, 2] + R[i, 2, 0] * x + R[i, 2, 1] * y + R[i, 2, 2] * z
    w = cross(d.vel[i, 3], d.vel[i, 4], d.vel[i, 5], px, py, pz)
    return px, py, pz, d.vel[i, 0] + w[0], d.vel[i, 1] + w[1], d.vel[i, 2] + w[2]


@njit(cache=True, inline="always")
def body_point_acceleration(d: Data, i: int, x: float, y: float, z: float) -> tuple:
    """For sensors, after :func:`aba_passes`: the acceleration [m/s²] of the point (x, y, z) of
    body i's frame, world axes, *with gravity as an accelerometer feels it* (a − g: 9.81 m/s²
    upwards at rest), because the passes carry gravity as an upward acceleration of the world.
    (After :func:`acceleration_pass` it is the plain inertial acceleration.)"""
    R = d.R
    px = R[i, 0, 0] * x + R[i, 0, 1] * y + R[i, 0, 2] * z
    py = R[i, 1, 0] * x + R[i, 1, 1] * y + R[i, 1, 2] * z
    pz = R[i, 2, 0] * x + R[i, 2, 1] * y + R[i, 2, 2] * z
    px, py, pz = px + d.r[i, 0], py + d.r[i, 1], pz + d.r[i, 2]
    w0, w1, w2 = d.vel[i, 3], d.vel[i, 4], d.vel[i, 5]
    vp = cross(w0, w1, w2, px, py, pz)
    vx, vy, vz = d.vel[i, 0] + vp[0], d.vel[i, 1] + vp[1], d.vel[i, 2] + vp[2]
    ap = cross(d.acc[i, 3], d.acc[i, 4], d.acc[i, 5], px, py, pz)
    wv = cross(w0, w1, w2, vx, vy, vz)
    return (d.acc[i, 0] + ap[0] + wv[0], d.acc[i, 1] + ap[1] + wv[1],
            d.acc[i, 2] + ap[2] + wv[2])  # fmt: skip


@njit(cache=True, inline="always")
def add_point_force(d: Data, fext: np.ndarray, i: int, px: float, py: float, pz: float,
                    fx: float, fy: float, fz: float) -> None:  # fmt: skip
    """For force elements: adds the world-axes force (fx, fy, fz) [N], applied at the point
    (px, py, pz) [m relative to ``d.origin``], to body i's wrench in ``fext``."""
    n = cross(px - d.r[i, 0], py - d.r[i, 1], pz - d.r[i, 2], fx, fy, fz)
    fext[i, 0] += fx
    fext[i, 1] += fy
    fext[i, 2] += fz
    fext[i, 3] += n[0]
    fext[i, 4] += n[1]
    fext[i, 5] += n[2]


@njit(cache=True, error_model="numpy", inline="always")
def bushing_force(m: ModelArrays, d: Data, e: int) -> tuple:
    """Bushing e after :func:`kinematics`: b's point (relative to ``d.origin``), the world-axes
    force on b there [N] (its reaction acts on a at the same point) and its energy [J]."""
    a, b = m.bu_a[e], m.bu_b[e]
    px, py, pz, dvx, dvy, dvz = body_point(d, b, m.bu_pb[e, 0], m.bu_pb[e, 1], m.bu_pb[e, 2])
    if a < 0:
        Ra = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)
        ax = m.bu_pa[e, 0] - d.origin[0]
        ay = m.bu_pa[e, 1] - d.origin[1]
        az = m.bu_pa[e, 2] - d.origin[2]
    else:
        Ra = (d.R[a, 0, 0], d.R[a, 0, 1], d.R[a, 0, 2], d.R[a, 1, 0], d.R[a, 1, 1],
              d.R[a, 1, 2], d.R[a, 2, 0], d.R[a, 2, 1], d.R[a, 2, 2])  # fmt: skip
        ax, ay, az, _, _, _ = body_point(d, a, m.bu_pa[e, 0], m.bu_pa[e, 1], m.bu_pa[e, 2])
        # velocity of a's point that coincides with b's point
        wa = cross(d.vel[a, 3], d.vel[a, 4], d.vel[a, 5], px, py, pz)
        dvx -= d.vel[a, 0] + wa[0]
        dvy -= d.vel[a, 1] + wa[1]
        dvz -= d.vel[a, 2] + wa[2]
    Rat = (Ra[0], Ra[3], Ra[6], Ra[1], Ra[4], Ra[7], Ra[2], Ra[5], Ra[8])
    dl = mul33v(Rat, px - ax, py - ay, pz - az)  # deflection, a's axes
    dd = mul33v(Rat, dvx, dvy, dvz)
    k0, k1, k2 = m.bu_k[e, 0], m.bu_k[e, 1], m.bu_k[e, 2]
    f0 = -(k0 * dl[0] + m.bu_c[e, 0] * dd[0])
    f1 = -(k1 * dl[1] + m.bu_c[e, 1] * dd[1])
    f2 = -(k2 * dl[2] + m.bu_c[e, 2] * dd[2])
    energy = 0.5 * (k0 * dl[0] ** 2 + k1 * dl[1] ** 2 + k2 * dl[2] ** 2)
    F = mul33v(Ra, f0, f1, f2)
    return px, py, pz, F[0], F[1], F[2], energy


@njit(cache=True, error_model="numpy")
def bushing_forces(m: ModelArrays, d: Data, fext: np.ndarray) -> float:
    """Adds the bushings' wrenches to ``fext`` (after :func:`kinematics`) and returns their
    potential energy [J]. The force on b acts at b's point; its reaction acts on a at the same
    point, which makes the element conservative and momentum-preserving."""
    energy = 0.0
    for e in range(m.bu_a.shape[0]):
        a, b = m.bu_a[e], m.bu_b[e]
        px, py, pz, fx, fy, fz, en = bushing_force(m, d, e)
        energy += en
        add_point_force(d, fext, b, px, py, pz, fx, fy, fz)
        if a >= 0:
            add_point_force(d, fext, a, px, py, pz, -fx, -fy, -fz)
    return energy


@njit(cache=True, error_model="numpy", inline="always")
def element_forces(m: ModelArrays, d: Data, q: np.ndarray, v: np.ndarray, tau: np.ndarray,
                   fext: np.ndarray) -> float:  # fmt: skip
    """Adds the model's force elements (joint springs/dampers into ``tau``, bushings into
    ``fext``) after :func:`kinematics`; returns their potential energy [J]."""
    e = spring(m.jtype, m.iq, m.iv, m.q_rest, m.stiffness, m.damping, q, v, tau)
    return e + bushing_forces(m, d, fext)


@njit(cache=True, error_model="numpy")
def aba_kernel(m: ModelArrays, d: Data, q: np.ndarray, v: np.ndarray, tau: np.ndarray,
               fext: np.ndarray, qdd: np.ndarray) -> None:  # fmt: skip
    """Rigid-body joint accelerations ``qdd`` (:func:`kinematics` + :func:`aba_passes`)."""
    kinematics(m, d, q, v)
    aba_passes(m, d, tau, fext, qdd)


@njit(cache=True, error_model="numpy", inline="always")
def forward_dynamics_kernel(
    m: ModelArrays, d: Data, q: np.ndarray, v: np.ndarray, tau: np.ndarray, fext: np.ndarray,
    qdd: np.ndarray
) -> None:  # fmt: skip
    """Joint accelerations ``qdd`` under gravity, the model's force elements, generalised forces
    ``tau`` and external wrenches ``fext`` (no allocation)."""
    kinematics(m, d, q, v)
    d.tau[:] = tau
    d.fext[:, :] = fext
    element_forces(m, d, q, v, d.tau, d.fext)
    aba_passes(m, d, d.tau, d.fext, qdd)


@njit(cache=True, error_model="numpy")
def energy_kernel(m: ModelArrays, d: Data, q: np.ndarray, v: np.ndarray) -> tuple:
    """(kinetic, potential) energy [J] after :func:`kinematics`; potential = gravity (zero at
    the world origin's height) + joint springs + bushings."""
    _mirror(d, m.parent.shape[0])
    kinetic = 0.0
    potential = 0.0
    for i in range(m.parent.shape[0]):
        s = 0.0
        for a in range(6):
            for b in range(6):
                s += d.vel[i, a] * d.IA[i, a, b] * d.vel[i, b]
        kinetic += 0.5 * s
        for a in range(3):
            c = d.origin[a] + d.r[i, a]
            for b in range(3):
                c += d.R[i, a, b] * m.com[i, b]
            potential -= m.mass[i] * m.gravity[a] * c
    d.tau[:] = 0.0
    d.fext[:, :] = 0.0
    potential += element_forces(m, d, q, v, d.tau, d.fext)
    return kinetic, potential


@njit(cache=True, error_model="numpy")
def momentum_kernel(m: ModelArrays, d: Data, out: np.ndarray) -> None:
    """Total linear momentum [kg·m/s] and angular momentum about the world origin [kg·m²/s],
    world axes, into ``out[0:3]``, ``out[3:6]``, after :func:`kinematics`."""
    _mirror(d, m.parent.shape[0])
    out[:] = 0.0
    for i in range(m.parent.shape[0]):
        for a in range(6):
            s = 0.0
            for b in range(6):
                s += d.IA[i, a, b] * d.vel[i, b]
            out[a] += s
    n = cross(d.origin[0], d.origin[1], d.origin[2], out[0], out[1], out[2])
    for a in range(3):
        out[3 + a] += n[a]


# ----------------------------------------------------------------------------- checked Python API


def _prepare(model: Model, q: object, v: object | None) -> tuple:
    """Checked (q, v) and a fresh workspace after :func:`kinematics`."""
    qa = model.check_q(q)
    va = np.zeros(model.nv) if v is None else model.check_v(v)
    d = model.new_data()
    kinematics(model.arrays, d, qa, va)
    return qa, va, d


@dataclass(frozen=True)
class Kinematics:
    """Poses and motion of every body, world frame: ``R`` (nb, 3, 3) body → world, ``position``
    (nb, 3) of the body origins [m], ``velocity`` (nb, 3) of the origins [m/s], ``angular_velocity``
    (nb, 3) [rad/s], ``acceleration`` (nb, 3) of the origins [m/s²] and ``angular_acceleration``
    (nb, 3) [rad/s²] (inertial, gravity not included)."""

    model: Model
    R: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    angular_velocity: np.ndarray
    acceleration: np.ndarray
    angular_acceleration: np.ndarray

    def point(self, body: str, point: object) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """World position [m], velocity [m/s] and acceleration [m/s²] of a point given in the
        body's frame [m]."""
        i = self.model.body_index(body)
        if i < 0:
            raise ValueError("the world has no motion; give a body")
        p = np.asarray(point, dtype=np.float64)
        if p.shape != (3,):
            raise ValueError(f"point must be 3 coordinates, got shape {p.shape}")
        rel = self.R[i] @ p
        w, alpha = self.angular_velocity[i], self.angular_acceleration[i]
        vel = self.velocity[i] + np.cross(w, rel)
        acc = self.acceleration[i] + np.cross(alpha, rel) + np.cross(w, np.cross(w, rel))
        return self.position[i] + rel, vel, acc


def forward_kinematics(model: Model, q: object, v: object | None = None,
                       qdd: object | None = None) -> Kinematics:  # fmt: skip
    """Poses, velocities and accelerations of all bodies for coordinates ``q``, velocities ``v``
    and accelerations ``qdd`` (zero when omitted)."""
    _, _, d = _prepare(model, q, v)
    a = np.zeros(model.nv) if qdd is None else model.check_vector(qdd, model.nv, "accelerations")
    acceleration_pass(model.arrays, d, a)
    r = d.r
    # spatial (at the floating origin) → at the body origins
    vel = d.vel[:, :3] + np.cross(d.vel[:, 3:], r)
    acc_o = d.acc[:, :3] + np.cross(d.acc[:, 3:], r)  # derivative of the spatial velocity
    acc = acc_o + np.cross(d.vel[:, 3:], vel)
    return Kinematics(model, d.R.copy(), d.origin + r, vel, d.vel[:, 3:].copy(), acc,
                      d.acc[:, 3:].copy())  # fmt: skip


def mass_matrix(model: Model, q: object) -> np.ndarray:
    """Joint-space mass matrix M(q), nv × nv [kg, kg·m, kg·m²]."""
    _, _, d = _prepare(model, q, None)
    M = np.empty((model.nv, model.nv))
    crba_passes(model.arrays, d, M)
    return M


def inverse_dynamics(model: Model, q: object, v: object, qdd: object,
                     fext: object | None = None) -> np.ndarray:  # fmt: skip
    """Rigid-body inverse dynamics (RNEA): the generalised forces that give accelerations ``qdd``
    under gravity and external wrenches ``fext`` (force elements not included)."""
    _, _, d = _prepare(model, q, v)
    a = model.check_vector(qdd, model.nv, "accelerations")
    tau = np.empty(model.nv)
    rnea_passes(model.arrays, d, a, model.check_fext(fext), tau)
    return tau


def bias_forces(model: Model, q: object, v: object) -> np.ndarray:
    """Coriolis, centrifugal and gravity generalised forces C(q, v) v + g(q)."""
    return inverse_dynamics(model, q, v, np.zeros(model.nv))


def aba(model: Model, q: object, v: object, tau: object | None = None,
        fext: object | None = None, data: Data | None = None) -> np.ndarray:  # fmt: skip
    """Rigid-body forward dynamics (articulated-body algorithm) under gravity, generalised forces
    ``tau`` and external wrenches ``fext``, without the model's force elements."""
    qdd = np.empty(model.nv)
    aba_kernel(model.arrays, model.new_data() if data is None else data, model.check_q(q),
               model.check_v(v), model.check_tau(tau), model.check_fext(fext), qdd)  # fmt: skip
    return qdd


def forward_dynamics(
    model: Model,
    q: object,
    v: object,
    tau: object | None = None,
    fext: object | None = None,
    data: Data | None = None,
) -> np.ndarray:
    """Joint accelerations under gravity, the model's force elements (joint springs/dampers,
    bushings), generalised forces ``tau`` and external wrenches ``fext``."""
    qa, va = model.check_q(q), model.check_v(v)
    d = model.new_data() if data is None else data
    qdd = np.empty(model.nv)
    forward_dynamics_kernel(model.arrays, d, qa, va, model.check_tau(tau),
                            model.check_fext(fext), qdd)  # fmt: skip
    return qdd


def element_wrenches(model: Model, q: object, v: object) -> tuple[np.ndarray, np.ndarray]:
    """The model's force elements as generalised forces (nv; joint springs/dampers) and external
    wrenches ((nb, 6); bushings)."""
    qa, va, d = _prepare(model, q, v)
    tau, fext = np.zeros(model.nv), np.zeros((model.nb, 6))
    element_forces(model.arrays, d, qa, va, tau, fext)
    return tau, fext


def energy(model: Model, q: object, v: object) -> tuple[float, float]:
    """Kinetic and potential energy [J] (potential: gravity, joint springs, bushings)."""
    qa, va, d = _prepare(model, q, v)
    kinetic, potential = energy_kernel(model.arrays, d, qa, va)
    return float(kinetic), float(potential)


def momentum(model: Model, q: object, v: object) -> tuple[np.ndarray, np.ndarray]:
    """Linear momentum [kg·m/s] and angular momentum about the world origin [kg·m²/s], world
    axes."""
    _, _, d = _prepare(model, q, v)
    out = np.empty(6)
    momentum_kernel(model.arrays, d, out)
    return out[:3].copy(), out[3:].copy()


def point_wrench(model: Model, q: object, body: str, point: object, force: object,
                 moment: object = (0.0, 0.0, 0.0)) -> np.ndarray:  # fmt: skip
    """External wrenches (nb, 6) for a world-axes ``force`` [N] (and ``moment`` [N·m]) applied at
    ``point`` [m] given in ``body``'s frame — the form that :func:`aba` and friends take."""
    i = model.body_index(body)
    if i < 0:
        raise ValueError("forces act on bodies, not on the world")
    kin = forward_kinematics(model, q)
    p = np.asarray(point, dtype=np.float64)
    f = np.asarray(force, dtype=np.float64)
    mo = np.asarray(moment, dtype=np.float64)
    if p.shape != (3,) or f.shape != (3,) or mo.shape != (3,):
        raise ValueError("point, force and moment must each be 3 numbers")
    out = np.zeros((model.nb, 6))
    out[i, :3] = f
    out[i, 3:] = mo + np.cross(kin.R[i] @ p, f)
    return out
