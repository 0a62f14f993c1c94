"""Linearisation about an operating point and eigen-analysis: natural frequencies, damping
ratios and mode shapes labelled by their dominant joints."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .dynamics import mass_matrix
from .joints import integrate_q
from .model import Model
from .system import Dynamics, TreeDynamics


def linearise(model: Model, q: object, v: object | None = None, *, tau: object | None = None,
              fext: object | None = None, eps: float = 1e-6,
              system: Dynamics | None = None) -> np.ndarray:  # fmt: skip
    """State matrix A (2nv × 2nv) of the dynamics linearised about (q, v): ẋ ≈ A x for
    x = (δ, v − v₀), where q = q₀ ⊕ δ (δ: velocity-space coordinates, see
    :func:`~.joints.integrate_q`). The dynamics columns are central differences of step ``eps``;
    the kinematic block is exact. Meaningful for equilibria and for steady motions of 1-DOF
    coordinates (spinning wheels); about a rotating free joint the attitude coordinates add
    eigenvalues of the coordinates themselves (±i ω/2), not of the physics. ``system``: as in
    :func:`~.equilibrium.static_equilibrium`."""
    if system is None:
        system = TreeDynamics(model, tau, fext)
    elif tau is not None or fext is not None:
        raise ValueError("give tau and fext to the system, not beside it")
    m = model.arrays
    nv = model.nv
    q0 = model.check_q(q)
    v0 = np.zeros(nv) if v is None else model.check_v(v)
    A = np.zeros((2 * nv, 2 * nv))
    A[:nv, nv:] = np.eye(nv)
    for i, kind in enumerate(model.joint_kinds):
        if kind == "free":  # δ̇_lin = Exp(δ_ang) v_lin, δ̇_ang = J_r⁻¹(δ_ang) ω
            j = m.iv[i]
            vl, w = v0[j : j + 3], v0[j + 3 : j + 6]
            A[j : j + 3, j + 3 : j + 6] = -_skew(vl)
            A[j + 3 : j + 6, j + 3 : j + 6] = -0.5 * _skew(w)
    qt, ap, am = np.empty(model.nq), np.empty(nv), np.empty(nv)
    e = np.zeros(nv)
    for k in range(nv):
        e[k] = eps
        integrate_q(m.jtype, m.iq, m.iv, q0, e, 1.0, qt)
        system.accelerations(qt, v0, ap)
        integrate_q(m.jtype, m.iq, m.iv, q0, e, -1.0, qt)
        system.accelerations(qt, v0, am)
        A[nv:, k] = (ap - am) / (2.0 * eps)
        system.accelerations(q0, v0 + e, ap)
        system.accelerations(q0, v0 - e, am)
        A[nv:, nv + k] = (ap - am) / (2.0 * eps)
        e[k] = 0.0
    return A


def _skew(x: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -x[2], x[1]], [x[2], 0.0, -x[0]], [-x[1], x[0], 0.0]])


@dataclass(frozen=True)
class Modes:
    """Oscillatory modes, by increasing frequency: ``frequencies_hz`` (undamped natural
    frequency |λ|/2π), ``damping_ratios`` (−Re λ/|λ|), ``eigenvalues`` (Im λ > 0), ``shapes``
    (nv × n, complex, largest entry 1), ``energy_shares`` (n × joints: each joint's share of the
    mode's kinetic energy) and ``non_oscillatory`` (the real eigenvalues: rigid-body and
    overdamped motions) [1/s]."""

    model: Model
    frequencies_hz: np.ndarray
    damping_ratios: np.ndarray
    eigenvalues: np.ndarray
    shapes: np.ndarray
    energy_shares: np.ndarray
    non_oscillatory: np.ndarray

    def dominant_joints(self, k: int, threshold: float = 0.1) -> list[tuple[str, float]]:
        """Joints holding at least ``threshold`` of mode k's kinetic energy, largest first."""
        share = self.energy_shares[k]
        order = np.argsort(share)[::-1]
        return [(self.model.joint_names[j], float(share[j])) for j in order
                if share[j] >= threshold]  # fmt: skip

    @property
    def labels(self) -> tuple[str, ...]:
        """One label per mode, e.g. ``"cabin 71% + tractor_front 20%"``."""
        return tuple(" + ".join(f"{n} {s:.0%}" for n, s in self.dominant_joints(k))
                     for k in range(len(self.frequencies_hz)))  # fmt: skip


def modes(model: Model, q: object, v: object | None = None, *, tau: object | None = None,
          fext: object | None = None, system: Dynamics | None = None) -> Modes:  # fmt: skip
    """Eigen-analysis of the dynamics linearised about (q, v) (see :func:`linearise`); q is
    normally a :func:`~.equilibrium.static_equilibrium`."""
    nv = model.nv
    A = linearise(model, q, v, tau=tau, fext=fext, system=system)
    lam, vec = np.linalg.eig(A)
    scale = max(1.0, float(np.abs(lam).max()))
    osc = lam.imag > 1e-9 * scale
    order = np.argsort(np.abs(lam[osc]))
    lam_o = lam[osc][order]
    shapes = vec[:nv, osc][:, order]
    shapes = shapes / shapes[np.abs(shapes).argmax(axis=0), np.arange(shapes.shape[1])]
    M = mass_matrix(model, q)
    e = np.abs(np.real(np.conj(shapes) * (M @ shapes)))  # (nv, n) kinetic energy by velocity
    per_joint = np.zeros((shapes.shape[1], model.nb))
    iv = model.arrays.iv
    for j in range(model.nb):
        per_joint[:, j] = e[iv[j] : iv[j + 1]].sum(axis=0)
    per_joint /= np.maximum(per_joint.sum(axis=1, keepdims=True), 1e-300)
    absl = np.abs(lam_o)
    return Modes(
        model=model,
        frequencies_hz=absl / (2.0 * np.pi),
        damping_ratios=-lam_o.real / absl,
        eigenvalues=lam_o,
        shapes=shapes,
        energy_shares=per_joint,
        non_oscillatory=np.sort(lam[~(np.abs(lam.imag) > 1e-9 * scale)].real),
    )
