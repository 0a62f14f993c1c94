"""``truckdyn study STUDY -o DIR [--scheduler ADDRESS] [--workers N] [--resume]`` and
``truckdyn study-plot DIR``: a study's runs on a Dask cluster with a progress bar (runs done,
failed, left, time left), its summary table and its figures."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer


def _fail(message: object, code: int = 2) -> None:
    for line in str(message).splitlines():
        typer.echo(f"error: {line}", err=True)
    raise typer.Exit(code)


def study(
    study_file: Annotated[
        str, typer.Argument(metavar="STUDY", help="study file, or a shipped study's name")
    ],
    output: Annotated[Path, typer.Option("-o", "--output", help="folder for the study's runs")],
    scheduler: Annotated[
        str | None,
        typer.Option(
            help="address of a Dask scheduler (tcp://HOST:8786); default: a local cluster"
        ),
    ] = None,
    workers: Annotated[
        int | None,
        typer.Option(min=1, help="worker processes of the local cluster (default: one per core)"),
    ] = None,
    resume: Annotated[
        bool,
        typer.Option(
            "--resume",
            help="continue the study in the folder (after an interruption, or with the study "
            "file changed): the runs there are kept, only the missing ones run",
        ),
    ] = False,
) -> None:
    """Run a study: every run of its parameters, each written to DIR/runs/ as it ends, and the
    table DIR/summary.parquet (one row per run). Runs already in DIR are not made again."""
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

    from truckdyn.describe.files import SpecError
    from truckdyn.describe.study import load_study
    from truckdyn.io.files import OutputError
    from truckdyn.study.engine import SUMMARY, run_study

    if scheduler is not None and workers is not None:
        _fail("--workers sets the size of the local cluster; a --scheduler has its own workers")
    try:
        spec = load_study(study_file)
    except SpecError as err:
        _fail(err)
    bar = Progress(
        TextColumn(f"{spec.name}"),
        BarColumn(),
        TextColumn("{task.fields[counts]}"),
        TimeElapsedColumn(),
        transient=False,
    )
    with bar:
        task = bar.add_task("runs", total=None, counts="starting the cluster")

        def show(p) -> None:
            eta = f"{p.eta_s:.0f} s left" if p.eta_s == p.eta_s else ""
            counts = f"{p.done} done, {p.failed} failed, {p.left} left {eta}"
            bar.update(task, total=p.done + p.left, completed=p.done, counts=counts)

        try:
            table = run_study(
                spec, output, scheduler=scheduler, workers=workers, resume=resume, progress=show
            )
        except OutputError as err:
            bar.stop()
            _fail(err)
        except KeyboardInterrupt:
            bar.stop()
            typer.echo(
                f"interrupted: the runs that ended are in {output}; rerun with --resume "
                "to make the others",
                err=True,
            )
            raise typer.Exit(130) from None
    counts = table["status"].value_counts().to_dict()
    typer.echo(
        f"{len(table)} runs: "
        + ", ".join(f"{n} {status}" for status, n in sorted(counts.items()))
        + f"; wrote {output / SUMMARY}"
    )


def study_plot(
    folder: Annotated[Path, typer.Argument(metavar="DIR", help="a study's folder")],
    out: Annotated[
        Path | None, typer.Option(help="folder for the figures (default DIR/figures)")
    ] = None,
) -> None:
    """Figures of a study: each output against each parameter, a tornado of standardised
    regression coefficients, and contour maps of pairs of grid parameters."""
    from truckdyn.study.engine import RECORD, SUMMARY
    from truckdyn.study.plots import study_figures

    for name in (RECORD, SUMMARY):
        if not (folder / name).is_file():
            _fail(f"{folder}: no {name}: not a study's folder (truckdyn study -o {folder})")
    written = study_figures(folder, out)
    if not written:
        typer.echo("nothing to plot: no numeric parameter varies or no run succeeded")
    for path in written:
        typer.echo(f"wrote {path}")
