"""``truckdyn channels``, ``truckdyn compare`` and ``truckdyn validate``: the command
functions (Typer).

Bad input prints one line ``error: ...`` naming the file and what is wrong, and exits with 2.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from truckdyn.analysis.filters import DEFAULT_CUTOFF_HZ
from truckdyn.io.files import write_json
from truckdyn.io.result import Result, ResultError, channel_meaning


def _fail(message: str) -> None:
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(2)


def _names(text: str | None, option: str) -> list[str] | None:
    if text is None:
        return None
    names = [n.strip() for n in text.split(",") if n.strip()]
    if not names:
        _fail(f"{option}: expected channel names separated by commas, got {text!r}")
    return names


def _window(text: str | None) -> tuple[float, float] | None:
    if text is None:
        return None
    try:
        t0, t1 = (float(v) for v in text.split(","))
    except ValueError:
        _fail(f"--reference-window: expected T_START,T_END in s, got {text!r}")
    if not t0 < t1:
        _fail(f"--reference-window: T_START must be before T_END, got {text!r}")
    return t0, t1


def channels(
    file: Annotated[Path, typer.Argument(help="results file (Parquet) written by truckdyn")],
) -> None:
    """List a results file's channels with their units (and the sign convention of those
    whose sign the name does not say), and how the run ended."""
    try:
        r = Result.read_parquet(file)
    except ResultError as err:
        _fail(str(err))
    info = r.info
    typer.echo(
        f"{file}: {r.time.size} samples, {r.time[0]:g}..{r.time[-1]:g} s, "
        f"{len(r.channels)} channels; truckdyn {info.truckdyn_version}; status "
        f"{info.status}{': ' + info.message if info.message else ''}"
    )
    width = max([len("time"), *(len(n) for n in r.channels)])
    typer.echo(f"{'time':<{width}}  s")
    for name in r.channels:
        meaning = channel_meaning(name)
        typer.echo(
            f"{name:<{width}}  {r.unit(name):<7}{'  ' + meaning if meaning else ''}".rstrip()
        )


def compare(
    results: Annotated[Path, typer.Argument(help="results file (Parquet) written by truckdyn")],
    measured: Annotated[
        Path,
        typer.Argument(
            help="measurement CSV: first column time (s), the others named like result channels, "
            "optionally followed by the unit in brackets"
        ),
    ],
    cutoff_hz: Annotated[
        float,
        typer.Option(
            help="zero-phase 2nd-order Butterworth low-pass on both signals (Hz); 0 = no filter"
        ),
    ] = DEFAULT_CUTOFF_HZ,
    only: Annotated[
        str | None,
        typer.Option(
            "--channels", help="comma-separated channels to compare (default: every column)"
        ),
    ] = None,
    normalise: Annotated[
        list[str] | None,
        typer.Option(
            help="channel name or pattern (e.g. '*.suspension.*') of displacements to normalise: "
            "minus the mean over the reference window, over the peak-to-peak; repeatable"
        ),
    ] = None,
    reference_window: Annotated[
        str | None,
        typer.Option(
            help="T_START,T_END (s) of the normalisation's reference (default: whole record)"
        ),
    ] = None,
    json_out: Annotated[
        Path | None, typer.Option("--json", help="write the metrics as JSON here")
    ] = None,
    plot: Annotated[
        Path | None,
        typer.Option(help="write a figure (measured solid, simulated dashed) here (PNG/SVG)"),
    ] = None,
    corners: Annotated[
        str | None,
        typer.Option(
            help="four channels FL,FR,RL,RR to plot in a 2x2 grid instead of stacked panels"
        ),
    ] = None,
) -> None:
    """Compare simulated with measured signals, both filtered alike: errors per channel."""
    from truckdyn.analysis.compare import ComparisonError, compare_files, plot_comparison

    corner_names = _names(corners, "--corners")
    if corner_names is not None and len(corner_names) != 4:
        _fail(f"--corners: expected four channels FL,FR,RL,RR, got {len(corner_names)}")
    if cutoff_hz < 0:
        _fail(f"--cutoff-hz: expected a frequency in Hz (0 for no filter), got {cutoff_hz:g}")
    try:
        c = compare_files(
            results,
            measured,
            channels=_names(only, "--channels"),
            cutoff_hz=cutoff_hz or None,
            normalise=normalise or (),
            reference_window=_window(reference_window),
        )
        if plot is not None:
            import matplotlib

            matplotlib.use("Agg")
            import matplotlib.pyplot as plt

            plt.close(plot_comparison(c, corners=corner_names, title=measured.stem, path=plot))
    except (ResultError, ComparisonError) as err:
        _fail(str(err))
    typer.echo(
        f"{measured} vs {results}: {c.time.size} samples, {c.time[0]:g}..{c.time[-1]:g}"
        f" s, "
        + (f"both filtered at {c.cutoff_hz:g} Hz (zero phase)" if c.cutoff_hz else "unfiltered")
    )
    typer.echo(c.table())
    if json_out is not None:
        typer.echo(f"wrote {write_json(json_out, c.to_dict())}")
    if plot is not None:
        typer.echo(f"wrote {plot}")


def validate(
    out: Annotated[Path, typer.Option(help="folder for validation.md and its figures")] = Path(
        "docs"
    ),
) -> None:
    """The validation report: closed forms with their errors, the reference validation's
    manoeuvres on the 4x2 with each chassis kind, the flatbed's steady turn and SRT. Writes
    OUT/validation.md and OUT/validation/*.png; exits with 1 if a closed form fails."""
    from truckdyn.analysis.validation import report

    page, checks = report(out)
    for c in checks:
        typer.echo(
            f"{'pass' if c.passed else 'FAIL'}  {c.name}: {100 * c.error:+.3f} % "
            f"(tolerance {100 * c.tolerance:g} %)"
        )
    typer.echo(f"wrote {page}")
    if not all(c.passed for c in checks):
        raise typer.Exit(1)
