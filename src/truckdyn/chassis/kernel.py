"""Compiled kernels of the beam chassis (docs/physics.md, beam chassis).

Station coordinate ``s`` runs from the chassis front end (0) rearward to its rear end (L).
Bending in one plane is marched from the free front end with the exact Euler–Bernoulli
transfer over each interval of constant EI and constant distributed load q:

    V' = V + q d                     (shear: sum of transverse forces ahead of the station)
    M' = M + V d + q d²/2            (moment; EI w'' = M, sagging positive)
    θ' = θ + (M d + V d²/2 + q d³/6) / EI
    w' = w + θ d + (M d²/2 + V d³/6 + q d⁴/24) / EI

Loads are *items* bucketed by segment, each at an offset from the segment's front node: a
couple (jump of M), a force (jump of V) or a step of the distributed load (jump of q; a
uniform load over [a, b] is +q at a and −q at b). Each segment's far-end state is the
transfer of its near-end state plus each item's closed-form contribution over the rest of
the segment: one O(N + items + queries) pass, exact wherever the items and queries fall.
A query records the state just ahead of any item at the same station (left limit).

Torsion is marched the same way with (t, T, φ): T is the sum of torsional moments ahead of
the station (about forward x, right-hand) and ``φ' = φ − (T d + t d²/2) / GJ`` with φ the
twist about forward x (positive right side down). (The reference formulation writes
φ' = φ + T l / GJ for a twist measured about the marching direction, rearward; about
forward x the sign flips.)
"""

from __future__ import annotations

import numpy as np
from numba import njit

COUPLE = 0
FORCE = 1
STEP = 2

HALF = 0.5
SIXTH = 1.0 / 6.0  # multiplications: a division costs several times more in the pass
TWENTYFOURTH = 1.0 / 24.0

OK = 0
NEWTON_NOT_CONVERGED = 1
ROLL_FEEDBACK_DIVERGED = 2
SINGULAR = 3


@njit(cache=True, inline="always")
def _bending_transfer(r, c, q, V, M, th, w, lo, hi, ioff, kind, amp, ahead_only):
    """State (q, V, M, θ, w) at ``r`` into a segment of compliance ``c`` = 1/EI from its
    front-node state: the exact transfer plus the closed-form effect of its items
    ``lo:hi`` (all of them, or with ``ahead_only`` those strictly ahead of r)."""
    r2 = r * r
    nw = w + th * r + (M * r2 * HALF + V * r2 * r * SIXTH + q * r2 * r2 * TWENTYFOURTH) * c
    nth = th + (M * r + V * r2 * HALF + q * r2 * r * SIXTH) * c
    nM = M + V * r + q * r2 * HALF
    nV = V + q * r
    nq = q
    for i in range(lo, hi):
        e = r - ioff[i]
        if ahead_only and e <= 0.0:
            continue
        a = amp[i]
        if kind[i] == FORCE:
            nV += a
            nM += a * e
            nth += a * e * e * HALF * c
            nw += a * e * e * e * SIXTH * c
        elif kind[i] == COUPLE:
            nM += a
            nth += a * e * c
            nw += a * e * e * HALF * c
        else:
            nq += a
            nV += a * e
            nM += a * e * e * HALF
            nth += a * e * e * e * SIXTH * c
            nw += a * e * e * e * e * TWENTYFOURTH * c
    return nq, nV, nM, nth, nw


@njit(cache=True)
def sweep_bending(lengths, inv_EI, items, queries, w0, theta0, out):
    """March one bending plane; write (V, M, θ, w) at each query into ``out``.

    ``items`` = (ptr, off, kind, amp): the items of segment j are ``ptr[j]:ptr[j+1]``, at
    ``off`` from the segment's front node (an item at a node belongs to the segment behind
    it, one at the rear end to the last segment). ``queries`` = (seg, off), sorted.
    Returns (V, M) at the rear end with every item applied.
    """
    ptr, ioff, kind, amp = items
    qseg, qoff = queries
    nq = qseg.shape[0]
    q = 0.0
    V = 0.0
    M = 0.0
    th = theta0
    w = w0
    kq = 0
    for seg in range(lengths.shape[0]):
        c = inv_EI[seg]
        lo = ptr[seg]
        hi = ptr[seg + 1]
        while kq < nq and qseg[kq] == seg:
            _, out[kq, 0], out[kq, 1], out[kq, 2], out[kq, 3] = _bending_transfer(
                qoff[kq], c, q, V, M, th, w, lo, hi, ioff, kind, amp, True
            )
            kq += 1
        q, V, M, th, w = _bending_transfer(
            lengths[seg], c, q, V, M, th, w, lo, hi, ioff, kind, amp, False
        )
    return V, M


@njit(cache=True, inline="always")
def _torsion_transfer(r, c, t, T, phi, lo, hi, ioff, kind, amp, ahead_only):
    """State (t, T, φ) at ``r`` into a segment of compliance ``c`` = 1/GJ from its front
    node state, with its items ``lo:hi`` as in :func:`_bending_transfer`."""
    nphi = phi - (T * r + t * r * r * HALF) * c
    nT = T + t * r
    nt = t
    for i in range(lo, hi):
        e = r - ioff[i]
        if ahead_only and e <= 0.0:
            continue
        a = amp[i]
        if kind[i] == COUPLE:
            nT += a
            nphi -= a * e * c
        else:
            nt += a
            nT += a * e
            nphi -= a * e * e * HALF * c
    return nt, nT, nphi


@njit(cache=True)
def sweep_torsion(lengths, inv_GJ, items, queries, phi0, out):
    """March torsion; write (T, φ) at each query into ``out``; return T at the rear end.

    Items as in :func:`sweep_bending`: COUPLE a point torque, STEP a jump of distributed
    torque t.
    """
    ptr, ioff, kind, amp = items
    qseg, qoff = queries
    nq = qseg.shape[0]
    t = 0.0
    T = 0.0
    phi = phi0
    kq = 0
    for seg in range(lengths.shape[0]):
        c = inv_GJ[seg]
        lo = ptr[seg]
        hi = ptr[seg + 1]
        while kq < nq and qseg[kq] == seg:
            _, out[kq, 0], out[kq, 1] = _torsion_transfer(
                qoff[kq], c, t, T, phi, lo, hi, ioff, kind, amp, True
            )
            kq += 1
        t, T, phi = _torsion_transfer(lengths[seg], c, t, T, phi, lo, hi, ioff, kind, amp, False)
    return T


@njit(cache=True)
def spring_branch(comp, delta):
    """Index j of the table piece [comp[j], comp[j+1]] that holds ``delta`` (end pieces
    extend to ±∞)."""
    n = comp.shape[0]
    j = 0
    while j < n - 2 and delta > comp[j + 1]:
        j += 1
    return j


@njit(cache=True)
def _nearest_rising_piece(force, j):
    """The table piece nearest to j on which the force rises (compression side first): the
    first Newton step linearises there, so that springs starting on a flat piece (a lift-off
    table at zero compression) still hold the chassis."""
    n = force.shape[0] - 1
    for step in range(1, n):
        for k in (j + step, j - step):
            if 0 <= k < n and force[k + 1] > force[k]:
                return k
    return j


@njit(cache=True)
def spring_force(comp, force, delta):
    """Piecewise-linear force at compression ``delta`` and its slope (linear extrapolation)."""
    j = spring_branch(comp, delta)
    slope = (force[j + 1] - force[j]) / (comp[j + 1] - comp[j])
    return force[j] + slope * (delta - comp[j]), slope


@njit(cache=True)
def _factor(A, rsc, csc, piv):
    """LU-factor the small support system in place; returns False if it is singular.

    Rows, then columns, are scaled to unit max-norm first (the unknowns mix N, N m, m and
    rad; ``rsc``, ``csc`` keep the scales), then Gaussian elimination with partial pivoting
    (row ``k`` swapped with ``piv[k]``). Hand-written: LAPACK through NumPy costs more here
    than the whole O(N) pass.
    """
    n = A.shape[0]
    for i in range(n):
        m = 0.0
        for j in range(n):
            m = max(m, abs(A[i, j]))
        if m == 0.0:
            return False
        rsc[i] = 1.0 / m
        for j in range(n):
            A[i, j] *= rsc[i]
    for j in range(n):
        m = 0.0
        for i in range(n):
            m = max(m, abs(A[i, j]))
        if m == 0.0:
            return False
        csc[j] = 1.0 / m
        for i in range(n):
            A[i, j] *= csc[j]
    for k in range(n):
        p = k
        for i in range(k + 1, n):
            if abs(A[i, k]) > abs(A[p, k]):
                p = i
        if abs(A[p, k]) < 1e-300:
            return False
        piv[k] = p
        if p != k:
            for j in range(n):
                A[k, j], A[p, j] = A[p, j], A[k, j]
        for i in range(k + 1, n):
            f = A[i, k] / A[k, k]
            A[i, k] = f
            if f != 0.0:
                for j in range(k + 1, n):
                    A[i, j] -= f * A[k, j]
    return True


@njit(cache=True)
def _lu_solve(LU, rsc, csc, piv, b, x):
    """x from the factors of :func:`_factor` and the right-hand side b (overwritten)."""
    n = LU.shape[0]
    for i in range(n):
        b[i] *= rsc[i]
    for k in range(n):  # the row swaps, in order (whole rows were swapped), then L
        p = piv[k]
        if p != k:
            b[k], b[p] = b[p], b[k]
    for k in range(n):
        for i in range(k + 1, n):
            b[i] -= LU[i, k] * b[k]
    for k in range(n - 1, -1, -1):
        acc = b[k]
        for j in range(k + 1, n):
            acc -= LU[k, j] * x[j]
        x[k] = acc / LU[k, k]
    for j in range(n):
        x[j] *= csc[j]


@njit(cache=True)
def set_support_amplitudes(u, plane_of, item_of, u_of, coef_of, v_amp, l_amp, t_amp, scale):
    """Write the support items' amplitudes ``scale · coef · u[u_of]`` into the item arrays."""
    for k in range(plane_of.shape[0]):
        a = scale * coef_of[k] * u[u_of[k]]
        if plane_of[k] == 0:
            v_amp[item_of[k]] = a
        elif plane_of[k] == 1:
            l_amp[item_of[k]] = a
        else:
            t_amp[item_of[k]] = a


@njit(cache=True, fastmath=True)
def _accumulate(G, amp, acc):
    """acc[r] += Σ_i G[r, i] amp[i]: the response of a plane's items (``G`` holds one row per
    output; fastmath lets the sums vectorise, deterministic for a given build)."""
    for r in range(acc.shape[0]):
        s = 0.0
        for i in range(amp.shape[0]):
            s += G[r, i] * amp[i]
        acc[r] += s


@njit(cache=True)
def solve_supports(
    lengths,
    inv_GJ,
    v_items,
    l_items,
    t_items,
    Gv,
    Gl,
    Gt,
    B,
    E,
    row_dir,
    row_u,
    sup_plane,
    sup_item,
    sup_u,
    sup_coef,
    tab_ptr,
    tab_comp,
    tab_force,
    base,
    rigid,
    delta,
    fb_item,
    fb_coef,
    fb_query,
    fb_query_idx,
    i_phi0,
    lu,
    lu_rsc,
    lu_csc,
    lu_piv,
    lu_pieces,
    work,
    tol,
    max_newton,
    max_feedback,
    u,
):
    """Solve for the unknowns ``u``: support reactions and the rigid-motion constants.

    Layout of ``u``: [Rz..., w0, θ0, Ry..., v0, λ0, M_roll..., φ0]. Support items (their
    amplitudes set from ``u`` by ``sup_*``) sit among the applied items with amplitude 0 here.
    Station values at the supports are ``B @ u + p``; ``p`` and the rear-end totals
    (Vv, Mv, Vl, Ml, T) of the applied items are ``Σ_i G[:, i] amp_i`` over the items of each
    plane (``Gv``, ``Gl``, ``Gt``: the influence of a unit item on the n_c station values and
    the five totals, one column per item, precomputed per load layout). The system
    has five equilibrium rows ``E @ u = −(Vv, Mv, Vl, Ml, T)(L)`` and one row per support
    direction: rigid ``s = base``, else the spring law ``R = F(δ)`` linearised about the last
    compression ``delta`` (δ = base − s; updated in place, so a caller can warm-start).
    Roll feedback sets torsion items ``fb_item`` to ``fb_coef · φ`` at their stations and
    repeats until φ stops changing. Returns (status, Newton iterations, feedback iterations).
    The factorised system (``lu`` …) is kept between calls and refactored only when a
    spring changes table piece: ``lu_pieces`` = [-1 if valid else -2, piece per row].
    ``work`` holds the scratch arrays (n_c + 5, n_c + 5, n, n_c ints, (n_fq, 2), n_fq), so
    that a re-solve allocates nothing.
    """
    n = u.shape[0]
    n_c = B.shape[0]
    v_amp = v_items[3]
    l_amp = l_items[3]
    t_amp = t_items[3]
    set_support_amplitudes(u, sup_plane, sup_item, sup_u, sup_coef, v_amp, l_amp, t_amp, 0.0)
    n_fb = fb_item.shape[0]
    for k in range(n_fb):
        t_amp[fb_item[k]] = 0.0
    bending, acc, rhs, piece, fb_out, phi_fb = work
    n_fq = fb_query[0].shape[0]
    bending[:] = 0.0
    phi_fb[:] = 0.0
    _accumulate(Gv, v_amp, bending)
    _accumulate(Gl, l_amp, bending)
    newton = 0
    previous_change = np.inf
    for fb_iter in range(max_feedback + 1):
        acc[:] = bending
        _accumulate(Gt, t_amp, acc)
        p = acc[:n_c]
        Vv, Mv, Vl, Ml, Tt = acc[n_c], acc[n_c + 1], acc[n_c + 2], acc[n_c + 3], acc[n_c + 4]
        converged = False
        for it in range(max_newton):
            newton += 1
            rhs[0] = -Vv
            rhs[1] = -Mv
            rhs[2] = -Vl
            rhs[3] = -Ml
            rhs[4] = -Tt
            same = lu_pieces[0] >= -1  # a factorisation exists
            for i in range(n_c):
                d_i = row_dir[i]
                r = 5 + i
                if rigid[d_i]:
                    rhs[r] = base[d_i] - p[i]
                    continue
                lo = tab_ptr[d_i]
                comp = tab_comp[lo : tab_ptr[d_i + 1]]
                force = tab_force[lo : tab_ptr[d_i + 1]]
                j = spring_branch(comp, delta[i])
                if it == 0 and force[j + 1] == force[j]:
                    j = _nearest_rising_piece(force, j)
                piece[i] = j
                same = same and lu_pieces[1 + i] == j
                k_t = (force[j + 1] - force[j]) / (comp[j + 1] - comp[j])
                if k_t > 0.0:  # R = F_j + k_t (base − s − δ_j): s + R / k_t = …
                    rhs[r] = base[d_i] - comp[j] + force[j] / k_t - p[i]
                else:  # a flat piece: the force is known
                    rhs[r] = force[j]
            if not same:  # (re)factor for these pieces: the matrix depends on nothing else
                lu[:5, :] = E
                for i in range(n_c):
                    r = 5 + i
                    lu[r, :] = B[i, :]
                    d_i = row_dir[i]
                    if rigid[d_i]:
                        continue
                    lo = tab_ptr[d_i]
                    comp = tab_comp[lo : tab_ptr[d_i + 1]]
                    force = tab_force[lo : tab_ptr[d_i + 1]]
                    j = piece[i]
                    k_t = (force[j + 1] - force[j]) / (comp[j + 1] - comp[j])
                    if k_t > 0.0:
                        lu[r, row_u[i]] += 1.0 / k_t
                    else:
                        lu[r, :] = 0.0
                        lu[r, row_u[i]] = 1.0
                if not _factor(lu, lu_rsc, lu_csc, lu_piv):
                    lu_pieces[0] = -2
                    return SINGULAR, newton, fb_iter
                lu_pieces[0] = -1
                lu_pieces[1:] = piece
            _lu_solve(lu, lu_rsc, lu_csc, lu_piv, rhs, u)
            # piecewise-linear laws: converged once every compression lies on the piece
            # it was linearised on (a small overlap at the kinks stops flip-flopping)
            converged = True
            for i in range(n_c):
                d_i = row_dir[i]
                if rigid[d_i]:
                    continue
                lo = tab_ptr[d_i]
                hi = tab_ptr[d_i + 1]
                comp = tab_comp[lo:hi]
                j = piece[i]
                s_i = p[i]
                for jj in range(n):
                    s_i += B[i, jj] * u[jj]
                new_delta = base[d_i] - s_i
                slack = 1e-12 * (comp[hi - lo - 1] - comp[0])
                if (j > 0 and new_delta < comp[j] - slack) or (
                    j < hi - lo - 2 and new_delta > comp[j + 1] + slack
                ):
                    converged = False
                delta[i] = new_delta
            if converged:
                break
        if not converged:
            return NEWTON_NOT_CONVERGED, newton, fb_iter
        if n_fb == 0:
            return OK, newton, 0
        # roll feedback: the twist at the loaded stations under the current solution
        set_support_amplitudes(u, sup_plane, sup_item, sup_u, sup_coef, v_amp, l_amp, t_amp, 1.0)
        sweep_torsion(lengths, inv_GJ, t_items, fb_query, u[i_phi0], fb_out)
        set_support_amplitudes(u, sup_plane, sup_item, sup_u, sup_coef, v_amp, l_amp, t_amp, 0.0)
        change = 0.0
        scale = 0.0
        for k in range(n_fq):
            change = max(change, abs(fb_out[k, 1] - phi_fb[k]))
            scale = max(scale, abs(fb_out[k, 1]))
            phi_fb[k] = fb_out[k, 1]
        for k in range(n_fb):
            t_amp[fb_item[k]] = fb_coef[k] * phi_fb[fb_query_idx[k]]
        if change <= tol * scale:
            return OK, newton, fb_iter + 1
        if fb_iter > 2 and change >= previous_change:
            return ROLL_FEEDBACK_DIVERGED, newton, fb_iter + 1
        previous_change = change
    return ROLL_FEEDBACK_DIVERGED, newton, max_feedback


@njit(cache=True)
def deform(
    lengths,
    inv_EIv,
    inv_EIl,
    inv_GJ,
    v_items,
    l_items,
    t_items,
    sup_plane,
    sup_item,
    sup_u,
    sup_coef,
    u,
    i_const,
    queries,
    out_v,
    out_l,
    out_t,
):
    """Full state at the sorted ``queries`` for the solution ``u`` (support items set from
    it). ``i_const`` = indices of (w0, θ0, v0, λ0, φ0) in ``u``. Returns the rear-end totals
    (Vv, Mv, Vl, Ml, T), which are the equilibrium residuals of the solution.
    """
    set_support_amplitudes(
        u, sup_plane, sup_item, sup_u, sup_coef, v_items[3], l_items[3], t_items[3], 1.0
    )
    Vv, Mv = sweep_bending(lengths, inv_EIv, v_items, queries, u[i_const[0]], u[i_const[1]], out_v)
    Vl, Ml = sweep_bending(lengths, inv_EIl, l_items, queries, u[i_const[2]], u[i_const[3]], out_l)
    T = sweep_torsion(lengths, inv_GJ, t_items, queries, u[i_const[4]], out_t)
    return Vv, Mv, Vl, Ml, T
