"""``truckdyn run VEHICLE MANOEUVRE -o RESULTS.parquet [--plot DIR [--measured CSV]] [--csv]``:
a run from the command line, with a progress bar, its results file(s) and the figures of its
manoeuvre (:mod:`truckdyn.analysis.figures`)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from truckdyn.analysis.figures import figures

__all__ = ["figures", "pbs", "run"]


def _fail(message: str, code: int = 2) -> None:
    for line in str(message).splitlines():
        typer.echo(f"error: {line}", err=True)
    raise typer.Exit(code)


def run(
    vehicle: Annotated[str, typer.Argument(help="vehicle file, or a shipped vehicle's name")],
    manoeuvre: Annotated[str, typer.Argument(help="manoeuvre file, or a shipped one's name")],
    output: Annotated[Path, typer.Option("-o", "--output", help="results file (.parquet)")],
    plot: Annotated[Path | None, typer.Option(help="folder for the figures")] = None,
    csv: Annotated[bool, typer.Option("--csv", help="also write RESULTS.csv")] = False,
    chassis: Annotated[
        str | None, typer.Option(help="switch every unit's chassis: rigid, lumped or beam")
    ] = None,
    dt: Annotated[float | None, typer.Option(help="time step [s] (default 4 ms)")] = None,
    measured: Annotated[
        Path | None,
        typer.Option(
            help="measurement CSV (as for truckdyn compare) to overlay on the --plot figures: "
            "measured solid, simulated dashed, both filtered alike"
        ),
    ] = None,
) -> None:
    """Simulate a vehicle through a manoeuvre; write the results (Parquet, CSV) and plots."""
    import math

    from rich.progress import Progress

    from truckdyn.describe.files import SolveError, SpecError
    from truckdyn.describe.manoeuvre import find_manoeuvre, load_manoeuvre
    from truckdyn.describe.vehicle import find_vehicle
    from truckdyn.io.files import OutputError, check_writable
    from truckdyn.run.simulation import prepare, simulate

    if dt is not None and not (math.isfinite(dt) and dt > 0.0):
        _fail(f"--dt: expected a positive time step in s, got {dt}")
    try:
        check_writable(output)
        if output.suffix != ".parquet":
            raise OutputError(
                f"-o: {output}: the results file is Parquet, its name ends in "
                ".parquet (--csv writes the CSV beside it)"
            )
        if csv:
            check_writable(output.with_suffix(".csv"))
        if plot is not None and plot.exists() and not plot.is_dir():
            raise OutputError(f"{plot}: --plot is a file; give a folder for the figures")
    except OutputError as err:
        _fail(err)
    try:
        vm = prepare(find_vehicle(vehicle), chassis)
        man = load_manoeuvre(find_manoeuvre(manoeuvre))
    except SpecError as err:
        _fail(err)
    measurement = None
    if measured is not None:
        if plot is None:
            _fail("--measured: give --plot DIR too (the measurement is drawn on the figures)")
        from truckdyn.analysis.compare import ComparisonError, read_measurement

        try:
            measurement = read_measurement(measured)
        except ComparisonError as err:
            _fail(err)
    try:
        with Progress(transient=True) as bar:
            task = bar.add_task(f"{man.name}", total=man.duration)
            result = simulate(vm, man, dt=dt, progress=lambda t: bar.update(task, completed=t))
    except SpecError as err:  # the manoeuvre asks what the vehicle cannot do
        _fail(err)
    except SolveError as err:  # no static equilibrium to start from
        _fail(err, 1)
    result.write_parquet(output)
    typer.echo(f"{result.info.status}: {result.info.message}")
    typer.echo(f"wrote {output} ({len(result.channels)} channels, {result['time'].size} samples)")
    if csv:
        typer.echo(f"wrote {result.write_csv(output.with_suffix('.csv'))}")
    if plot is not None:
        from truckdyn.analysis.compare import ComparisonError

        try:
            paths = figures(result, plot, measurement, manoeuvre=man.name)
        except ComparisonError as err:
            _fail(err)
        for path in paths:
            typer.echo(f"wrote {path}")
    if not result.info.success:
        raise typer.Exit(1)


def pbs(
    vehicle: Annotated[str, typer.Argument(help="vehicle file, or a shipped vehicle's name")],
    json_out: Annotated[Path | None, typer.Option("--json", help="write the report here")] = None,
) -> None:
    """Performance-Based Standards report: SRT, RA, HSTO, LSSP, YDC with their levels."""
    from truckdyn.analysis.pbs import pbs_report
    from truckdyn.describe.files import SpecError
    from truckdyn.describe.vehicle import find_vehicle
    from truckdyn.io.files import write_json
    from truckdyn.run.simulation import prepare

    try:
        vm = prepare(find_vehicle(vehicle))
    except SpecError as err:
        _fail(err)
    report = pbs_report(vm)
    for name, m in report.items():
        value = "—" if m["value"] is None else f"{m['value']:.3f} {m['unit']}"
        verdict = (
            (f"level {m['level']}" if m["level"] is not None else "no level")
            if "level" in m
            else ("pass" if m["pass"] else "fail")
        )
        typer.echo(f"  {name.upper():5s} {value:>12s}  {verdict:9s} {m.get('limit', '')}")
    if json_out is not None:
        write_json(json_out, report)
        typer.echo(f"wrote {json_out}")
