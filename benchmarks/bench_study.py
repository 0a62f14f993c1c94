"""Studies on a local Dask cluster: a 40-run study of the 60 km/h double lane change of
``tractor_semitrailer_4x2`` (lumped chassis, as shipped; payload CG height 5 values × fifth
wheel lash 8 values; outputs the trailer's peak lateral acceleration and rearward
amplification), run on 1 and on 2 single-threaded worker processes, and the same 40 runs
made one by one with ``simulate`` in this process.

The clusters are started (and their kernels loaded) before the clock starts; each timed
study includes its worker warm-up, scheduling, the outputs and the run files, and the
summary table. ``study_overhead_per_run_ms`` is (1-worker study − bare runs) / 40 (the bare
runs timed after the studies: on a busy machine the two see different loads);
``study_dask_overhead_per_run_ms`` is the 1-worker study's time per run less its runs' mean
time inside the worker (the same moment). The runs' mean time inside the workers with 1 and
2 workers shows whether the two workers had a core each: equal if they had.
"""

from __future__ import annotations

import os
import tempfile
import time
from pathlib import Path

import yaml

CG = "units[trailer].payload[cargo].cg[2]"
LASH = "couplings[0].lash_deg"
CGS = [2.09, 2.24, 2.39, 2.49, 2.59]
LASHES = [0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75]


def _study(folder: Path) -> Path:
    path = folder / "dlc40.yaml"
    data = {
        "schema_version": 1,
        "name": "dlc40",
        "vehicle": "tractor_semitrailer_4x2",
        "manoeuvres": ["double_lane_change_60kmh"],
        "parameters": [{"path": CG, "values": CGS}, {"path": LASH, "values": LASHES}],
        "outputs": [
            {"name": "ay_peak", "kind": "channel", "channel": "trailer.chassis.cg.ay"},
            {"name": "ra", "kind": "rearward_amplification"},
        ],
    }
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path


def _timed_study(path: Path, folder: Path, workers: int) -> tuple[float, float]:
    """The study's wall time and its runs' mean time inside the workers [s]."""
    from distributed import Client, LocalCluster

    from truckdyn.study.engine import run_study, warm_up

    with (
        LocalCluster(
            n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None
        ) as cluster,
        Client(cluster) as client,
    ):
        client.run(warm_up, "tractor_semitrailer_4x2", None, "double_lane_change_60kmh")
        start = time.perf_counter()
        table = run_study(path, folder, client=client)
        wall = time.perf_counter() - start
    assert len(table) == 40 and (table["status"] == "success").all()
    return wall, float(table["wall_s"].mean())


def _bare() -> float:
    from truckdyn import build, load_manoeuvre, load_vehicle, simulate

    man = load_manoeuvre("double_lane_change_60kmh")
    simulate(build("tractor_semitrailer_4x2"), man)  # kernels loaded
    start = time.perf_counter()
    for cg in CGS:
        for lash in LASHES:
            vehicle = load_vehicle("tractor_semitrailer_4x2", {CG: cg, LASH: lash})
            simulate(build(vehicle), man)
    return time.perf_counter() - start


def run() -> dict[str, float]:
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        path = _study(tmp)
        one, inside_one = _timed_study(path, tmp / "one", 1)
        two, inside_two = _timed_study(path, tmp / "two", 2)
    bare = _bare()
    return {
        "study_runs_per_s_1_worker": 40 / one,
        "study_runs_per_s_2_workers": 40 / two,
        "study_speedup_2_workers": one / two,
        "study_overhead_per_run_ms": 1e3 * (one - bare) / 40,
        "study_dask_overhead_per_run_ms": 1e3 * (one / 40 - inside_one),
        "study_run_s_inside_1_worker": inside_one,
        "study_run_s_inside_2_workers": inside_two,
        "study_bare_run_s": bare / 40,
    }


if __name__ == "__main__":
    print(run())
