"""Beam chassis: the compiled re-solve against N, and against PyNite at N = 1000.

The case: a 13.6 m chassis of N equal segments, each with its own stiffness and mass, its
segment masses under gravity, three point loads off the nodes and four elastic supports
(kingpin and a tridem). The
re-solve is :meth:`BeamLoadCase.solve`, what a time simulation repeats each step; its time
is the median over batches of many calls. PyNite (``tests/chassis/pynite_chassis.py``,
the oracle test's model of the same structure) runs ``analyze()`` twice, because it takes
about a second at 1000 members; the speed-up is a ratio of times measured in this run.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
from numba import njit

from truckdyn.chassis.beam import BeamChassis, BeamLoadCase
from truckdyn.chassis.kernel import solve_supports
from truckdyn.chassis.values import PointLoad, Support

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "chassis"))
from pynite_chassis import build_pynite_chassis

LENGTH = 13.6  # m
GRAVITY = 9.81  # m/s²
SUPPORTS = (
    Support.of(1.23, kz=8.0e6, ky=5.0e6, k_roll=2.0e6),  # kingpin
    Support.of(9.61, kz=3.0e6, ky=1.2e7, k_roll=8.0e5),  # tridem
    Support.of(10.91, kz=3.3e6, ky=1.1e7, k_roll=9.0e5),
    Support.of(12.21, kz=2.7e6, ky=1.3e7, k_roll=7.0e5),
)
LOADS = (
    PointLoad(3.333, fz=-42000.0, fy=5000.0, mx=3000.0),
    PointLoad(7.777, fz=-60000.0, fy=-3000.0, my=4000.0),
    PointLoad(12.6, fz=-35000.0, mz=2500.0),
)
BATCHES = 7
BATCH_SECONDS = 0.15


def chassis_of(n: int) -> BeamChassis:
    """N equal segments, each with its own EI, GJ and mass (a taper with a ripple), so
    that no run of segments is uniform: every segment costs its share of every pass."""
    lengths = np.full(n, LENGTH / n)
    x = (np.arange(n) + 0.5) / n
    shape = 1.0 + 0.3 * x + 0.1 * np.sin(7.0 * np.pi * x)
    return BeamChassis(
        lengths,
        2.0e7 * shape,
        6.0e7 * shape,
        2.0e5 * shape,
        SUPPORTS,
        mass=450.0 * lengths * (2.0 - shape),
    )


def median_call_us(call, batch_seconds: float = BATCH_SECONDS) -> float:
    """Median over batches of the mean time (µs) of one call; batches sized to the call."""
    call()
    reps = 1
    while True:
        t0 = time.perf_counter()
        for _ in range(reps):
            call()
        elapsed = time.perf_counter() - t0
        if elapsed > 0.02:
            break
        reps *= 4
    reps = max(1, int(reps * batch_seconds / elapsed))
    times = []
    for _ in range(BATCHES):
        t0 = time.perf_counter()
        for _ in range(reps):
            call()
        times.append((time.perf_counter() - t0) / reps)
    return float(np.median(times)) * 1e6


@njit(cache=False)  # not cached: a cached copy would not see edits to the kernel it calls
def _solve_repeatedly(times: int, args) -> None:
    for _ in range(times):
        solve_supports(*args)


def compiled_call_us(case: BeamLoadCase) -> float:
    """µs per re-solve called from a compiled loop, as the simulation loop will call it
    (no Python call or argument checking per solve): median of batches."""
    args = case.kernel_args
    _solve_repeatedly(1, args)
    times = []
    reps = max(10, int(2e5 / case.chassis.lengths.size))
    for _ in range(BATCHES):
        t0 = time.perf_counter()
        _solve_repeatedly(reps, args)
        times.append((time.perf_counter() - t0) / reps)
    return float(np.median(times)) * 1e6


def pynite_analyze_s(case: BeamLoadCase) -> float:
    """Seconds of PyNite's ``analyze()`` of the same structure and loads (the faster of two
    runs), after checking that its answer is ours."""
    frame = build_pynite_chassis(case.chassis, LOADS, gravity=GRAVITY)
    seconds = []
    for _ in range(2):
        t0 = time.perf_counter()
        frame.analyze()
        seconds.append(time.perf_counter() - t0)
    case.solve()
    ours = case.deformation(frame.stations).vertical_deflection
    theirs = frame.deflections()["vertical_deflection"]
    error = np.max(np.abs(ours - theirs)) / np.max(np.abs(theirs))
    if error > 1e-6:
        raise RuntimeError(f"PyNite and truckdyn disagree ({error:.1e}): not the same case")
    return min(seconds)


def run() -> dict[str, float]:
    figures: dict[str, float] = {}
    cases: dict[int, BeamLoadCase] = {}
    for n in (10, 100, 1000, 10000):
        case = chassis_of(n).load_case(LOADS, gravity=GRAVITY)
        cases[n] = case
        figures[f"beam_solve_us_n{n}"] = median_call_us(case.solve)
        figures[f"beam_solve_compiled_us_n{n}"] = compiled_call_us(case)
    case = cases[1000]
    nodes = case.chassis.x_nodes

    def solve_and_evaluate() -> None:
        case.solve()
        case.deformation(nodes)

    figures["beam_full_output_us_n1000"] = median_call_us(solve_and_evaluate)
    figures["beam_speedup_vs_pynite_n1000"] = (
        pynite_analyze_s(case) * 1e6 / figures["beam_solve_us_n1000"]
    )
    figures["beam_solve_linearity_n10000_over_n1000"] = (
        figures["beam_solve_compiled_us_n10000"] / figures["beam_solve_compiled_us_n1000"]
    )
    return figures
