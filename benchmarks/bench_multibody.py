"""Multibody core figures: forward dynamics on the 44-DOF tractor + semi-trailer (inside a
compiled loop, and against ``pin.aba`` called from Python on the same tree and state, same run),
10 s of RK4 at 1 ms with joint springs/dampers, and the cost per body at 10–80 bodies (O(n)).

Times are the best of several repetitions (these machines drift by tens of percent between
runs; compare ratios from one run).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
from numba import njit

from truckdyn.multibody import aba, simulate, static_equilibrium
from truckdyn.multibody.dynamics import aba_passes, forward_dynamics_kernel, kinematics
from truckdyn.multibody.examples import random_state, random_tree, tractor_semitrailer

# the Pinocchio twin of a model lives with the tests (Pinocchio is a test/benchmark dependency)
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "multibody"))


# not cached: Numba's cache does not notice edits of the kernels these loops compile in
@njit
def _aba_loop(m, d, q, v, tau, fext, qdd, n: int) -> None:
    for _ in range(n):
        kinematics(m, d, q, v)
        aba_passes(m, d, tau, fext, qdd)


@njit
def _fd_loop(m, d, q, v, tau, fext, qdd, n: int) -> None:
    for _ in range(n):  # as the integrators call it: with joint springs/dampers and bushings
        forward_dynamics_kernel(m, d, q, v, tau, fext, qdd)


def _best_us(fn, n: int, repeats: int = 7) -> float:
    """Best time per call [µs] of ``fn(n)`` (which makes n calls)."""
    best = np.inf
    for _ in range(repeats):
        t = time.perf_counter()
        fn(n)
        best = min(best, (time.perf_counter() - t) / n)
    return best * 1e6


def _aba_us(model, rng, loop=_aba_loop) -> tuple[float, tuple]:
    """Best µs per evaluation of ``loop`` at a random state, and that state."""
    q, v, _ = random_state(model, rng, 0.3)
    tau = rng.normal(size=model.nv)
    fext = rng.normal(size=(model.nb, 6))
    d, qdd = model.new_data(), np.empty(model.nv)
    args = (model.arrays, d, q, v, tau, fext, qdd)
    loop(*args, 1)
    return _best_us(lambda n: loop(*args, n), 5000), (q, v, tau, fext)


def run() -> dict[str, float]:
    import pinocchio as pin
    from pinocchio_twin import PinTwin

    rng = np.random.default_rng(2026)
    truck = tractor_semitrailer()
    ours, (q, v, tau, fext) = _aba_us(truck, rng)
    with_elements, _ = _aba_us(truck, rng, _fd_loop)

    tw = PinTwin(truck)
    qp, vp, tp, fe = tw.q(q), tw.v(v), tw.v(tau), tw.set_fext(q, fext)

    def pin_calls(n: int) -> None:
        for _ in range(n):
            pin.aba(tw.pm, tw.pd, qp, vp, tp, fe)

    pin_us = _best_us(pin_calls, 2000)
    agreement = float(np.abs(tw.v_back(pin.aba(tw.pm, tw.pd, qp, vp, tp, fe))
                             - aba(truck, q, v, tau, fext)).max())  # fmt: skip
    data = truck.new_data()

    def python_calls(n: int) -> None:
        for _ in range(n):
            aba(truck, q, v, tau, fext, data=data)

    python_us = _best_us(python_calls, 2000)

    q0 = static_equilibrium(truck).q
    v0 = 0.1 * rng.normal(size=truck.nv)
    simulate(truck, q0, v0, 0.01, 1e-3)  # compile
    rk4 = min(_timed(lambda: simulate(truck, q0, v0, 10.0, 1e-3, every=10)) for _ in range(3))
    euler = min(_timed(lambda: simulate(truck, q0, v0, 10.0, 1e-3, method="euler", every=10))
                for _ in range(3))  # fmt: skip

    per_body = {}
    for n in (10, 20, 40, 80):
        us, _ = _aba_us(random_tree(n, np.random.default_rng(n)), rng)
        per_body[str(n)] = us / n
    return {
        "aba_us_44dof": ours,
        "aba_speedup_vs_pinocchio": pin_us / ours,
        "forward_dynamics_with_elements_us_44dof": with_elements,
        "pin_aba_python_us_44dof": pin_us,
        "aba_python_call_us_44dof": python_us,
        "aba_vs_pinocchio_max_abs_diff": agreement,
        "rk4_10s_1ms_s_44dof": rk4,
        "euler_10s_1ms_s_44dof": euler,
        "aba_us_per_body": per_body,
    }


def _timed(fn) -> float:
    t = time.perf_counter()
    fn()
    return time.perf_counter() - t
