"""The compiled vehicle: tree dynamics plus the vehicle's force elements, one call each for
the joint accelerations and for the static imbalance. ``x`` below is the vehicle's
:class:`Work` (force-element states, inputs and outputs), kept apart from the tree's q and v.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from truckdyn.multibody.dynamics import aba_passes, element_forces, kinematics, rnea_passes
from truckdyn.multibody.joints import integrate_q
from truckdyn.multibody.model import Data, ModelArrays
from truckdyn.road.kernel import RoadArrays
from truckdyn.tyres.kernel import relax
from truckdyn.tyres.mf import N_OUT

from .beam_kernel import (
    DPHI,
    BeamArrays,
    BeamWork,
    apply_feedback,
    beam_step,
    keep_body_terms,
    move_mounts,
    new_beam_work,
)
from .elements import (
    N_STRUT_OUT,
    N_TYRE_OUT,
    TY_RE,
    TY_SIGMA_X,
    TY_SIGMA_Y,
    TY_SLIP_LIMIT_X,
    TY_SLIP_LIMIT_Y,
    TY_VSX,
    TY_VSY,
    TY_VX,
    ElementArrays,
    lash_forces,
    levelling_step,
    strut_forces,
    tyre_forces,
)


class Work(NamedTuple):
    """Per-run vehicle arrays: states (``level`` [N] per strut, ``tyre_state`` (nt, 2) [m],
    the beam chassis' ``beam``), inputs (``steer`` per tyre [rad], generalised forces
    ``tau`` (nv), wrenches ``fext`` (nb, 6), ``contact`` (nt, 2): a co-simulation host's road
    height added under each tyre [m] and its friction scale) and outputs of the last force
    evaluation (``struts`` (ns, 4), their points and forces on b (ns, 3), ``tyres`` (nt, 21));
    ``scratch`` is the tyre kernel's."""

    level: np.ndarray
    tyre_state: np.ndarray
    steer: np.ndarray
    tau: np.ndarray
    fext: np.ndarray
    struts: np.ndarray
    strut_points: np.ndarray
    strut_force: np.ndarray
    tyres: np.ndarray
    scratch: np.ndarray  # (2, N_OUT)
    active: np.ndarray  # (ns,), extra strut forces [N] (an active suspension's)
    contact: np.ndarray  # (nt, 2), host road height added [m], friction scale
    beam: BeamWork
    road: RoadArrays


def new_work(nb: int, nv: int, ns: int, nt: int, ba: BeamArrays, road: RoadArrays) -> Work:
    """A zeroed :class:`Work` for a vehicle of these sizes on ``road``."""
    return Work(
        np.zeros(ns),
        np.zeros((nt, 2)),
        np.zeros(nt),
        np.zeros(nv),
        np.zeros((nb, 6)),
        np.zeros((ns, N_STRUT_OUT)),
        np.zeros((ns, 3)),
        np.zeros((ns, 3)),
        np.zeros((nt, N_TYRE_OUT)),
        np.zeros((2, N_OUT)),
        np.zeros(ns),
        np.column_stack([np.zeros(nt), np.ones(nt)]),
        new_beam_work(ba, ns, nb, nv),
        road,
    )


def copy_work(x: Work, road: RoadArrays | None = None) -> Work:
    """An independent copy of a :class:`Work` (a run starts from an equilibrium's), on
    ``road`` if given."""
    arrays = (a.copy() for a in x[:-2])
    return Work(*arrays, BeamWork(*(a.copy() for a in x.beam)), x.road if road is None else road)


@njit(cache=True, error_model="numpy", inline="always")
def vehicle_forces(m: ModelArrays, ea: ElementArrays, d: Data, q: np.ndarray, v: np.ndarray,
                   x: Work) -> None:  # fmt: skip
    """After kinematics: the inputs and every force element into ``d.tau`` and ``d.fext``."""
    d.tau[:] = x.tau
    d.fext[:, :] = x.fext
    element_forces(m, d, q, v, d.tau, d.fext)
    twist = x.beam.joint_twist
    for a in range(twist.shape[0]):  # joint springs act on the angle to the deformed frame
        d.tau[a] += m.stiffness[a] * twist[a]
    lash_forces(ea, q, v, twist, d.tau)
    for e in range(x.active.shape[0]):
        x.level[e] += x.active[e]
    strut_forces(ea, d, x.level, x.beam.mount, d.fext, x.struts, x.strut_points, x.strut_force)
    for e in range(x.active.shape[0]):
        x.level[e] -= x.active[e]
    tyre_forces(ea, d, x.road, x.contact, x.tyre_state, x.steer, d.fext, x.tyres, x.scratch[0],
                x.scratch[1])  # fmt: skip
    apply_feedback(d, x.beam, d.fext)


@njit(cache=True, error_model="numpy")
def accelerations(m: ModelArrays, ea: ElementArrays, d: Data, q: np.ndarray, v: np.ndarray,
                  x: Work, qdd: np.ndarray) -> None:  # fmt: skip
    """Joint accelerations ``qdd`` of the vehicle."""
    kinematics(m, d, q, v)
    vehicle_forces(m, ea, d, q, v, x)
    keep_body_terms(d, x.beam)
    aba_passes(m, d, d.tau, d.fext, qdd)


MAX_COUPLING_ITERATIONS = 30


@njit(cache=True, error_model="numpy")
def predict_beam(ba: BeamArrays, ea: ElementArrays, bw: BeamWork) -> None:
    """Before a run's step: the deformation and the loads it answers (``bw.expected``)
    extrapolated linearly in time from the last two solves, and the roll feedback's couple
    from the last two steps. The beam is linear in its loads, so the extrapolated
    deformation is the solve of the extrapolated loads: the error estimate
    (:func:`~.beam_kernel.error_estimate`) bounds its error by the difference of the loads
    collected on it from those, and keeps it (its mounts moved, nothing solved) while that
    bound is within the tolerances."""
    bw.counts[0] += 1
    at0, at1 = bw.solved_at[0], bw.solved_at[1]
    r = (bw.counts[0] - at1) / (at1 - at0) if at1 > at0 else 0.0
    for n in range(bw.deformation.shape[0]):
        for c in range(3):
            bw.deformation[n, c] = bw.shape[n, c] + r * (bw.shape[n, c] - bw.older_shape[n, c])
        for c in range(5):
            bw.expected[n, c] = bw.solved[n, c] + r * (bw.solved[n, c] - bw.older[n, c])
    for i in range(bw.couple.shape[0]):
        step = bw.couple[i] - bw.couple_last[i]
        bw.couple_last[i] = bw.couple[i]
        bw.couple[i] += step
    move_mounts(ba, ea.st_pa, bw)


@njit(cache=True, error_model="numpy", inline="always")
def keep_solve(bw: BeamWork) -> None:
    """The step's solve becomes the last of the two the predictor extrapolates from."""
    bw.older[:, :] = bw.solved
    bw.older_shape[:, :] = bw.shape
    bw.solved[:, :] = bw.expected
    bw.shape[:, :] = bw.deformation
    bw.solved_at[0] = bw.solved_at[1]
    bw.solved_at[1] = bw.counts[0]


@njit(cache=True, error_model="numpy")
def coupled_beam_step(m: ModelArrays, ea: ElementArrays, ba: BeamArrays, d: Data,
                      q: np.ndarray, v: np.ndarray, x: Work, qdd: np.ndarray) -> None:  # fmt: skip
    """The beam chassis' step of a run after :func:`predict_beam` and :func:`accelerations`
    at (q, v), converged with the dynamics at this state. The deformation D and the dynamics
    form an algebraic loop: the mount loads and the roll feedback's couple (``bw.couple``)
    change the bodies' accelerations, hence the joints' and d'Alembert loads the solve F
    takes. So when the error estimate re-solves, D_{k+1} = D_k + ω_k (F(D_k) − D_k) with the
    dynamics re-evaluated on each D_{k+1}, until no node moves by more than the frame's
    deformation tolerances, ω being Aitken's (Irons–Tuck) factor, which damps the loop's
    alternating mode; and the dynamics are re-evaluated too while the couple they used
    differs from the one of the loads collected on them by more than the frame's couple
    tolerance (a couple lagged by a step gives a first-order error: 0.5 % of the tractor's
    lateral acceleration peak in the 60 km/h lane change at 4 ms). ``qdd`` is left as the
    accelerations of the last evaluation; ``bw.counts`` counts steps, re-solves and
    re-evaluations."""
    bw = x.beam
    if ba.body.shape[0] == 0:
        return
    bw.couple_used[:] = bw.couple
    solved = beam_step(m, ba, ea, d, q, v, qdd, x.strut_points, x.strut_force, d.fext, bw,
                       False)  # fmt: skip
    deformation, previous, residual = bw.deformation, bw.previous, bw.residual
    omega = min(1.0, max(0.1, bw.omega[0]))
    for k in range(MAX_COUPLING_ITERATIONS):
        worst, num, den = 0.0, 0.0, 0.0
        for i in range(bw.couple.shape[0]):
            f = ba.frame_of[i]
            if f >= 0:
                worst = max(worst, abs(bw.couple[i] - bw.couple_used[i]) / ba.tol[f, 2])
        if solved:
            for f in range(ba.body.shape[0]):
                for n in range(ba.ptr[f], ba.ptr[f + 1]):
                    for c in range(3):
                        r = (deformation[n, c] - previous[n, c]) / ba.tol[f, 1 if c == DPHI else 0]
                        worst = max(worst, abs(r))
                        dr = r - residual[n, c]
                        num += residual[n, c] * dr
                        den += dr * dr
                        residual[n, c] = r
        if worst <= 1.0:
            break  # F(D_k) kept: within the tolerances of D_k, on which qdd was evaluated
        if solved:
            if k > 0 and den > 0.0:
                omega = min(1.0, max(0.1, -omega * num / den))
            for n in range(deformation.shape[0]):
                for c in range(3):
                    deformation[n, c] = previous[n, c] + omega * (deformation[n, c]
                                                                  - previous[n, c])  # fmt: skip
            move_mounts(ba, ea.st_pa, bw)
        bw.couple_used[:] = bw.couple
        accelerations(m, ea, d, q, v, x, qdd)
        solved = beam_step(m, ba, ea, d, q, v, qdd, x.strut_points, x.strut_force, d.fext, bw,
                           solved) or solved  # fmt: skip
        bw.counts[2] += 1
    bw.omega[0] = omega
    if solved:
        bw.counts[1] += 1
        keep_solve(bw)


@njit(cache=True, error_model="numpy")
def static_residual(m: ModelArrays, ea: ElementArrays, d: Data, q: np.ndarray, x: Work,
                    out: np.ndarray) -> None:  # fmt: skip
    """Generalised-force imbalance at rest [N, N m] (zero at an equilibrium)."""
    d.qdd[:] = 0.0
    kinematics(m, d, q, d.qdd)
    vehicle_forces(m, ea, d, q, d.qdd, x)
    rnea_passes(m, d, d.qdd, d.fext, out)
    for a in range(out.shape[0]):
        out[a] -= d.tau[a]


@njit(cache=True, error_model="numpy")
def relax_tyres(m: ModelArrays, ea: ElementArrays, x: Work, dt: float, qdd: np.ndarray) -> None:
    """Advances every tyre's contact deflection by ``dt`` [s] from the last evaluation, its
    slip speed taken at the step's *new* wheel speed (Ω + dt·Ω̇): with the old one the
    tyre–wheel oscillator is stepped explicitly and grows below V ≈ σκ ω_n² dt / 2 (about
    3 m/s for a truck wheel at 1 ms); with the new one the pair is symplectic."""
    for t in range(ea.ty_body.shape[0]):
        o = x.tyres[t]
        vsx = o[TY_VSX] - o[TY_RE] * dt * qdd[m.iv[ea.ty_body[t]]]
        relax(
            ea.ty_params[t],
            x.tyre_state[t],
            o[TY_SIGMA_X],
            o[TY_SIGMA_Y],
            o[TY_VX],
            vsx,
            o[TY_VSY],
            dt,
            o[TY_SLIP_LIMIT_X],
            o[TY_SLIP_LIMIT_Y],
        )


@njit(cache=True, error_model="numpy", inline="always")
def advance(m: ModelArrays, ea: ElementArrays, q: np.ndarray, v: np.ndarray, x: Work,
            qdd: np.ndarray, dt: float) -> None:  # fmt: skip
    """One step of ``dt`` [s] after the accelerations ``qdd``: v += dt·a, q ⊕= dt·v, the
    tyres' deflections and the levelling offsets."""
    for a in range(v.shape[0]):
        v[a] += dt * qdd[a]
    integrate_q(m.jtype, m.iq, m.iv, q, v, dt, q)
    relax_tyres(m, ea, x, dt, qdd)
    levelling_step(ea, x.struts, x.level, dt)
