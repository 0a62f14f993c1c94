"""``truckdyn fmu VEHICLE -o NAME.fmu [--inputs ...] [--outputs ...] [--road ROAD]``: the
vehicle as an FMI 2.0 co-simulation FMU (pythonfmu; the host needs Python with truckdyn)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer


def _fail(message: str, code: int = 2) -> None:
    for line in str(message).splitlines():
        typer.echo(f"error: {line}", err=True)
    raise typer.Exit(code)


def _names(text: str | None) -> list[str] | None:
    return None if text is None else [n.strip() for n in text.split(",") if n.strip()]


def fmu(
    vehicle: Annotated[str, typer.Argument(help="vehicle file, or a shipped vehicle's name")],
    output: Annotated[Path, typer.Option("-o", "--output", help="the FMU file (NAME.fmu)")],
    inputs: Annotated[
        str | None,
        typer.Option(
            help="inputs, separated by commas: steering_wheel_angle or road_wheel_angle, "
            "throttle, brake, clutch, gear, STRUT.force, WHEEL.road_height, WHEEL.friction "
            "(default steering_wheel_angle; without throttle or brake a speed controller "
            "holds the initial speed)"
        ),
    ] = None,
    outputs: Annotated[
        str | None,
        typer.Option(help="output channels, separated by commas (`truckdyn channels`)"),
    ] = None,
    road: Annotated[Path | None, typer.Option(help="road file (default flat)")] = None,
    dt: Annotated[float | None, typer.Option(help="internal step [s] (default 4 ms)")] = None,
    chassis: Annotated[
        str | None, typer.Option(help="switch every unit's chassis: rigid, lumped or beam")
    ] = None,
    initial_speed: Annotated[
        float, typer.Option(help="initial speed's default [m/s] (a parameter of the FMU)")
    ] = 16.6667,
) -> None:
    """Export a vehicle as an FMI 2.0 co-simulation FMU (docs/cosim.md)."""
    import math

    from truckdyn.describe.files import SpecError
    from truckdyn.describe.vehicle import find_vehicle
    from truckdyn.io.files import OutputError

    if dt is not None and not (math.isfinite(dt) and dt > 0.0):
        _fail(f"--dt: expected a positive time step in s, got {dt}")
    from truckdyn.cosim.fmu import build_fmu

    try:
        import pythonfmu  # noqa: F401
    except ImportError as err:
        _fail(f"{err}: install the fmu extra (pip install 'truckdyn[fmu]')")
    try:
        path = build_fmu(
            find_vehicle(vehicle),
            output,
            inputs=_names(inputs),
            outputs=_names(outputs),
            road=road,
            dt=dt,
            initial_speed=initial_speed,
            chassis=chassis,
        )
    except (SpecError, OutputError) as err:
        _fail(err)
    typer.echo(f"wrote {path}")
