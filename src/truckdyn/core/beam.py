"""Compiled kernels of the beam chassis (MODEL.md §2).

Station coordinate ``s`` runs from the chassis front end (0) rearward to its rear end (L).
Bending in one plane is marched from the free front end with the exact Euler–Bernoulli
transfer over each interval of constant EI and constant distributed load q:

    V' = V + q d                     (shear: sum of transverse forces ahead of the station)
    M' = M + V d + q d²/2            (moment; EI w'' = M, sagging positive)
    θ' = θ + (M d + V d²/2 + q d³/6) / EI
    w' = w + θ d + (M d²/2 + V d³/6 + q d⁴/24) / EI

Loads are *items* sorted by station: a couple (jump of M), a force (jump of V) or a step of
the distributed load (jump of q; a uniform load over [a, b] is +q at a and −q at b). Nodes
only change EI. Marching through the merged list of nodes, items and query stations is one
O(N + items + queries) pass and exact wherever the items and queries fall. A query records
the state just ahead of any item at the same station (left limit).

Torsion is marched the same way with (t, T, φ): T is the sum of torsional moments ahead of
the station (about forward x, right-hand) and ``φ' = φ − (T d + t d²/2) / GJ`` with φ the
twist about forward x (positive right side down). (MODEL.md writes φ' = φ + T l / GJ for a
twist measured about the marching direction, rearward; about forward x the sign flips.)
A run of segments of equal stiffness with no event inside is marched in one step.
"""

from __future__ import annotations

import numpy as np
from numba import njit

COUPLE = 0
FORCE = 1
STEP = 2

OK = 0
NEWTON_NOT_CONVERGED = 1
ROLL_FEEDBACK_DIVERGED = 2
SINGULAR = 3


@njit(cache=True)
def sweep_bending(x_nodes, inv_EI, item_pos, item_kind, item_amp, queries, w0, theta0, out):
    """March one bending plane; write (V, M, θ, w) at each sorted query into ``out``.

    Returns the state (V, M) at the rear end with every item applied (both vanish at
    equilibrium of a free rear end).
    """
    n_seg = inv_EI.shape[0]
    n_items = item_pos.shape[0]
    q = 0.0
    V = 0.0
    M = 0.0
    th = theta0
    w = w0
    pos = 0.0
    seg = 0
    ii = 0
    nq = queries.shape[0]
    for k in range(nq + 1):
        last = k == nq
        s = x_nodes[n_seg] if last else queries[k]
        while True:
            # next event: an item strictly ahead of s (all items at the end), else s itself
            take_item = ii < n_items and (item_pos[ii] < s or (last and item_pos[ii] <= s))
            target = item_pos[ii] if take_item else s
            while True:
                node = x_nodes[seg + 1]
                if node < target and seg < n_seg - 1 and inv_EI[seg + 1] == inv_EI[seg]:
                    seg += 1  # same stiffness on: march over this node in one go
                    continue
                stop = target if (node >= target or seg == n_seg - 1) else node
                d = stop - pos
                if d > 0.0:
                    c = inv_EI[seg]
                    d2 = d * d
                    w += th * d + (M * d2 / 2.0 + V * d2 * d / 6.0 + q * d2 * d2 / 24.0) * c
                    th += (M * d + V * d2 / 2.0 + q * d2 * d / 6.0) * c
                    M += V * d + q * d2 / 2.0
                    V += q * d
                    pos = stop
                if stop == target:
                    break
                seg += 1
            if not take_item:
                break
            kind = item_kind[ii]
            a = item_amp[ii]
            if kind == FORCE:
                V += a
            elif kind == COUPLE:
                M += a
            else:
                q += a
            ii += 1
        if not last:
            out[k, 0] = V
            out[k, 1] = M
            out[k, 2] = th
            out[k, 3] = w
    return V, M


@njit(cache=True)
def sweep_torsion(x_nodes, inv_GJ, item_pos, item_kind, item_amp, queries, phi0, out):
    """March torsion; write (T, φ) at each sorted query into ``out``; return T at the rear end.

    Item kinds: COUPLE is a point torque (jump of T), STEP a jump of distributed torque t.
    """
    n_seg = inv_GJ.shape[0]
    n_items = item_pos.shape[0]
    t = 0.0
    T = 0.0
    phi = phi0
    pos = 0.0
    seg = 0
    ii = 0
    nq = queries.shape[0]
    for k in range(nq + 1):
        last = k == nq
        s = x_nodes[n_seg] if last else queries[k]
        while True:
            take_item = ii < n_items and (item_pos[ii] < s or (last and item_pos[ii] <= s))
            target = item_pos[ii] if take_item else s
            while True:
                node = x_nodes[seg + 1]
                if node < target and seg < n_seg - 1 and inv_GJ[seg + 1] == inv_GJ[seg]:
                    seg += 1  # same stiffness on: march over this node in one go
                    continue
                stop = target if (node >= target or seg == n_seg - 1) else node
                d = stop - pos
                if d > 0.0:
                    phi -= (T * d + t * d * d / 2.0) * inv_GJ[seg]
                    T += t * d
                    pos = stop
                if stop == target:
                    break
                seg += 1
            if not take_item:
                break
            if item_kind[ii] == COUPLE:
                T += item_amp[ii]
            else:
                t += item_amp[ii]
            ii += 1
        if not last:
            out[k, 0] = T
            out[k, 1] = phi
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
def spring_force(comp, force, delta):
    """Piecewise-linear force at compression ``delta`` and its slope (linear extrapolation)."""
    j = spring_branch(comp, delta)
    slope = (force[j + 1] - force[j]) / (comp[j + 1] - comp[j])
    return force[j] + slope * (delta - comp[j]), slope


@njit(cache=True)
def _solve_small(A, b, x):
    """Solve A x = b in place (A, b overwritten) for the small support system.

    Rows, then columns, are scaled to unit max-norm (the unknowns mix N, N m, m and rad),
    then Gaussian elimination with partial pivoting. Returns False if A is singular.
    A hand-written solver: LAPACK through NumPy costs more here than the whole O(N) pass.
    """
    n = A.shape[0]
    col = np.empty(n)
    for i in range(n):
        m = 0.0
        for j in range(n):
            m = max(m, abs(A[i, j]))
        if m == 0.0:
            return False
        for j in range(n):
            A[i, j] /= m
        b[i] /= m
    for j in range(n):
        m = 0.0
        for i in range(n):
            m = max(m, abs(A[i, j]))
        if m == 0.0:
            return False
        col[j] = 1.0 / m
        for i in range(n):
            A[i, j] *= col[j]
    for k in range(n):
        piv = k
        for i in range(k + 1, n):
            if abs(A[i, k]) > abs(A[piv, k]):
                piv = i
        if abs(A[piv, k]) < 1e-300:
            return False
        if piv != k:
            for j in range(n):
                A[k, j], A[piv, j] = A[piv, j], A[k, j]
            b[k], b[piv] = b[piv], b[k]
        for i in range(k + 1, n):
            f = A[i, k] / A[k, k]
            if f != 0.0:
                for j in range(k + 1, n):
                    A[i, j] -= f * A[k, j]
                b[i] -= f * b[k]
    for k in range(n - 1, -1, -1):
        acc = b[k]
        for j in range(k + 1, n):
            acc -= A[k, j] * x[j]
        x[k] = acc / A[k, k]
    for j in range(n):
        x[j] *= col[j]
    return True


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


@njit(cache=True)
def solve_supports(
    x_nodes, inv_EIv, inv_EIl, inv_GJ,
    v_pos, v_kind, v_amp, l_pos, l_kind, l_amp, t_pos, t_kind, t_amp,
    sup_query, B, E,
    row_query, row_kind, row_cos, row_sin, row_dir, row_u,
    sup_plane, sup_item, sup_u, sup_coef,
    tab_ptr, tab_comp, tab_force, base, rigid, delta,
    fb_item, fb_coef, fb_query_pos, fb_query_idx, i_phi0,
    tol, max_newton, max_feedback, u,
):
    """Solve for the unknowns ``u``: support reactions and the rigid-motion constants.

    Layout of ``u``: [Rz..., w0, θ0, Ry..., v0, λ0, M_roll..., φ0]. Support items (their
    amplitudes set from ``u`` by ``sup_*``) sit among the applied items with amplitude 0 here.
    Station values at the supports are ``B @ u + p`` with ``p`` the response to the applied
    items at query ``row_query`` (kind 0: w, 1: v, 2: φ_eff = cos ψ φ + sin ψ θ). The system
    has five equilibrium rows ``E @ u = −(Vv, Mv, Vl, Ml, T)(L)`` and one row per support
    direction: rigid ``s = base``, else the spring law ``R = F(δ)`` linearised about the last
    compression ``delta`` (δ = base − s; updated in place, so a caller can warm-start).
    Roll feedback sets torsion items ``fb_item`` to ``fb_coef · φ`` at their stations and
    repeats until φ stops changing. Returns (status, Newton iterations, feedback iterations).
    """
    n = u.shape[0]
    n_c = B.shape[0]
    ns = sup_query.shape[0]
    out_v = np.empty((ns, 4))
    out_l = np.empty((ns, 4))
    out_t = np.empty((ns, 2))
    set_support_amplitudes(u, sup_plane, sup_item, sup_u, sup_coef, v_amp, l_amp, t_amp, 0.0)
    n_fb = fb_item.shape[0]
    for k in range(n_fb):
        t_amp[fb_item[k]] = 0.0
    Vv, Mv = sweep_bending(x_nodes, inv_EIv, v_pos, v_kind, v_amp, sup_query, 0.0, 0.0, out_v)
    Vl, Ml = sweep_bending(x_nodes, inv_EIl, l_pos, l_kind, l_amp, sup_query, 0.0, 0.0, out_l)
    fb_out = np.empty((fb_query_pos.shape[0], 2))
    phi_fb = np.zeros(fb_query_pos.shape[0])
    p = np.empty(n_c)
    A = np.empty((n, n))
    rhs = np.empty(n)
    newton = 0
    previous_change = np.inf
    for fb_iter in range(max_feedback + 1):
        Tt = sweep_torsion(x_nodes, inv_GJ, t_pos, t_kind, t_amp, sup_query, 0.0, out_t)
        for i in range(n_c):
            sq = row_query[i]
            if row_kind[i] == 0:
                p[i] = out_v[sq, 3]
            elif row_kind[i] == 1:
                p[i] = out_l[sq, 3]
            else:
                p[i] = row_cos[i] * out_t[sq, 1] + row_sin[i] * out_v[sq, 2]
        converged = False
        for _ in range(max_newton):
            newton += 1
            A[:5, :] = E
            rhs[0] = -Vv
            rhs[1] = -Mv
            rhs[2] = -Vl
            rhs[3] = -Ml
            rhs[4] = -Tt
            for i in range(n_c):
                d_i = row_dir[i]
                r = 5 + i
                A[r, :] = B[i, :]
                if rigid[d_i]:
                    rhs[r] = base[d_i] - p[i]
                    continue
                lo = tab_ptr[d_i]
                hi = tab_ptr[d_i + 1]
                f, k_t = spring_force(tab_comp[lo:hi], tab_force[lo:hi], delta[i])
                if k_t > 0.0:  # s + R / k_t = base − δ* + F(δ*) / k_t
                    A[r, row_u[i]] += 1.0 / k_t
                    rhs[r] = base[d_i] - delta[i] + f / k_t - p[i]
                else:  # a flat branch: the force is known
                    A[r, :] = 0.0
                    A[r, row_u[i]] = 1.0
                    rhs[r] = f
            if not _solve_small(A, rhs, u):
                return SINGULAR, newton, fb_iter
            # piecewise-linear laws: converged once every compression stays on the piece
            # it was linearised on (a small overlap at the kinks stops flip-flopping)
            converged = True
            for i in range(n_c):
                d_i = row_dir[i]
                if rigid[d_i]:
                    continue
                lo = tab_ptr[d_i]
                hi = tab_ptr[d_i + 1]
                comp = tab_comp[lo:hi]
                j = spring_branch(comp, delta[i])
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
        sweep_torsion(x_nodes, inv_GJ, t_pos, t_kind, t_amp, fb_query_pos, u[i_phi0], fb_out)
        set_support_amplitudes(u, sup_plane, sup_item, sup_u, sup_coef, v_amp, l_amp, t_amp, 0.0)
        change = 0.0
        scale = 0.0
        for k in range(fb_query_pos.shape[0]):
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
    x_nodes, inv_EIv, inv_EIl, inv_GJ,
    v_pos, v_kind, v_amp, l_pos, l_kind, l_amp, t_pos, t_kind, t_amp,
    sup_plane, sup_item, sup_u, sup_coef, u, i_const, queries, out_v, out_l, out_t,
):
    """Full state at sorted ``queries`` for the solution ``u`` (support items set from it).

    ``i_const`` = indices of (w0, θ0, v0, λ0, φ0) in ``u``. Returns the rear-end totals
    (Vv, Mv, Vl, Ml, T), which are the equilibrium residuals of the solution.
    """
    set_support_amplitudes(u, sup_plane, sup_item, sup_u, sup_coef, v_amp, l_amp, t_amp, 1.0)
    Vv, Mv = sweep_bending(
        x_nodes, inv_EIv, v_pos, v_kind, v_amp, queries, u[i_const[0]], u[i_const[1]], out_v
    )
    Vl, Ml = sweep_bending(
        x_nodes, inv_EIl, l_pos, l_kind, l_amp, queries, u[i_const[2]], u[i_const[3]], out_l
    )
    T = sweep_torsion(x_nodes, inv_GJ, t_pos, t_kind, t_amp, queries, u[i_const[4]], out_t)
    return Vv, Mv, Vl, Ml, T
