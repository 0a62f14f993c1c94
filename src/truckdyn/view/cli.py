"""``truckdyn view RESULTS.parquet [-o run.html] [--video out.mp4]``: the animated 3-D view of a
run in one HTML file, and on request its video."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer


def _fail(message: object, code: int = 2) -> None:
    for line in str(message).splitlines():
        typer.echo(f"error: {line}", err=True)
    raise typer.Exit(code)


def view(
    results: Annotated[Path, typer.Argument(help="results file (.parquet) of `truckdyn run`")],
    output: Annotated[
        Path | None, typer.Option("-o", "--output", help="the HTML file (default RESULTS.html)")
    ] = None,
    channels: Annotated[
        str | None,
        typer.Option(help="comma-separated channels for the plot strip (default: a few)"),
    ] = None,
    rate: Annotated[float, typer.Option(help="largest animation rate written [Hz]")] = 50.0,
    video: Annotated[
        Path | None, typer.Option(help="also write a video of the view (.mp4 or .gif)")
    ] = None,
    fps: Annotated[float, typer.Option(help="video frames per second")] = 25.0,
    speed: Annotated[float, typer.Option(help="video: seconds of run per second")] = 1.0,
    camera: Annotated[str, typer.Option(help="video camera: chase, rear, side or top")] = "chase",
    exaggeration: Annotated[float, typer.Option(help="video: motion exaggeration")] = 1.0,
) -> None:
    """Write the animated 3-D view of a run (one HTML file that opens offline), and a video."""
    from truckdyn.io.result import ResultError
    from truckdyn.view.browser import BrowserError
    from truckdyn.view.page import ViewError, write_view

    if not rate > 0.0:
        _fail(f"--rate: expected a positive rate in Hz, got {rate}")
    if camera not in ("chase", "rear", "side", "top"):
        _fail(f"--camera: expected chase, rear, side or top, got {camera!r}")
    if video is not None and video.suffix.lower() not in (".mp4", ".gif"):
        _fail(f"--video: {video}: a video is .mp4 or .gif")
    if not (fps > 0.0 and speed > 0.0 and exaggeration >= 1.0):
        _fail("--fps and --speed must be positive, --exaggeration at least 1")
    out = output if output is not None else results.with_suffix(".html")
    names = [c.strip() for c in channels.split(",") if c.strip()] if channels else None
    try:
        path = write_view(results, out, channels=names, rate_hz=rate)
    except (ResultError, ViewError) as err:
        _fail(err)
    typer.echo(f"wrote {path} ({path.stat().st_size / 1e6:.1f} MB; open it in a browser)")
    if video is not None:
        from truckdyn.view.video import write_video

        try:
            written, n = write_video(path, video, fps=fps, speed=speed, camera=camera,
                                     exaggeration=exaggeration)  # fmt: skip
        except BrowserError as err:
            _fail(err, 1)
        typer.echo(f"wrote {written} ({n} frames at {fps:g} fps)")
