"""Time integration: compiled fixed-step loops (RK4, semi-implicit Euler) over a whole run, and an
adaptive reference through :func:`scipy.integrate.solve_ivp` for accuracy studies.

Inputs ``tau`` (generalised forces) and ``fext`` (external wrenches, see
:meth:`Model.check_fext`) are held constant over the run, or between the calls of a Python
controller at the control rate; the model's force elements (joint springs/dampers, bushings) act
throughout.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numba import njit

from .dynamics import forward_dynamics_kernel
from .joints import integrate_q, normalise_q, qdot
from .model import Data, Model, ModelArrays

METHODS = ("rk4", "euler")


@njit(cache=True, error_model="numpy", inline="always")
def _derivative(m: ModelArrays, d: Data, q, v, tau, fext, dq, dv) -> None:
    qdot(m.jtype, m.iq, m.iv, q, v, dq)
    forward_dynamics_kernel(m, d, q, v, tau, fext, dv)


@njit(cache=True, error_model="numpy")
def _finite(x: np.ndarray) -> bool:
    for a in range(x.shape[0]):
        if not np.isfinite(x[a]):
            return False
    return True


@njit(cache=True, error_model="numpy")
def run_loop(m: ModelArrays, d: Data, method: int, q: np.ndarray, v: np.ndarray, tau: np.ndarray,
             fext: np.ndarray, dt: float, step0: int, n_steps: int, every: int, bq: np.ndarray,
             bv: np.ndarray, q_out: np.ndarray, v_out: np.ndarray) -> int:  # fmt: skip
    """Advances (q, v) in place from step ``step0`` by ``n_steps`` steps of ``dt`` [s] (method
    0: RK4, 1: semi-implicit Euler), storing the state of every step that is a multiple of
    ``every`` in ``q_out``/``v_out`` (row step // every). ``bq`` (5, nq) and ``bv`` (5, nv) are
    work buffers. Returns -1, or the step at which the state stopped being finite."""
    if step0 == 0:
        q_out[0] = q
        v_out[0] = v
    nq, nv = q.shape[0], v.shape[0]
    kq0, kq1, kq2, kq3, qs = bq[0], bq[1], bq[2], bq[3], bq[4]
    kv0, kv1, kv2, kv3, vs = bv[0], bv[1], bv[2], bv[3], bv[4]
    h2 = 0.5 * dt
    h6 = dt / 6.0
    for step in range(step0 + 1, step0 + n_steps + 1):
        if method == 0:
            _derivative(m, d, q, v, tau, fext, kq0, kv0)
            for a in range(nq):
                qs[a] = q[a] + h2 * kq0[a]
            for a in range(nv):
                vs[a] = v[a] + h2 * kv0[a]
            _derivative(m, d, qs, vs, tau, fext, kq1, kv1)
            for a in range(nq):
                qs[a] = q[a] + h2 * kq1[a]
            for a in range(nv):
                vs[a] = v[a] + h2 * kv1[a]
            _derivative(m, d, qs, vs, tau, fext, kq2, kv2)
            for a in range(nq):
                qs[a] = q[a] + dt * kq2[a]
            for a in range(nv):
                vs[a] = v[a] + dt * kv2[a]
            _derivative(m, d, qs, vs, tau, fext, kq3, kv3)
            for a in range(nq):
                q[a] += h6 * (kq0[a] + 2.0 * (kq1[a] + kq2[a]) + kq3[a])
            for a in range(nv):
                v[a] += h6 * (kv0[a] + 2.0 * (kv1[a] + kv2[a]) + kv3[a])
            normalise_q(m.jtype, m.iq, q)
        else:
            forward_dynamics_kernel(m, d, q, v, tau, fext, kv0)
            for a in range(nv):
                v[a] += dt * kv0[a]
            integrate_q(m.jtype, m.iq, m.iv, q, v, dt, q)
        if not _finite(v):
            return step
        if step % every == 0:
            q_out[step // every] = q
            v_out[step // every] = v
    return -1


@dataclass(frozen=True)
class Trajectory:
    """Time history: ``t`` (n,) [s], ``q`` (n, nq), ``v`` (n, nv)."""

    model: Model
    t: np.ndarray
    q: np.ndarray
    v: np.ndarray

    def joint_q(self, joint: str) -> np.ndarray:
        """History of a joint's coordinates, (n, nq_joint)."""
        return self.q[:, self.model.q_slice(joint)]

    def joint_v(self, joint: str) -> np.ndarray:
        """History of a joint's velocities, (n, nv_joint)."""
        return self.v[:, self.model.v_slice(joint)]


Controller = Callable[[float, np.ndarray, np.ndarray], tuple[object, object]]


def simulate(model: Model, q0: object, v0: object, t_end: float, dt: float, *,
             method: str = "rk4", tau: object | None = None, fext: object | None = None,
             every: int = 1, controller: Controller | None = None,
             control_every: int | None = None, data: Data | None = None) -> Trajectory:  # fmt: skip
    """Fixed-step simulation from (q0, v0) over [0, t_end] [s] with step ``dt`` [s] as compiled
    loops; keeps every ``every``-th step. ``method``: ``"rk4"`` (4 evaluations per step) or
    ``"euler"`` (semi-implicit/symplectic Euler, 1 evaluation).

    ``controller(t, q, v) -> (tau, fext)`` (either may be None), if given, is called from Python
    every ``control_every`` steps; what it returns is added to ``tau``/``fext`` and held until
    its next call (zero-order hold). Between calls the run stays in one compiled loop."""
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r}; known methods: {', '.join(METHODS)}")
    if not (np.isfinite(dt) and dt > 0.0):
        raise ValueError(f"dt must be a positive time step [s], got {dt}")
    if not (np.isfinite(t_end) and t_end >= 0.0):
        raise ValueError(f"t_end must be a non-negative time [s], got {t_end}")
    if int(every) != every or every < 1:
        raise ValueError(f"every must be a positive integer, got {every}")
    n_steps = round(t_end / dt)
    if abs(n_steps * dt - t_end) > 1e-9 * max(t_end, dt):
        raise ValueError(f"t_end = {t_end} s is not a whole number of steps of {dt} s")
    if n_steps % every:
        raise ValueError(f"{n_steps} steps are not a whole number of outputs every {every} steps")
    if controller is None:
        if control_every is not None:
            raise ValueError("control_every needs a controller")
        period = max(n_steps, 1)
    else:
        if control_every is None or int(control_every) != control_every or control_every < 1:
            raise ValueError(f"control_every must be a positive integer, got {control_every}")
        period = int(control_every)
    q = model.check_q(q0).copy()
    v = model.check_v(v0).copy()
    tau_a, fext_a = model.check_tau(tau), model.check_fext(fext)
    n_out = n_steps // every + 1
    q_out, v_out = np.empty((n_out, model.nq)), np.empty((n_out, model.nv))
    d = model.new_data() if data is None else data
    bq, bv = np.empty((5, model.nq)), np.empty((5, model.nv))
    for start in range(0, max(n_steps, 1), period):
        steps = min(period, n_steps - start)
        tau_k, fext_k = tau_a, fext_a
        if controller is not None:
            out = controller(start * dt, q.copy(), v.copy())
            if not (isinstance(out, tuple) and len(out) == 2):
                raise ValueError(f"the controller must return (tau, fext), got {out!r}")
            ctau, cfext = out
            tau_k = tau_a + model.check_tau(ctau)
            fext_k = fext_a + model.check_fext(cfext)
        status = run_loop(model.arrays, d, METHODS.index(method), q, v, tau_k, fext_k,
                          float(dt), start, steps, int(every), bq, bv, q_out, v_out)  # fmt: skip
        if status >= 0:
            raise FloatingPointError(
                f"the state became non-finite at t = {status * dt:g} s ({method}, "
                f"dt = {dt:g} s): the step is too large for the model's stiffest mode, or the "
                "model is unstable"
            )
    return Trajectory(model, np.arange(n_out) * (dt * every), q_out, v_out)


def simulate_reference(model: Model, q0: object, v0: object, t_eval: object, *,
                       rtol: float = 1e-10, atol: float = 1e-10, method: str = "DOP853",
                       tau: object | None = None,
                       fext: object | None = None) -> Trajectory:  # fmt: skip
    """Adaptive reference solution by :func:`scipy.integrate.solve_ivp` on the compiled
    right-hand side, reported at the times ``t_eval`` [s] (increasing, starting at 0).
    Quaternions drift off unit norm within the tolerance and are normalised on output."""
    from scipy.integrate import solve_ivp  # 1–2 s to import: only the accuracy studies need it

    t = np.asarray(t_eval, dtype=np.float64)
    if t.ndim != 1 or t.size < 1 or t[0] != 0.0 or np.any(np.diff(t) <= 0.0):
        raise ValueError("t_eval must be increasing times [s] starting at 0")
    nq, nv = model.nq, model.nv
    x0 = np.concatenate([model.check_q(q0), model.check_v(v0)])
    d, m = model.new_data(), model.arrays
    tau_a, fext_a = model.check_tau(tau), model.check_fext(fext)

    def rhs(_t: float, x: np.ndarray) -> np.ndarray:
        out = np.empty(nq + nv)
        _derivative(m, d, x[:nq], x[nq:], tau_a, fext_a, out[:nq], out[nq:])
        return out

    sol = solve_ivp(rhs, (0.0, float(t[-1])), x0, method=method, t_eval=t, rtol=rtol, atol=atol)
    if not sol.success:
        raise RuntimeError(f"reference integration failed: {sol.message}")
    q = np.ascontiguousarray(sol.y[:nq].T)
    for row in q:
        normalise_q(m.jtype, m.iq, row)
    return Trajectory(model, t.copy(), q, np.ascontiguousarray(sol.y[nq:].T))
