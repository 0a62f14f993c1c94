"""Tyres: the compiled Magic Formula steady state, 12 tyres per call, against NumPy.

The case: a 12-tyre vehicle (every tyre its own operating point: loads 0.5–1.5 FNOMIN,
|κ| ≤ 0.2, |α| ≤ 0.2 rad, |γ| ≤ 0.05 rad, 20 m/s), combined slip by Pacejka's weighting
functions, limit checks on, all five forces and moments. MF 5.2 uses the shipped CityBus
PAC2002 file, MF 6.1 MFeval's example ``MagicFormula61_Parameters.tir`` from
``tests/data/tyres/mfeval/`` in the repository. ``kernel.steady`` is called from inside a
compiled loop, as the simulation loop calls it; the time is the median over batches. The
reference is the vectorised NumPy copy of the same equations
(:mod:`truckdyn.tyres.reference`) on the same 12 points, in the same run.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
from numba import njit

from truckdyn.tyres import TyreSet, kernel, load_tyre
from truckdyn.tyres.mf import N_OUT
from truckdyn.tyres.reference import mf_reference

N_TYRES = 12
BATCHES = 7
ORACLE_TYRES = Path(__file__).resolve().parents[1] / "tests" / "data" / "tyres"
MF61 = ORACLE_TYRES / "mfeval" / "MagicFormula61_Parameters.tir"


@njit(cache=False)  # not cached: a cached copy would not see edits to the kernels it calls
def _repeat(
    reps, params, kind, version, flags, index, fz, kappa, alpha, gamma, vx, pressure, mu, out
):
    total = 0.0
    for _ in range(reps):
        kernel.steady(
            params, kind, version, flags, index, fz, kappa, alpha, gamma, vx, pressure, mu, out
        )
        total += out[0, 0]
    return total


def _points(fnomin: float):
    rng = np.random.default_rng(1)
    return (
        rng.uniform(0.5, 1.5, N_TYRES) * fnomin,
        rng.uniform(-0.2, 0.2, N_TYRES),
        rng.uniform(-0.2, 0.2, N_TYRES),
        rng.uniform(-0.05, 0.05, N_TYRES),
        np.full(N_TYRES, 20.0),
    )


def _ns_per_tyre(tyre) -> tuple[float, float]:
    """(compiled, NumPy) ns per tyre."""
    ts = TyreSet([tyre] * N_TYRES, combined="pacejka")
    fz, kappa, alpha, gamma, vx = _points(tyre["FNOMIN"])
    pressure = np.full(N_TYRES, tyre["INFLPRES"])
    mu = np.ones(N_TYRES)
    out = np.empty((N_TYRES, N_OUT))
    args = (
        ts.params,
        ts.kind,
        ts.version,
        ts.flags,
        ts.index,
        fz,
        kappa,
        alpha,
        gamma,
        vx,
        pressure,
        mu,
        out,
    )
    _repeat(1, *args)
    reps = 20000
    times = []
    for _ in range(BATCHES):
        t0 = time.perf_counter()
        _repeat(reps, *args)
        times.append((time.perf_counter() - t0) / reps)
    compiled = float(np.median(times)) / N_TYRES * 1e9
    ref = []
    for _ in range(BATCHES):
        t0 = time.perf_counter()
        for _ in range(200):
            mf_reference(tyre.params, tyre.version, fz, kappa, alpha, gamma, vx, pressure)
        ref.append((time.perf_counter() - t0) / 200)
    numpy_ns = float(np.median(ref)) / N_TYRES * 1e9
    return compiled, numpy_ns


def run() -> dict[str, float]:
    mf52 = load_tyre("CityBus_Pac02Tire")
    if not MF61.is_file():
        raise FileNotFoundError(f"MF 6.1 benchmark tyre not found: {MF61}")
    mf61 = load_tyre(MF61)
    ns52, np52 = _ns_per_tyre(mf52)
    ns61, np61 = _ns_per_tyre(mf61)
    return {
        "tyre_ns_per_tyre_mf52": round(ns52, 1),
        "tyre_ns_per_tyre_mf61": round(ns61, 1),
        "tyre_speedup_vs_numpy": round(0.5 * (np52 / ns52 + np61 / ns61), 1),
    }
