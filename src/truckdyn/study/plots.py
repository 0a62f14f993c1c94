"""Figures of a study's summary table: each output against each parameter, a tornado of the
outputs' sensitivities, and contour maps of two-parameter grids.

Sensitivity is the standardised regression coefficient (SRC) of a linear least-squares fit
of an output on the numeric parameters: β_j·σ(x_j)/σ(y), the change of the output, in its
standard deviations, for one standard deviation of the parameter, the others held (Saltelli
et al., *Global Sensitivity Analysis: The Primer*, Wiley 2008, §1.2.3). On a grid or a Latin
hypercube the parameters are uncorrelated and the SRCs rank them; their squares sum to the
fit's R² when the output is near linear in them.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd

from truckdyn.io.result import save_figure
from truckdyn.study.engine import RECORD, SUMMARY


def numeric(table: pd.DataFrame, columns: list[str]) -> list[str]:
    """The columns of ``table`` holding numbers that vary."""
    out = []
    for c in columns:
        x = pd.to_numeric(table[c], errors="coerce")
        if x.notna().all() and x.nunique() > 1:
            out.append(c)
    return out


def standardised_regression(
    table: pd.DataFrame, parameters: list[str], output: str
) -> dict[str, float]:
    """SRC of ``output`` on each of ``parameters`` (rows where the output is finite)."""
    rows = table[np.isfinite(pd.to_numeric(table[output], errors="coerce"))]
    y = rows[output].to_numpy(float)
    x = rows[parameters].to_numpy(float)
    if len(y) <= len(parameters) or y.std() == 0.0:
        return {p: float("nan") for p in parameters}
    z = (x - x.mean(axis=0)) / x.std(axis=0)
    a = np.column_stack([np.ones(len(y)), z])
    beta = np.linalg.lstsq(a, (y - y.mean()) / y.std(), rcond=None)[0][1:]
    return dict(zip(parameters, (float(b) for b in beta), strict=True))


def _ok(table: pd.DataFrame) -> pd.DataFrame:
    return table[table["status"] == "success"]


def scatter(table: pd.DataFrame, parameters: list[str], outputs: list[str], path: Path) -> Path:
    """One panel per output (rows) and parameter (columns): the output at every run."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(
        len(outputs),
        len(parameters),
        figsize=(3.2 * len(parameters), 2.6 * len(outputs)),
        squeeze=False,
        constrained_layout=True,
    )
    ok = _ok(table)
    for i, out in enumerate(outputs):
        for j, p in enumerate(parameters):
            ax = axes[i][j]
            ax.plot(ok[p], ok[out], "o", ms=3, alpha=0.7)
            ax.set_xlabel(p, fontsize=7)
            ax.set_ylabel(out, fontsize=8)
            ax.grid(alpha=0.3)
    return save_figure(fig, path)


def tornado(table: pd.DataFrame, parameters: list[str], outputs: list[str], path: Path) -> Path:
    """For each output, its parameters' SRCs as horizontal bars, the largest on top."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(
        1,
        len(outputs),
        figsize=(4.2 * len(outputs), 0.5 * len(parameters) + 1.5),
        squeeze=False,
        constrained_layout=True,
    )
    ok = _ok(table)
    for ax, out in zip(axes[0], outputs, strict=True):
        src = standardised_regression(ok, parameters, out)
        ranked = sorted(src, key=lambda p: abs(src[p]) if np.isfinite(src[p]) else -1.0)
        ax.barh(range(len(ranked)), [src[p] for p in ranked], color="tab:blue")
        ax.set_yticks(range(len(ranked)), ranked, fontsize=7)
        ax.axvline(0.0, color="k", lw=0.8)
        ax.set_xlabel("standardised regression coefficient")
        ax.set_title(out, fontsize=9)
    return save_figure(fig, path)


def middle_slice(table: pd.DataFrame, held: list[str]) -> pd.DataFrame:
    """The rows where each of the ``held`` columns is at its middle value (of its sorted
    distinct values)."""
    for c in held:
        levels = np.sort(table[c].unique())
        table = table[table[c] == levels[len(levels) // 2]]
    return table


def contour(
    table: pd.DataFrame, x: str, y: str, outputs: list[str], path: Path, title: str
) -> Path:
    """Each of ``outputs`` over the grid of ``x`` and ``y`` (one run per pair in ``table``),
    a panel each."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(
        1, len(outputs), figsize=(4.6 * len(outputs), 3.9), squeeze=False, constrained_layout=True
    )
    for ax, output in zip(axes[0], outputs, strict=True):
        grid = _ok(table).pivot_table(index=y, columns=x, values=output, aggfunc="first")
        xs, ys, z = grid.columns.to_numpy(float), grid.index.to_numpy(float), grid.to_numpy(float)
        filled = ax.contourf(xs, ys, z, levels=12)
        lines = ax.contour(xs, ys, z, levels=6, colors="k", linewidths=0.5)
        ax.clabel(lines, fontsize=7)
        fig.colorbar(filled, ax=ax, label=output)
        ax.set_xlabel(x, fontsize=8)
        ax.set_ylabel(y, fontsize=8)
    fig.suptitle(title, fontsize=8)
    return save_figure(fig, path)


def study_figures(folder: str | Path, out: str | Path | None = None) -> list[Path]:
    """The figures of the study in ``folder`` (its ``summary.parquet`` and record) written to
    ``out`` (default ``folder/figures``): ``outputs_vs_parameters.png``, ``tornado.png``,
    and for a grid ``contour_X__Y.png`` of each pair of numeric parameters (every output, the
    other parameters at their middle value)."""
    folder = Path(folder)
    out = Path(out) if out is not None else folder / "figures"
    record = json.loads((folder / RECORD).read_text(encoding="utf-8"))
    table = pd.read_parquet(folder / SUMMARY)
    parameters = numeric(table, record["parameters"])
    outputs = numeric(_ok(table), record["outputs"])
    if not parameters or not outputs:
        return []
    written = [
        scatter(table, parameters, outputs, out / "outputs_vs_parameters.png"),
        tornado(table, parameters, outputs, out / "tornado.png"),
    ]
    if record["grid"]:
        for i, x in enumerate(parameters):
            for y in parameters[i + 1 :]:
                held = [p for p in parameters if p not in (x, y)]
                rows = middle_slice(table, held)
                title = ", ".join(f"{p} = {rows[p].iloc[0]:g}" for p in held) if held else ""
                name = f"contour_{_slug(x)}__{_slug(y)}.png"
                written.append(contour(rows, x, y, outputs, out / name, title))
    return written


def _slug(column: str) -> str:
    """A column's last key and selectors as a file name part: ``cg2`` for ``...cg[2]``."""
    return "".join(ch for ch in column.rsplit(".", 1)[-1] if ch.isalnum() or ch == "_")
