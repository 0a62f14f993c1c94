"""Running a study on Dask (``dask.distributed``): a local cluster of worker processes by
default, or the scheduler at an address (dask-jobqueue, Kubernetes: any cluster whose
workers see the study folder).

Each run is one task, :func:`truckdyn.study.runs.execute`, which workers import (nothing
compiled is pickled); a worker plugin loads the compiled kernels once per worker process
before its first run (from Numba's cache on disk, compiled there if it is cold). The
runs whose files are in the study folder are skipped, so a rerun or ``resume`` makes only the
missing ones. A worker that dies (killed, out of memory) costs the runs it held, which the
scheduler gives to another; a run that kills ``distributed.scheduler.allowed-failures`` + 1
workers ends as a ``lost`` row. The summary table ``summary.parquet`` is rebuilt from the
run files at the end, so a driver that dies loses nothing the workers wrote.
"""

from __future__ import annotations

import asyncio
import json
import logging
import math
import os
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from truckdyn.describe.manoeuvre import load_manoeuvre
from truckdyn.describe.study import Study, load_study
from truckdyn.io.files import OutputError, write_atomic, write_json
from truckdyn.run.simulation import prepare, simulate
from truckdyn.study.runs import (
    FIXED,
    RUNS,
    RunSpec,
    done_ids,
    execute,
    read_run,
    run_specs,
    write_run,
)

if TYPE_CHECKING:
    import pandas as pd

SUMMARY = "summary.parquet"
RECORD = "study.json"  # the study's name, file and run ids, for resume and study-plot


@dataclass(frozen=True)
class Progress:
    """Where a study stands: runs ``done`` (with a row, whatever its status), of which
    ``failed`` (not ``success``), ``left`` to run, and the estimated seconds left (NaN before
    the first run of this session ends)."""

    done: int
    failed: int
    left: int
    eta_s: float


def warm_up(vehicle: str, chassis: str | None, manoeuvre: str | None) -> None:
    """Load the compiled kernels a run uses in this process: the vehicle assembled and two
    steps of the manoeuvre (or of the shipped lane change) simulated."""
    vm = prepare(vehicle, chassis)
    man = load_manoeuvre(manoeuvre or "double_lane_change_60kmh")
    simulate(vm, man.model_copy(update={"duration": 0.01}))


def _plugin(vehicle: str, chassis: str | None, manoeuvre: str | None):
    from distributed.diagnostics.plugin import WorkerPlugin

    class WarmUp(WorkerPlugin):
        """Compile (or load from the on-disk cache) truckdyn's kernels once per worker, in a
        thread so that the worker keeps answering the scheduler meanwhile."""

        name = "truckdyn-warm-up"

        async def setup(self, worker) -> None:
            await asyncio.to_thread(warm_up, vehicle, chassis, manoeuvre)

    return WarmUp()


def _record(folder: Path, study: Study, specs: list[RunSpec], resume: bool) -> None:
    """Write the study's record in ``folder``; an error if the folder holds another study's
    runs (``resume`` continues from it whatever changed) or there is nothing to resume."""
    path = folder / RECORD
    ids = [s.run_id for s in specs]
    if path.is_file():
        old = json.loads(path.read_text(encoding="utf-8"))
        if old.get("run_ids") != ids and not resume:
            raise OutputError(
                f"{folder}: holds the runs of another study ({old.get('name')}, "
                f"{len(old.get('run_ids', []))} runs) or of an earlier version of this one: "
                "give another folder, or --resume to keep its runs that are still wanted"
            )
    elif resume:
        raise OutputError(f"{folder}: no study to resume here (no {RECORD})")
    write_json(
        path,
        {
            "name": study.name,
            "source": study.source,
            "parameters": [p.column for p in study.parameters],
            "manoeuvres": [Path(m).stem for m in study.manoeuvres],
            "outputs": [o.name for o in study.outputs],
            "grid": study.sampling.kind == "grid",
            "run_ids": ids,
        },
    )


def _client(scheduler: str | None, workers: int | None):
    """A client of the scheduler at ``scheduler``, else of a new local cluster of ``workers``
    single-threaded worker processes (default: one per core)."""
    from distributed import Client, LocalCluster

    if scheduler is not None:
        return Client(scheduler), None
    cluster = LocalCluster(
        n_workers=workers or os.cpu_count() or 1,
        threads_per_worker=1,
        processes=True,
        dashboard_address=None,
        silence_logs=logging.ERROR,  # not the workers' shutdown notes
    )
    return Client(cluster), cluster


def run_study(
    study: str | Path | Study,
    folder: str | Path,
    *,
    scheduler: str | None = None,
    workers: int | None = None,
    resume: bool = False,
    client=None,
    progress: Callable[[Progress], None] | None = None,
) -> pd.DataFrame:
    """Run a study (a file, a shipped study's name or a loaded :class:`Study`) into
    ``folder`` and return its summary table (one row per run, also written to
    ``folder/summary.parquet``). The runs go to ``client`` (a ``distributed.Client``) if
    given, else to the scheduler at ``scheduler``, else to a local cluster of ``workers``
    processes. Runs already in ``folder`` are skipped; ``resume`` continues in a folder
    whose study has changed. ``progress`` is called after each run."""
    study = study if isinstance(study, Study) else load_study(study)
    folder = Path(folder)
    if folder.exists() and not folder.is_dir():
        raise OutputError(f"{folder}: is a file; give a folder for the study")
    specs = run_specs(study)
    folder.mkdir(parents=True, exist_ok=True)
    _record(folder, study, specs, resume)
    have = done_ids(folder) & {s.run_id for s in specs}
    todo = [s for s in specs if s.run_id not in have]
    if todo:
        own = client is None
        if own:
            client, cluster = _client(scheduler, workers)
        try:
            first = todo[0]
            client.register_plugin(_plugin(first.vehicle, first.chassis, first.manoeuvre))
            _submit(client, todo, folder, have, progress)
        finally:
            if own:
                client.close()
                if cluster is not None:
                    cluster.close()
    return write_summary(folder, specs)


def _submit(client, todo: list[RunSpec], folder: Path, have: set[str], progress) -> None:
    """Run ``todo`` on ``client``'s cluster, calling ``progress`` after each; the runs
    ``have`` are already in ``folder``."""
    from distributed import as_completed

    futures = {
        client.submit(execute, s, str(folder), key=f"truckdyn-run-{s.run_id}", pure=False): s
        for s in todo
    }
    done = len(have)
    failed = sum(read_run(folder / RUNS / f"{i}.json")["status"] != "success" for i in have)
    start, finished = time.perf_counter(), 0
    try:
        for future in as_completed(futures):
            spec = futures[future]
            if future.status == "finished":
                row = future.result()
            elif future.status == "error":  # the task's workers died: KilledWorker
                row = _lost(spec, future.exception(), folder)
            else:
                raise RuntimeError(f"run {spec.run_id}: {future.status} by the scheduler")
            finished += 1
            failed += row["status"] != "success"
            left = len(todo) - finished
            if progress is not None:
                rate = (time.perf_counter() - start) / finished
                progress(Progress(done + finished, failed, left, rate * left))
    except BaseException:
        client.cancel(list(futures))
        raise


def _lost(spec: RunSpec, error: BaseException, folder: Path) -> dict:
    """The row of a run whose task never finished (its workers died with it)."""
    row = {
        "run_id": spec.run_id,
        "status": "lost",
        "message": f"the run killed the workers that took it (out of memory?): {error}",
        "wall_s": math.nan,
        **spec.parameters,
        **{o.name: math.nan for o in spec.outputs},
    }
    write_run(folder, row, {})
    return row


def summary(folder: str | Path, specs: list[RunSpec]) -> pd.DataFrame:
    """The table of ``specs``' run files in ``folder``, in their order: the runs not there
    are missing from it."""
    import pandas as pd

    folder = Path(folder)
    rows = []
    for s in specs:
        path = folder / RUNS / f"{s.run_id}.json"
        if path.is_file():
            rows.append(read_run(path))
    columns = list(FIXED) + list(specs[0].parameters) + [o.name for o in specs[0].outputs]
    return pd.DataFrame(rows, columns=columns)


def write_summary(folder: Path, specs: list[RunSpec]) -> pd.DataFrame:
    """Rebuild ``folder/summary.parquet`` from the run files; the table."""
    table = summary(folder, specs)
    write_atomic(folder / SUMMARY, lambda tmp: table.to_parquet(tmp, index=False))
    return table


def rebuild_summary(study: str | Path | Study, folder: str | Path) -> pd.DataFrame:
    """The summary of a study's runs in ``folder``, rebuilt from the run files (after a
    driver died, say)."""
    study = study if isinstance(study, Study) else load_study(study)
    return write_summary(Path(folder), run_specs(study))
