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

from .joints import BOUNCE_ROLL, FREE, PITCH_YAW, PRISMATIC, REVOLUTE, joint_frame, spring
from .model import Data, Model, ModelArrays
from .spatial import cross, mul33, mul33v


@njit(cache=True, error_model="numpy")
def kinematics(m: ModelArrays, d: Data, q: np.ndarray, v: np.ndarray) -> None:
    """Pass 1: poses, motion subspaces, velocities, velocity-product accelerations; ``IA`` := body
    inertia, ``pA`` := gyroscopic bias force ``v ×* I v``."""
    nb = m.parent.shape[0]
    for i in range(nb):
        lam = m.parent[i]
        k, j = m.iq[i], m.iv[i]
        jt = m.jtype[i]
        ax, ay, az = m.axis[i, 0], m.axis[i, 1], m.axis[i, 2]
        RJ, tJ = joint_frame(jt, ax, ay, az, q, k)
        Rpl = (m.plac_R[i, 0, 0], m.plac_R[i, 0, 1], m.plac_R[i, 0, 2],
               m.plac_R[i, 1, 0], m.plac_R[i, 1, 1], m.plac_R[i, 1, 2],
               m.plac_R[i, 2, 0], m.plac_R[i, 2, 1], m.plac_R[i, 2, 2])  # fmt: skip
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
        S = d.S[i]
        n = m.iv[i + 1] - j
        if jt == FREE:
            for c in range(3):
                ex, ey, ez = R[c], R[3 + c], R[6 + c]
                w = cross(rx, ry, rz, ex, ey, ez)
                S[0, c], S[1, c], S[2, c], S[3, c], S[4, c], S[5, c] = ex, ey, ez, 0.0, 0.0, 0.0
                S[0, 3 + c], S[1, 3 + c], S[2, 3 + c] = w[0], w[1], w[2]
                S[3, 3 + c], S[4, 3 + c], S[5, 3 + c] = ex, ey, ez
        elif jt == REVOLUTE:
            e = mul33v(P, ax, ay, az)
            w = cross(rx, ry, rz, e[0], e[1], e[2])
            S[0, 0], S[1, 0], S[2, 0], S[3, 0], S[4, 0], S[5, 0] = w[0], w[1], w[2], e[0], e[1], e[2]
        elif jt == PRISMATIC:
            e = mul33v(P, ax, ay, az)
            S[0, 0], S[1, 0], S[2, 0], S[3, 0], S[4, 0], S[5, 0] = e[0], e[1], e[2], 0.0, 0.0, 0.0
        elif jt == BOUNCE_ROLL:
            S[0, 0], S[1, 0], S[2, 0], S[3, 0], S[4, 0], S[5, 0] = P[2], P[5], P[8], 0.0, 0.0, 0.0
            w = cross(rx, ry, rz, P[0], P[3], P[6])
            S[0, 1], S[1, 1], S[2, 1], S[3, 1], S[4, 1], S[5, 1] = w[0], w[1], w[2], P[0], P[3], P[6]
        elif jt == PITCH_YAW:
            w = cross(rx, ry, rz, P[1], P[4], P[7])
            S[0, 0], S[1, 0], S[2, 0], S[3, 0], S[4, 0], S[5, 0] = w[0], w[1], w[2], P[1], P[4], P[7]
            w = cross(rx, ry, rz, R[2], R[5], R[8])
            S[0, 1], S[1, 1], S[2, 1], S[3, 1], S[4, 1], S[5, 1] = w[0], w[1], w[2], R[2], R[5], R[8]
        vJ0 = vJ1 = vJ2 = vJ3 = vJ4 = vJ5 = 0.0
        for c in range(n):
            qd = v[j + c]
            vJ0 += S[0, c] * qd
            vJ1 += S[1, c] * qd
            vJ2 += S[2, c] * qd
            vJ3 += S[3, c] * qd
            vJ4 += S[4, c] * qd
            vJ5 += S[5, c] * qd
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
            b1 = cross(S[3, 0], S[4, 0], S[5, 0], S[0, 1], S[1, 1], S[2, 1])
            b2 = cross(S[0, 0], S[1, 0], S[2, 0], S[3, 1], S[4, 1], S[5, 1])
            b3 = cross(S[3, 0], S[4, 0], S[5, 0], S[3, 1], S[4, 1], S[5, 1])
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
        I = d.IA[i]
        c2sum = cx * cx + cy * cy + cz * cz
        mcx, mcy, mcz = M * cx, M * cy, M * cz
        I[0, 0], I[0, 1], I[0, 2] = M, 0.0, 0.0
        I[1, 0], I[1, 1], I[1, 2] = 0.0, M, 0.0
        I[2, 0], I[2, 1], I[2, 2] = 0.0, 0.0, M
        # top right −m[c]×, bottom left m[c]×
        I[0, 3], I[0, 4], I[0, 5] = 0.0, mcz, -mcy
        I[1, 3], I[1, 4], I[1, 5] = -mcz, 0.0, mcx
        I[2, 3], I[2, 4], I[2, 5] = mcy, -mcx, 0.0
        I[3, 0], I[3, 1], I[3, 2] = 0.0, -mcz, mcy
        I[4, 0], I[4, 1], I[4, 2] = mcz, 0.0, -mcx
        I[5, 0], I[5, 1], I[5, 2] = -mcy, mcx, 0.0
        I[3, 3] = Ic[0] + M * (c2sum - cx * cx)
        I[3, 4] = I[4, 3] = Ic[1] - mcx * cy
        I[3, 5] = I[5, 3] = Ic[2] - mcx * cz
        I[4, 4] = Ic[4] + M * (c2sum - cy * cy)
        I[4, 5] = I[5, 4] = Ic[5] - mcy * cz
        I[5, 5] = Ic[8] + M * (c2sum - cz * cz)
        # momentum h = I v, bias pA = v ×* h
        wc = cross(w0, w1, w2, cx, cy, cz)
        h0, h1, h2 = M * (v0 + wc[0]), M * (v1 + wc[1]), M * (v2 + wc[2])
        ch = cross(cx, cy, cz, h0, h1, h2)
        Iw = mul33v(Ic, w0, w1, w2)
        h3, h4, h5 = ch[0] + Iw[0], ch[1] + Iw[1], ch[2] + Iw[2]
        f = cross(w0, w1, w2, h0, h1, h2)
        g = cross(w0, w1, w2, h3, h4, h5)
        e = cross(v0, v1, v2, h0, h1, h2)
        d.pA[i, 0], d.pA[i, 1], d.pA[i, 2] = f[0], f[1], f[2]
        d.pA[i, 3], d.pA[i, 4], d.pA[i, 5] = g[0] + e[0], g[1] + e[1], g[2] + e[2]


@njit(cache=True, inline="always")
def _wrench_at_origin(d: Data, fext: np.ndarray, i: int) -> tuple:
    """Body i's external wrench (force at its origin, moment; world axes) about the floating
    origin."""
    fx, fy, fz = fext[i, 0], fext[i, 1], fext[i, 2]
    n = cross(d.r[i, 0], d.r[i, 1], d.r[i, 2], fx, fy, fz)
    return fx, fy, fz, fext[i, 3] + n[0], fext[i, 4] + n[1], fext[i, 5] + n[2]


@njit(cache=True)
def _spd_inverse(A: np.ndarray, n: int, out: np.ndarray) -> None:
    """Inverse of the symmetric positive-definite leading n×n block of A (Cholesky); A is
    overwritten by its factor."""
    for c in range(n):
        s = A[c, c]
        for k in range(c):
            s -= A[c, k] * A[c, k]
        A[c, c] = np.sqrt(s)
        for r in range(c + 1, n):
            s = A[r, c]
            for k in range(c):
                s -= A[r, k] * A[c, k]
            A[r, c] = s / A[c, c]
    for c in range(n):
        for r in range(n):  # forward: L y = e_c
            s = 1.0 if r == c else 0.0
            for k in range(r):
                s -= A[r, k] * out[k, c]
            out[r, c] = s / A[r, r]
        for r in range(n - 1, -1, -1):  # backward: Lᵀ x = y
            s = out[r, c]
            for k in range(r + 1, n):
                s -= A[k, r] * out[k, c]
            out[r, c] = s / A[r, r]


@njit(cache=True, error_model="numpy")
def aba_passes(m: ModelArrays, d: Data, tau: np.ndarray, fext: np.ndarray, qdd: np.ndarray) -> None:
    """Passes 2 and 3 of the articulated-body algorithm after :func:`kinematics`: joint
    accelerations ``qdd`` for generalised forces ``tau`` and external wrenches ``fext``."""
    nb = m.parent.shape[0]
    W, Dm, Di, u6 = d.W, d.Dm, d.Di, d.u6
    for i in range(nb - 1, -1, -1):
        lam = m.parent[i]
        j = m.iv[i]
        n = m.iv[i + 1] - j
        I = d.IA[i]
        p = d.pA[i]
        fw = _wrench_at_origin(d, fext, i)
        for a in range(6):
            p[a] -= fw[a]
        if n > 0:
            S, UD, ud, cb = d.S[i], d.UD[i], d.ud[i], d.cb[i]
            for c in range(n):  # U = I S
                for a in range(6):
                    s = 0.0
                    for b in range(6):
                        s += I[a, b] * S[b, c]
                    W[a, c] = s
            for r in range(n):  # D = Sᵀ U, u = τ − Sᵀ p
                s = tau[j + r]
                for a in range(6):
                    s -= S[a, r] * p[a]
                ud[r] = s
                for c in range(r, n):
                    s = 0.0
                    for a in range(6):
                        s += S[a, r] * W[a, c]
                    Dm[r, c] = Dm[c, r] = s
            if n == 1:
                Di[0, 0] = 1.0 / Dm[0, 0]
            else:
                _spd_inverse(Dm, n, Di)
            for a in range(6):  # UD = U D⁻¹
                for c in range(n):
                    s = 0.0
                    for r in range(n):
                        s += W[a, r] * Di[r, c]
                    UD[a, c] = s
            for r in range(n):  # u → D⁻¹ u
                u6[r] = ud[r]
            for r in range(n):
                s = 0.0
                for c in range(n):
                    s += Di[r, c] * u6[c]
                ud[r] = s
            # Ia = I − U D⁻¹ Uᵀ; pa = p + Ia c + U D⁻¹ u
            for a in range(6):
                for b in range(a, 6):
                    s = I[a, b]
                    for c in range(n):
                        s -= UD[a, c] * W[b, c]
                    I[a, b] = I[b, a] = s
            for a in range(6):
                s = p[a]
                for b in range(6):
                    s += I[a, b] * cb[b]
                for c in range(n):
                    s += W[a, c] * ud[c]
                p[a] = s
        if lam >= 0:
            for a in range(6):
                for b in range(6):
                    d.IA[lam, a, b] += I[a, b]
                d.pA[lam, a] += p[a]
    g0, g1, g2 = m.gravity[0], m.gravity[1], m.gravity[2]
    for i in range(nb):
        lam = m.parent[i]
        j = m.iv[i]
        n = m.iv[i + 1] - j
        A = d.acc[i]
        if lam < 0:
            for a in range(6):
                A[a] = d.cb[i, a]
            A[0] -= g0
            A[1] -= g1
            A[2] -= g2
        else:
            for a in range(6):
                A[a] = d.acc[lam, a] + d.cb[i, a]
        S, UD = d.S[i], d.UD[i]
        for c in range(n):
            s = d.ud[i, c]
            for a in range(6):
                s -= UD[a, c] * A[a]
            qdd[j + c] = s
        for c in range(n):
            for a in range(6):
                A[a] += S[a, c] * qdd[j + c]


@njit(cache=True, error_model="numpy")
def rnea_passes(m: ModelArrays, d: Data, qdd: np.ndarray, fext: np.ndarray, tau: np.ndarray) -> None:
    """Recursive Newton–Euler after :func:`kinematics`: the generalised forces ``tau`` that give
    accelerations ``qdd`` under gravity and external wrenches ``fext``. Leaves the spatial
    accelerations (gravity included as a fictitious upward acceleration) in ``acc``."""
    nb = m.parent.shape[0]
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
        I = d.IA[i]
        for a in range(6):
            s = d.pA[i, a] - fw[a]
            for b in range(6):
                s += I[a, b] * A[b]
            d.pA[i, a] = s
    for i in range(nb - 1, -1, -1):
        lam = m.parent[i]
        j = m.iv[i]
        for c in range(m.iv[i + 1] - j):
            s = 0.0
            for a in range(6):
                s += d.S[i, a, c] * d.pA[i, a]
            tau[j + c] = s
        if lam >= 0:
            for a in range(6):
                d.pA[lam, a] += d.pA[i, a]


@njit(cache=True, error_model="numpy")
def crba_passes(m: ModelArrays, d: Data, M: np.ndarray) -> None:
    """Composite-rigid-body algorithm after :func:`kinematics`: the joint-space mass matrix
    ``M`` (nv × nv). Turns ``IA`` into composite inertias."""
    nb = m.parent.shape[0]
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


@njit(cache=True, error_model="numpy")
def bushing_forces(m: ModelArrays, d: Data, fext: np.ndarray) -> float:
    """Adds the bushings' wrenches to ``fext`` (after :func:`kinematics`) and returns their
    potential energy [J]. The force on b acts at b's point; its reaction acts on a at the same
    point, which makes the element conservative and momentum-preserving."""
    energy = 0.0
    for e in range(m.bu_a.shape[0]):
        a, b = m.bu_a[e], m.bu_b[e]
        Rb = (d.R[b, 0, 0], d.R[b, 0, 1], d.R[b, 0, 2], d.R[b, 1, 0], d.R[b, 1, 1], d.R[b, 1, 2],
              d.R[b, 2, 0], d.R[b, 2, 1], d.R[b, 2, 2])  # fmt: skip
        pb = mul33v(Rb, m.bu_pb[e, 0], m.bu_pb[e, 1], m.bu_pb[e, 2])
        px, py, pz = d.r[b, 0] + pb[0], d.r[b, 1] + pb[1], d.r[b, 2] + pb[2]
        wb = cross(d.vel[b, 3], d.vel[b, 4], d.vel[b, 5], px, py, pz)
        dvx, dvy, dvz = d.vel[b, 0] + wb[0], d.vel[b, 1] + wb[1], d.vel[b, 2] + wb[2]
        if a < 0:
            Ra = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)
            ax = m.bu_pa[e, 0] - d.origin[0]
            ay = m.bu_pa[e, 1] - d.origin[1]
            az = m.bu_pa[e, 2] - d.origin[2]
        else:
            Ra = (d.R[a, 0, 0], d.R[a, 0, 1], d.R[a, 0, 2], d.R[a, 1, 0], d.R[a, 1, 1],
                  d.R[a, 1, 2], d.R[a, 2, 0], d.R[a, 2, 1], d.R[a, 2, 2])  # fmt: skip
            pa = mul33v(Ra, m.bu_pa[e, 0], m.bu_pa[e, 1], m.bu_pa[e, 2])
            ax, ay, az = d.r[a, 0] + pa[0], d.r[a, 1] + pa[1], d.r[a, 2] + pa[2]
            wa = cross(d.vel[a, 3], d.vel[a, 4], d.vel[a, 5], px, py, pz)
            dvx -= d.vel[a, 0] + wa[0]
            dvy -= d.vel[a, 1] + wa[1]
            dvz -= d.vel[a, 2] + wa[2]
        Rat = (Ra[0], Ra[3], Ra[6], Ra[1], Ra[4], Ra[7], Ra[2], Ra[5], Ra[8])
        dl = mul33v(Rat, px - ax, py - ay, pz - az)  # deflection, a's axes
        dd = mul33v(Rat, dvx, dvy, dvz)
        f0 = -(m.bu_k[e, 0] * dl[0] + m.bu_c[e, 0] * dd[0])
        f1 = -(m.bu_k[e, 1] * dl[1] + m.bu_c[e, 1] * dd[1])
        f2 = -(m.bu_k[e, 2] * dl[2] + m.bu_c[e, 2] * dd[2])
        energy += 0.5 * (m.bu_k[e, 0] * dl[0] ** 2 + m.bu_k[e, 1] * dl[1] ** 2
                         + m.bu_k[e, 2] * dl[2] ** 2)  # fmt: skip
        F = mul33v(Ra, f0, f1, f2)
        n = cross(pb[0], pb[1], pb[2], F[0], F[1], F[2])
        for c in range(3):
            fext[b, c] += F[c]
            fext[b, 3 + c] += n[c]
        if a >= 0:
            n = cross(px - d.r[a, 0], py - d.r[a, 1], pz - d.r[a, 2], F[0], F[1], F[2])
            for c in range(3):
                fext[a, c] -= F[c]
                fext[a, 3 + c] -= n[c]
    return energy


@njit(cache=True, error_model="numpy")
def element_forces(m: ModelArrays, d: Data, q: np.ndarray, v: np.ndarray, tau: np.ndarray,
                   fext: np.ndarray) -> float:  # fmt: skip
    """Adds the model's force elements (joint springs/dampers into ``tau``, bushings into
    ``fext``) after :func:`kinematics`; returns their potential energy [J]."""
    e = spring(m.jtype, m.iq, m.iv, m.q_rest, m.stiffness, m.damping, q, v, tau)
    return e + bushing_forces(m, d, fext)


@njit(cache=True, error_model="numpy")
def forward_dynamics_kernel(m: ModelArrays, d: Data, q: np.ndarray, v: np.ndarray,
                            tau: np.ndarray, fext: np.ndarray, qdd: np.ndarray) -> None:  # fmt: skip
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


def _prepare(model: Model, q: object, v: object | None, data: Data | None) -> tuple:
    qa = model.check_q(q)
    va = np.zeros(model.nv) if v is None else model.check_v(v)
    d = model.new_data() if data is None else data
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
    _, _, d = _prepare(model, q, v, None)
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
    _, _, d = _prepare(model, q, None, None)
    M = np.empty((model.nv, model.nv))
    crba_passes(model.arrays, d, M)
    return M


def inverse_dynamics(model: Model, q: object, v: object, qdd: object,
                     fext: object | None = None) -> np.ndarray:  # fmt: skip
    """Rigid-body inverse dynamics (RNEA): the generalised forces that give accelerations ``qdd``
    under gravity and external wrenches ``fext`` (force elements not included)."""
    _, _, d = _prepare(model, q, v, None)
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
    _, _, d = _prepare(model, q, v, data)
    qdd = np.empty(model.nv)
    aba_passes(model.arrays, d, model.check_tau(tau), model.check_fext(fext), qdd)
    return qdd


def forward_dynamics(model: Model, q: object, v: object, tau: object | None = None,
                     fext: object | None = None, data: Data | None = None) -> np.ndarray:  # fmt: skip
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
    qa, va, d = _prepare(model, q, v, None)
    tau, fext = np.zeros(model.nv), np.zeros((model.nb, 6))
    element_forces(model.arrays, d, qa, va, tau, fext)
    return tau, fext


def energy(model: Model, q: object, v: object) -> tuple[float, float]:
    """Kinetic and potential energy [J] (potential: gravity, joint springs, bushings)."""
    qa, va, d = _prepare(model, q, v, None)
    kinetic, potential = energy_kernel(model.arrays, d, qa, va)
    return float(kinetic), float(potential)


def momentum(model: Model, q: object, v: object) -> tuple[np.ndarray, np.ndarray]:
    """Linear momentum [kg·m/s] and angular momentum about the world origin [kg·m²/s], world
    axes."""
    _, _, d = _prepare(model, q, v, None)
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
