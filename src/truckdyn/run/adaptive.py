"""A tight-tolerance adaptive run: the reference that the fixed step's accuracy is measured
against (``benchmarks/bench_run.py``).

Each output period H is stepped twice from the same state, in n and in 2n leapfrog steps. The
loop is second order, so the finer result's error is about a third of their difference
(Richardson); weighted as Δ / 3 / (atol + rtol·|x|) over q and v, its root mean square (as
in Hairer's codes) must stay below 1, or the period is stepped again with n doubled; below
1/16 the next period starts with n halved. The finer result goes on. The driver, the tyres'
relaxation, the levelling and the drive-line take their step length as it comes; the brakes'
dead time is counted in steps of the run's base step, so a run that brakes is refused (the
lane changes do not brake). Measured on the 60 km/h lane change (lumped): against a fixed
0.1 ms run the peaks differ by 0.011 % at 1e-7 and 0.010 % at 1e-8, the fixed run's own error.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from truckdyn.assemble import VehicleModel
from truckdyn.describe.manoeuvre import Manoeuvre, load_manoeuvre
from truckdyn.io.result import Result

from . import loop
from .inputs import BRAKE
from .simulation import DEFAULT_OUTPUT_HZ, controller_rate, start_run

MAX_SPLIT = 1024
"""The finest step is the output period / MAX_SPLIT."""


def adaptive_run(vm: VehicleModel, manoeuvre: str | Path | Manoeuvre, *, rtol: float = 1e-7,
                 atol: float = 1e-7, output_rate_hz: float | None = None) -> Result:  # fmt: skip
    """The manoeuvre on ``vm`` with the step adapted to the tolerances (see the module
    docstring); ``info.solver`` has the method, the tolerances, the smallest and largest
    steps used and the number of periods stepped again."""
    if not (rtol > 0.0 and atol > 0.0):
        raise ValueError(f"adaptive_run: rtol and atol must be positive, got {rtol!r} and {atol!r}")
    man = manoeuvre if isinstance(manoeuvre, Manoeuvre) else load_manoeuvre(manoeuvre)
    controller_rate(man, None)  # no controller here: a rate for one is an error
    rate = output_rate_hz or man.output_rate_hz or DEFAULT_OUTPUT_HZ
    run = start_run(vm, man, 1.0 / rate, rate)  # one step per output period
    period, kept = run.dt, run.state()
    saved = [a.copy() for a in kept]
    n, used, redone = 4, set(), 0
    split = 2 * n
    status, lifted, k = loop.RUNNING, -1, 0
    while k < run.n_steps:
        for a, b in zip(saved, kept, strict=True):
            np.copyto(a, b)
        run.advance(k * n, n, period / n, n)
        coarse = np.concatenate([run.q, run.v])
        for a, b in zip(kept, saved, strict=True):
            np.copyto(a, b)
        status, _, lifted = run.advance(k * 2 * n, 2 * n, period / (2 * n), 2 * n)
        if status != loop.RUNNING:  # the period's sample is kept, unless a stop came first
            k += status != loop.STOPPED
            break
        if run.cmd[BRAKE] > 0.0:
            raise ValueError(
                f"adaptive_run: {man.name} brakes at {k * period:.3f} s; the "
                "brakes' dead time counts base steps, not time"
            )
        fine = np.concatenate([run.q, run.v])
        error = float(np.sqrt(np.mean(((fine - coarse) / 3.0 / (atol + rtol * np.abs(fine))) ** 2)))
        if error > 1.0 and 2 * n < MAX_SPLIT:
            for a, b in zip(kept, saved, strict=True):
                np.copyto(a, b)
            n, redone = 2 * n, redone + 1
            continue
        split = 2 * n
        used.add(split)
        k += 1
        if error < 1.0 / 16.0 and n > 1:
            n //= 2
    if status == loop.RUNNING:  # the last sample, at the last step length (v is stored
        #                              half a step back, and the sample extrapolates it)
        status, _, lifted = run.advance(k * split, 1, period / split, split)
        k += 1
    return run.finish(
        status,
        k,
        lifted,
        {
            "method": "leapfrog, step doubling",
            "rtol": rtol,
            "atol": atol,
            "dt": period / max(used, default=1),
            "dt_max": period / min(used, default=1),
            "periods_redone": redone,
        },
    )
