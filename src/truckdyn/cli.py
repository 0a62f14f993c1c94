"""The ``truckdyn`` command: a thin shell over the Python API.

Bad input prints one line naming the file, the key and what is wrong, and exits with 2;
a solve that fails prints why and exits with 1.
"""

from __future__ import annotations

import math
from importlib import resources
from pathlib import Path
from typing import Annotated

import numpy as np
import typer

from truckdyn.analysis.cli import channels, compare, validate
from truckdyn.assemble.cli import schema, vehicle_app
from truckdyn.io.files import write_atomic, write_json
from truckdyn.run.cli import pbs, run
from truckdyn.steady.cli import srt, steady, steady_compare
from truckdyn.study.cli import study, study_plot
from truckdyn.tyres.cli import tyre_app
from truckdyn.view.cli import view

app = typer.Typer(
    help=(
        "truckdyn: simulator of heavy commercial vehicles.\n\n"
        "Start with `truckdyn demo`, which solves the flatbed semi-trailer chassis in a turn and "
        "runs the reference tractor semi-trailer through the 60 km/h double lane change, "
        "writing the results and their figures. `truckdyn run --help` runs any vehicle through "
        "any manoeuvre. Units are SI, axes ISO 8855 (x forward, y left, z up)."
    ),
    no_args_is_help=True,
    add_completion=False,
)
chassis_app = typer.Typer(
    help=(
        "Deformable chassis (beam model): solve a chassis case file, identify EI and GJ from "
        "field tests. Stations x run from the chassis front end (0) rearward."
    ),
    no_args_is_help=True,
)


@app.callback()
def _allow(
    ctx: typer.Context,
    allow: Annotated[
        list[str] | None,
        typer.Option(
            "--allow",
            metavar="CHECK",
            help="turn a named plausibility check off (repeatable; docs/file-formats.md, "
            "Plausibility, lists the names)",
        ),
    ] = None,
) -> None:
    """Turns the ``--allow`` checks off for the command, with a warning for each."""
    if not allow:
        return
    from truckdyn.describe.plausible import allowing

    try:
        context = allowing(allow)
        context.__enter__()
    except ValueError as err:
        _fail(str(err), 2)
    ctx.call_on_close(lambda: context.__exit__(None, None, None))
    for name in allow:
        typer.echo(
            f"warning: plausibility check {name!r} is off (--allow): values it refuses are "
            "accepted, and may fail deep inside the solvers",
            err=True,
        )


app.add_typer(chassis_app, name="chassis")
app.add_typer(vehicle_app, name="vehicle")
app.add_typer(tyre_app, name="tyre")
app.command("schema")(schema)
app.command("run")(run)
app.command("pbs")(pbs)
app.command("channels")(channels)
app.command("compare")(compare)
app.command("steady")(steady)
app.command("srt")(srt)
app.command("steady-compare")(steady_compare)
app.command("validate")(validate)
app.command("view")(view)
app.command("study")(study)
app.command("study-plot")(study_plot)


def _fail(message: str, code: int) -> None:
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(code)


def _parse_stations(text: str | None) -> list[float] | None:
    if text is None:
        return None
    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        _fail(f"--stations: expected numbers separated by commas, got {text!r}", 2)
    if not values or not all(math.isfinite(v) for v in values):
        _fail(f"--stations: expected finite numbers separated by commas, got {text!r}", 2)
    return values


def _summary(name: str, description: str, d) -> str:
    lines = [
        f"chassis case: {name}",
        *([description] if description else []),
        "support reactions (force and moment on the chassis):",
    ]
    lines.append(f"  {'x [m]':>8} {'fz [kN]':>10} {'fy [kN]':>10} {'mx [kN m]':>10}")
    for r in d.support_reactions:
        lines.append(f"  {r.x:8.3f} {r.fz / 1e3:10.3f} {r.fy / 1e3:10.3f} {r.mx / 1e3:10.3f}")
    i = int(np.argmax(np.abs(d.vertical_deflection)))
    j = int(np.argmax(np.abs(d.twist)))
    lines.append(
        f"largest vertical deflection: {d.vertical_deflection[i] * 1e3:.3f} mm at x = "
        f"{d.stations[i]:.3f} m"
    )
    lines.append(
        f"largest twist: {np.degrees(d.twist[j]):.4f} deg at x = {d.stations[j]:.3f} m; "
        f"front-to-rear twist {np.degrees(d.twist[-1] - d.twist[0]):.4f} deg"
    )
    lines.append(
        f"residuals: force {d.residuals['force']:.3g} N, moment {d.residuals['moment']:.3g} N m"
    )
    return "\n".join(lines)


def _solve_case(case: Path, stations: list[float] | None):
    from truckdyn.chassis.beam import check_carried
    from truckdyn.chassis.case import load_case
    from truckdyn.chassis.values import BeamInputError, BeamSolveError
    from truckdyn.describe.files import SpecError

    try:
        chassis, loads, options = load_case(case)
        d = chassis.solve(loads, stations=stations, **options)
        check_carried(chassis, d)
        return d
    except SpecError as err:
        _fail(str(err), 2)
    except BeamInputError as err:
        _fail(f"{case}: {err}", 2)
    except BeamSolveError as err:
        _fail(f"{case}: {err}", 1)


def _write_outputs(d, name: str, json_out: Path | None, plot_out: Path | None) -> None:
    if json_out is not None:
        typer.echo(f"wrote {write_json(json_out, d.to_dict())}")
    if plot_out is not None:
        from truckdyn.chassis.plots import plot_chassis_deformation

        plot_chassis_deformation(d, plot_out, title=name)
        typer.echo(f"wrote {plot_out}")


@chassis_app.command("solve")
def chassis_solve(
    case: Annotated[Path, typer.Argument(help="chassis case file (YAML, schema_version 1)")],
    stations: Annotated[
        str | None,
        typer.Option(
            help="comma-separated stations x (m from the front end) to report (default: every node)"
        ),
    ] = None,
    json_out: Annotated[
        Path | None, typer.Option("--json", help="write the results as JSON here")
    ] = None,
    plot: Annotated[
        Path | None, typer.Option(help="write a plot of deflection, moment and twist (PNG)")
    ] = None,
) -> None:
    """Solve a chassis case: deflections, twist, moments and support reactions."""
    from truckdyn.describe.chassis_case import read_case
    from truckdyn.io.files import OutputError, check_writable

    try:
        for out in (json_out, plot):
            if out is not None:
                check_writable(out)
    except OutputError as err:
        _fail(str(err), 2)
    d = _solve_case(case, _parse_stations(stations))
    spec = read_case(case)
    typer.echo(_summary(spec.name or case.name, spec.description, d))
    _write_outputs(d, spec.name or case.stem, json_out, plot)


@chassis_app.command("identify")
def chassis_identify(
    test: Annotated[Path, typer.Argument(help="field-test file (YAML): bending or torsion")],
    json_out: Annotated[
        Path | None, typer.Option("--json", help="write the identified values as JSON here")
    ] = None,
) -> None:
    """Identify EI (bending test) or GJ (torsion test) from a field test."""
    from truckdyn.chassis.field_tests import describe, identify_file
    from truckdyn.describe.files import SpecError

    try:
        result = identify_file(test)
    except (SpecError, ValueError) as err:
        _fail(str(err), 2)
    typer.echo(describe(result))
    if json_out is not None:
        typer.echo(f"wrote {write_json(json_out, result)}")


def shipped_chassis(name: str) -> Path:
    """Path of a chassis case shipped with truckdyn (``data/chassis/NAME.yaml``)."""
    return Path(str(resources.files("truckdyn") / "data" / "chassis" / f"{name}.yaml"))


@app.command()
def demo(
    out: Annotated[Path, typer.Option(help="folder for the results")] = Path("results/demo"),
) -> None:
    """Run the flagship cases: the flatbed semi-trailer chassis in a 0.2 g turn, then the
    60 km/h double lane change of tractor_semitrailer_4x2 with beam chassis, with its
    figures and its animated 3-D view (HTML)."""
    _flatbed_case(out)
    from truckdyn.describe.manoeuvre import find_manoeuvre
    from truckdyn.describe.vehicle import shipped_vehicle
    from truckdyn.run.cli import figures
    from truckdyn.run.simulation import prepare, simulate

    vm = prepare(shipped_vehicle("tractor_semitrailer_4x2"), "beam")
    result = simulate(vm, find_manoeuvre("double_lane_change_60kmh"))
    path = result.write_parquet(out / "double_lane_change_60kmh.parquet")
    typer.echo(
        f"double lane change, 60 km/h, beam chassis: {result.info.message}; "
        f"beam re-solves {result.info.solver['beam_resolves']} of "
        f"{result.info.solver['beam_steps']} steps"
    )
    for name in (
        "tractor.chassis.cg.ay",
        "trailer.chassis.cg.ay",
        "tractor.chassis.cg.yaw_rate",
        "tractor.cabin.roll_rate",
        "trailer.frame.twist",
    ):
        x = result[name]
        typer.echo(f"  {name:32s} peak {x[np.argmax(np.abs(x))]: .3f} {result.unit(name)}")
    typer.echo(f"wrote {path}")
    for fig in figures(result, out / "double_lane_change_60kmh"):
        typer.echo(f"wrote {fig}")
    from truckdyn.view import write_view

    page = write_view(result, out / "double_lane_change_60kmh.html")
    typer.echo(f"wrote {page} (the animated 3-D view: open it in a browser)")


def _flatbed_case(out: Path) -> None:
    from truckdyn.describe.chassis_case import read_case

    case = shipped_chassis("flatbed")
    d = _solve_case(case, None)
    spec = read_case(case)
    typer.echo(_summary(f"{spec.name or 'flatbed'} (shipped)", spec.description, d))
    _write_outputs(
        d,
        "flatbed semi-trailer chassis, 0.2 g left turn",
        out / "flatbed.json",
        out / "flatbed.png",
    )
    text = case.read_text(encoding="utf-8")
    copy = write_atomic(out / "flatbed_case.yaml", lambda tmp: tmp.write_text(text))
    typer.echo(
        f"wrote {copy} (the case itself: edit it, then run "
        f"`truckdyn chassis solve {copy} --plot my.png`)"
    )


def _terminate(signum, frame) -> None:
    raise SystemExit(128 + signum)  # unwinds, so no temporary file is left behind


def main() -> None:
    """The ``truckdyn`` command: bad output paths print one line and exit with 2; a solve
    that fails for a physical reason (:class:`~truckdyn.describe.files.SolveError`) prints
    it and exits with 1; an unexpected failure prints one line with where its traceback was
    logged, and exits with 1 (never a raw traceback)."""
    import signal
    import tempfile
    import time
    import traceback

    from truckdyn.describe.files import SolveError
    from truckdyn.io.files import OutputError

    signal.signal(signal.SIGTERM, _terminate)
    try:
        app()
    except OutputError as err:
        typer.echo(f"error: {err}", err=True)
        raise SystemExit(2) from None
    except SolveError as err:
        for line in str(err).splitlines():
            typer.echo(f"error: {line}", err=True)
        raise SystemExit(1) from None
    except Exception as err:
        log = Path(tempfile.gettempdir()) / f"truckdyn-error-{time.strftime('%Y%m%d-%H%M%S')}.log"
        log.write_text(traceback.format_exc(), encoding="utf-8")
        typer.echo(f"error: unexpected failure: {type(err).__name__}: {err}", err=True)
        typer.echo(f"please report it, with the traceback in {log}", err=True)
        raise SystemExit(1) from None


if __name__ == "__main__":
    main()
