"""A study's runs: each one's resolved inputs, its id (their hash), and :func:`execute`,
which makes the run and writes its file atomically under the study folder.

A run file ``runs/RUN_ID.json`` holds the run's summary row (``run_id``, ``status``,
``message``, ``wall_s``, each parameter under its column, each output under its name; NaN
written as null) and which process made it. ``status`` is the simulation's (``success``,
``diverged``, ``rollover``), ``invalid`` when the varied values make a file the schema
refuses, ``failed`` when the run raised, ``lost`` when it killed the workers that took it.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import socket
import time
import traceback
from dataclasses import dataclass
from pathlib import Path

from truckdyn.describe.files import SpecError
from truckdyn.describe.manoeuvre import load_manoeuvre
from truckdyn.describe.study import Study
from truckdyn.describe.vehicle import load_vehicle
from truckdyn.io.files import write_json
from truckdyn.run.simulation import prepare, simulate
from truckdyn.study.outputs import from_models, from_run, is_run_output
from truckdyn.study.sampling import points

RUNS = "runs"  # the folder of the run files, under the study folder
RESULTS = "results"  # each run's full results (keep_results), RUN_ID.parquet
FIXED = ("run_id", "status", "message", "wall_s")


@dataclass(frozen=True)
class RunSpec:
    """Everything a worker needs for one run (plain, picklable values)."""

    run_id: str
    vehicle: str
    chassis: str | None
    manoeuvre: str | None
    vehicle_edits: dict
    manoeuvre_edits: dict
    parameters: dict  # {column: value}, the manoeuvre's name under "manoeuvre"
    outputs: tuple  # the study's output models
    dt: float | None
    keep_results: bool


def _digest(data: object) -> str:
    return hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()


def _file_hashes(study: Study) -> dict[str, str]:
    """SHA-256 of the base vehicle (includes resolved, tyre files' contents) and of each
    manoeuvre as validated: what a run's id depends on besides its own values."""
    c = load_vehicle(study.vehicle)
    tyres = sorted({str(a.tyre.path) for u in c.units for a in u.axles})
    out = {"vehicle": _digest([c.model_dump_json()] + [_bytes_hash(t) for t in tyres])}
    for m in study.manoeuvres:
        out[m] = _digest(load_manoeuvre(m).model_dump_json())
    return out


def _bytes_hash(path: str) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def run_specs(study: Study) -> list[RunSpec]:
    """The study's runs, in order: every manoeuvre (or none) at every point."""
    hashes = _file_hashes(study)
    by_column = {p.column: p for p in study.parameters}
    outputs = tuple(study.outputs)
    common = {
        "vehicle": hashes["vehicle"],
        "chassis": study.chassis,
        "dt": study.dt,
        "outputs": [o.model_dump() for o in outputs],
        "keep_results": study.keep_results,
    }
    specs = []
    for manoeuvre in study.manoeuvres or [None]:
        for point in points(study):
            edits = {"vehicle": {}, "manoeuvre": {}}
            for column, value in point.items():
                edits[by_column[column].file][by_column[column].path] = value
            named = {} if manoeuvre is None else {"manoeuvre": Path(manoeuvre).stem}
            parameters = named | point
            key = common | {
                "manoeuvre": hashes.get(manoeuvre),
                "edits": edits,
            }
            specs.append(
                RunSpec(
                    _digest(key)[:20],
                    study.vehicle,
                    study.chassis,
                    manoeuvre,
                    edits["vehicle"],
                    edits["manoeuvre"],
                    parameters,
                    outputs,
                    study.dt,
                    study.keep_results,
                )
            )
    return specs


def execute(spec: RunSpec, folder: str) -> dict:
    """Make one run and write its file ``folder/runs/RUN_ID.json`` (atomically); the row.
    A run that diverges, rolls over or is refused is a row with its status, never an
    exception: only a dying process loses it."""
    start = time.perf_counter()
    status, message, values = "success", "", {}
    try:
        status, message, values = _outputs(spec, Path(folder))
    except SpecError as err:
        status, message = "invalid", str(err)
    except Exception as err:
        status = "failed"
        message = f"{type(err).__name__}: {err} ({_where(err)})"
    row = {
        "run_id": spec.run_id,
        "status": status,
        "message": message,
        "wall_s": time.perf_counter() - start,
        **spec.parameters,
        **{o.name: values.get(o.name, math.nan) for o in spec.outputs},
    }
    write_run(Path(folder), row, {"pid": os.getpid(), "host": socket.gethostname()})
    return row


def _where(err: Exception) -> str:
    frame = traceback.extract_tb(err.__traceback__)[-1]
    return f"{Path(frame.filename).name}:{frame.lineno}"


def _outputs(spec: RunSpec, folder: Path) -> tuple[str, str, dict]:
    c = load_vehicle(spec.vehicle, spec.vehicle_edits)
    vm = prepare(c, spec.chassis)
    status, messages, values = "success", [], {}
    if spec.manoeuvre is not None:
        man = load_manoeuvre(spec.manoeuvre, spec.manoeuvre_edits)
        result = simulate(vm, man, dt=spec.dt)
        status = result.info.status
        messages.append(result.info.message)
        if spec.keep_results:
            result.write_parquet(folder / RESULTS / f"{spec.run_id}.parquet")
    for o in spec.outputs:
        if is_run_output(o) and status == "diverged":
            continue  # the samples before the blow-up are no measure of the vehicle
        try:
            values[o.name] = (
                from_run(o, result, vm.combination) if is_run_output(o) else from_models(o, c, vm)
            )
        except (ValueError, KeyError, RuntimeError) as err:
            messages.append(f"{o.name}: {err}")
    return status, "; ".join(m for m in messages if m), values


def write_run(folder: Path, row: dict, worker: dict) -> Path:
    """The run file of ``row`` (NaN as null), written atomically."""
    plain = {k: None if isinstance(v, float) and math.isnan(v) else v for k, v in row.items()}
    return write_json(folder / RUNS / f"{row['run_id']}.json", {"row": plain, "worker": worker})


def read_run(path: Path) -> dict:
    """A run file's row (null back to NaN)."""
    data = json.loads(path.read_text(encoding="utf-8"))
    return {k: math.nan if v is None else v for k, v in data["row"].items()}


def done_ids(folder: Path) -> set[str]:
    """The ids of the runs whose files are in ``folder``."""
    return {p.stem for p in (folder / RUNS).glob("*.json")}
