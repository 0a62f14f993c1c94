"""``truckdyn fit VEHICLE MANOEUVRE --measured MEAS.csv --param PATH=LOW..HIGH ...``: vehicle
parameters fitted to a measured time history (docs/fit.md).

Bad input prints one line ``error: ...`` naming the file, column or parameter, and exits 2.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from truckdyn.analysis.filters import DEFAULT_CUTOFF_HZ


def _fail(message: object, code: int = 2) -> None:
    for line in str(message).splitlines():
        typer.echo(f"error: {line}", err=True)
    raise typer.Exit(code)


def _weights(items: list[str] | None) -> dict[str, float] | None:
    if not items:
        return None
    out = {}
    for item in items:
        for part in item.split(","):
            name, _, rms = part.partition("=")
            try:
                out[name.strip()] = float(rms)
            except ValueError:
                _fail(
                    f"--weights: expected CHANNEL=NOISE_RMS (in the channel's unit), got {part!r}"
                )
    return out


def _report(vehicle: str, result, output: Path, source: str) -> None:
    """The table, the warnings and the fitted vehicle file."""
    from truckdyn.fit.identify import MAX_MISFIT, write_fitted

    typer.echo(result.table())
    if result.unidentifiable:
        typer.echo(
            "warning: unidentifiable from these data (|correlation| > 0.95, or in a direction "
            f"known worse than 10 %): {', '.join(result.unidentifiable)}",
            err=True,
        )
    if result.misfit > MAX_MISFIT:
        typer.echo(
            f"warning: the residuals are {result.misfit:.3g} times what the noise alone "
            "leaves: the model misses the data (a value not fitted, a wrong tyre), and the "
            "standard errors do not include that",
            err=True,
        )
    write_fitted(vehicle, result, output, source)
    typer.echo(f"wrote {output}")


PARAM_HELP = (
    "a vehicle-file value to fit, by key path, with bounds (repeatable): "
    "units[trailer].chassis.GJ=3e5..2e6"
)


def fit(
    vehicle: Annotated[str, typer.Argument(help="vehicle file, or a shipped vehicle's name")],
    manoeuvre: Annotated[str, typer.Argument(help="manoeuvre file, or a shipped manoeuvre's name")],
    measured: Annotated[
        Path,
        typer.Option(
            "--measured", help="measurement CSV (time, then columns named like result channels)"
        ),
    ],
    param: Annotated[
        list[str],
        typer.Option(
            "--param",
            metavar="PATH=LOW..HIGH",
            help=PARAM_HELP,
        ),
    ],
    output: Annotated[Path, typer.Option("-o", "--output", help="the fitted vehicle file")],
    channel: Annotated[
        list[str] | None,
        typer.Option(
            "--channel", metavar="NAME", help="a measured column to fit (repeatable; default all)"
        ),
    ] = None,
    weights: Annotated[
        list[str] | None,
        typer.Option(
            "--weights",
            metavar="CHANNEL=RMS",
            help="a channel's noise rms in its unit (repeatable or comma-separated; default "
            "estimated from the record)",
        ),
    ] = None,
    cutoff_hz: Annotated[
        float, typer.Option(help="zero-phase Butterworth low-pass of both signals, Hz")
    ] = DEFAULT_CUTOFF_HZ,
    plot: Annotated[
        Path | None,
        typer.Option(
            "--plot", help="write the measured / initial / fitted overlay figure (.png, .pdf)"
        ),
    ] = None,
    json_out: Annotated[
        Path | None, typer.Option("--json", help="write the report as JSON (docs/fit.md)")
    ] = None,
) -> None:
    """Fit vehicle-file values (key paths) so the simulation of MANOEUVRE matches the
    measurement: least squares on the filtered channels, each weighted by its noise rms; the
    values' standard errors and correlation from the Jacobian, unidentifiable ones flagged."""
    from truckdyn.analysis.compare import ComparisonError, read_measurement
    from truckdyn.describe.files import SpecError
    from truckdyn.fit.identify import Case, FitError, Parameter
    from truckdyn.fit.identify import fit as run_fit
    from truckdyn.io.files import OutputError, check_writable, write_json

    try:
        for out in (output, json_out, plot):
            if out is not None:
                check_writable(out)
        params = [Parameter.parse(p) for p in param]
        meas = read_measurement(measured)
        names = list(channel) if channel else list(meas.signals)
        result = run_fit(
            vehicle,
            [Case(manoeuvre, meas)],
            params,
            names,
            _weights(weights),
            cutoff_hz=cutoff_hz,
        )
    except (FitError, ComparisonError, SpecError, OutputError) as err:
        _fail(err)
    _report(vehicle, result, output, str(measured))
    if plot is not None:
        import matplotlib

        matplotlib.use("Agg")
        from truckdyn.fit.plots import plot_fit

        plot_fit(result, title=Path(str(manoeuvre)).stem, path=plot)
        typer.echo(f"wrote {plot}")
    if json_out is not None:
        write_json(json_out, result.to_dict())
        typer.echo(f"wrote {json_out}")


def fit_steady(
    vehicle: Annotated[str, typer.Argument(help="vehicle file, or a shipped vehicle's name")],
    measured: Annotated[
        Path,
        typer.Option("--measured", help="steady-roll CSV: ay, then UNIT@X roll columns (rad)"),
    ],
    param: Annotated[list[str], typer.Option("--param", metavar="PATH=LOW..HIGH", help=PARAM_HELP)],
    noise_rms: Annotated[
        float, typer.Option("--noise-rms", help="the roll sensors' noise rms, rad")
    ],
    output: Annotated[Path, typer.Option("-o", "--output", help="the fitted vehicle file")],
    json_out: Annotated[
        Path | None, typer.Option("--json", help="write the report as JSON (docs/fit.md)")
    ] = None,
) -> None:
    """Fit vehicle-file values (key paths) so the steady model's roll at the measured
    stations matches measured roll against lateral acceleration (docs/fit.md)."""
    from truckdyn.describe.files import SpecError
    from truckdyn.fit.identify import FitError, Parameter
    from truckdyn.fit.steady import fit_steady as run_fit
    from truckdyn.io.files import OutputError, check_writable, write_json

    try:
        for out in (output, json_out):
            if out is not None:
                check_writable(out)
        result = run_fit(vehicle, measured, [Parameter.parse(p) for p in param], noise_rms)
    except (FitError, SpecError, OutputError) as err:
        _fail(err)
    _report(vehicle, result, output, str(measured))
    if json_out is not None:
        write_json(json_out, result.to_dict())
        typer.echo(f"wrote {json_out}")
