"""Start-up: how long the command line takes before it does any work, on a warm cache.

``cli_run_warm_s``: wall time from launching ``truckdyn run tractor_semitrailer_4x2
double_lane_change_60kmh`` (a fresh interpreter, as the console script) to the first call of
the end of the compiled run loop's first step (:func:`truckdyn.run.loop.run_steps` loaded
from Numba's cache and called for one step), median of 3 after one warming run that fills
the cache. The child reports the wall clock then and exits; to see the call it imports
:mod:`truckdyn.run.loop` first, which ``truckdyn run`` imports anyway.
``cli_import_s``: ``import truckdyn.cli`` in a fresh interpreter (``python -X importtime``,
the cumulative time of the module), median of 3. ``cli_help_s``: wall time of ``truckdyn
--help``, median of 3.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

RUNS = 3
VEHICLE, MANOEUVRE = "tractor_semitrailer_4x2", "double_lane_change_60kmh"

_FIRST_STEP = """
import os, sys, time
import truckdyn.run.loop as loop
steps = loop.run_steps
def first_step(*args):  # run_steps(..., step0, n_steps, dt, every, rec): one step
    steps(*args[:-4], 1, *args[-3:])
    print(f"FIRST_STEP {time.time()!r}", flush=True)
    os._exit(0)
loop.run_steps = first_step
sys.argv = ["truckdyn", *sys.argv[1:]]
from truckdyn.cli import main
main()
"""


def _env() -> dict[str, str]:
    env = dict(os.environ)
    src = str(Path(__file__).resolve().parents[1] / "src")
    env["PYTHONPATH"] = os.pathsep.join(p for p in (src, env.get("PYTHONPATH")) if p)
    return env


def _run_to_first_step(out: Path) -> float:
    t0 = time.time()
    done = subprocess.run(
        [sys.executable, "-c", _FIRST_STEP, "run", VEHICLE, MANOEUVRE, "-o", str(out)],
        capture_output=True,
        text=True,
        env=_env(),
        check=False,
    )
    for line in done.stdout.splitlines():
        if line.startswith("FIRST_STEP "):
            return float(line.split()[1]) - t0
    raise RuntimeError(f"truckdyn run never reached its first step:\n{done.stderr[-2000:]}")


def _import_s() -> float:
    done = subprocess.run(
        [sys.executable, "-X", "importtime", "-c", "import truckdyn.cli"],
        capture_output=True,
        text=True,
        env=_env(),
        check=True,
    )
    last = [line for line in done.stderr.splitlines() if line.endswith("| truckdyn.cli")][-1]
    return int(last.split("|")[1]) * 1e-6


def _help_s() -> float:
    t0 = time.perf_counter()
    subprocess.run(
        [sys.executable, "-c", "import sys; sys.argv = ['truckdyn', '--help']\n"
         "from truckdyn.cli import main; main()"],
        capture_output=True,
        env=_env(),
        check=True,
    )  # fmt: skip
    return time.perf_counter() - t0


def run() -> dict[str, float]:
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "run.parquet"
        _run_to_first_step(out)  # warms Numba's cache
        warm = [_run_to_first_step(out) for _ in range(RUNS)]
    return {
        "cli_run_warm_s": round(float(np.median(warm)), 2),
        "cli_import_s": round(float(np.median([_import_s() for _ in range(RUNS)])), 3),
        "cli_help_s": round(float(np.median([_help_s() for _ in range(RUNS)])), 2),
    }


if __name__ == "__main__":
    print(run())
