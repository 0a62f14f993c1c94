"""``truckdyn tyre …``: check a ``.tir`` file, plot its curves, evaluate it on a CSV of points.

Bad input prints one line naming the file (and line, key or column) and exits with 2.
Units are SI, axes ISO-W (x forward, y left, z up at the contact point); κ = −1 is a locked
wheel, α > 0 when the contact point moves to the left.
"""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path
from typing import Annotated

import numpy as np
import typer

from truckdyn.describe.files import read_text

from .tir import MagicFormulaTyre, TyreFileError

tyre_app = typer.Typer(
    help=(
        "Tyres (Magic Formula .tir files: MF 5.2 / PAC2002, MF 6.1, 6.2): check a file, plot "
        "its characteristic curves, evaluate it at operating points from a CSV. A FILE may "
        "also name a tyre shipped with truckdyn (e.g. CityBus_Pac02Tire)."
    ),
    no_args_is_help=True,
)

INPUT_COLUMNS = ("fz", "kappa", "alpha", "gamma", "vx")
OUTPUT_COLUMNS = ("fx", "fy", "fz_used", "mx", "my", "mz")
VERSION_NAMES = {52: "MF 5.2 / PAC2002", 61: "MF 6.1", 62: "MF 6.2"}


def _fail(message: str) -> None:
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(2)


def _load(path: Path) -> MagicFormulaTyre:
    from .model import load_tyre

    try:
        return load_tyre(path)
    except TyreFileError as err:
        _fail(str(err))


def summary(tyre: MagicFormulaTyre) -> str:
    """A human summary of a tyre file: model, dimensions, ranges and key characteristics."""
    from .model import measured_side, radii, steady_state

    fz0 = tyre["FNOMIN"]
    lines = [f"tyre file: {tyre.path}"]
    fit = f"FITTYP {tyre.fittyp}" if tyre.fittyp is not None else "no FITTYP"
    fmt = (
        f", PROPERTY_FILE_FORMAT {tyre.property_file_format!r}" if tyre.property_file_format else ""
    )
    side = measured_side(tyre)
    taken = f" (taken as {side.upper()})" if tyre.tyreside == "UNKNOWN" else ""
    mirror = "never mirrored" if side is None else "mirrored on the other side"
    lines.append(
        f"model: {VERSION_NAMES[tyre.version]} ({fit}{fmt}), measured side "
        f"{tyre.tyreside}{taken}, {mirror}; combined slip by "
        f"{'friction ellipse (FE_METHOD)' if tyre.fe_method else 'Pacejka weighting'}"
    )
    lines.append(
        f"size: R0 = {tyre['UNLOADED_RADIUS']:.4f} m, width = {tyre['WIDTH']:.3f} m, "
        f"FNOMIN = {fz0 / 1e3:.2f} kN, vertical stiffness = "
        f"{tyre['VERTICAL_STIFFNESS'] / 1e3:.1f} kN/m, LONGVL = {tyre['LONGVL']} m/s"
    )
    if tyre.version != 52:
        lines.append(
            f"pressure: INFLPRES = {tyre['INFLPRES'] / 1e3:.1f} kPa, NOMPRES = "
            f"{tyre['NOMPRES'] / 1e3:.1f} kPa"
        )
    lines.append(
        f"valid ranges: Fz {tyre['FZMIN'] / 1e3:.2f}..{tyre['FZMAX'] / 1e3:.2f} kN, κ "
        f"{tyre['KPUMIN']:g}..{tyre['KPUMAX']:g}, α {math.degrees(tyre['ALPMIN']):.1f}.."
        f"{math.degrees(tyre['ALPMAX']):.1f} deg, γ {math.degrees(tyre['CAMMIN']):.1f}.."
        f"{math.degrees(tyre['CAMMAX']):.1f} deg"
    )
    lines.append(
        f"  {'Fz [kN]':>8} {'mu_x':>7} {'mu_y':>7} {'Kxk [kN]':>10} "
        f"{'Kya [kN/rad]':>13} {'Re [m]':>8} {'sigma_k [m]':>11} {'sigma_a [m]':>11}"
    )
    loads = np.array([0.5, 1.0, 1.5]) * fz0
    r = steady_state(tyre, loads, 0.0, 0.0, combined="pacejka", limits=False)
    v = radii(tyre, loads)
    for i, fz in enumerate(loads):
        lines.append(
            f"  {fz / 1e3:8.2f} {abs(r['mux'][i]):7.3f} {abs(r['muy'][i]):7.3f} "
            f"{r['kxk'][i] / 1e3:10.1f} {r['kya'][i] / 1e3:13.1f} {v['re'][i]:8.4f} "
            f"{v['sigma_x'][i]:11.3f} {v['sigma_y'][i]:11.3f}"
        )
    if (tyre.version == 52 and not any(k in tyre.given for k in ("PTX1", "PTY1"))) or (
        tyre.version != 52 and "LONGITUDINAL_STIFFNESS" not in tyre.given
    ):
        lines.append("note: no relaxation data; default lengths 0.5 R0 (κ) and R0 (α) are used")
    elif tyre.version == 52 and tyre["PTY2"] == 0.0:
        lines.append("note: no lateral relaxation data; default length R0 is used")
    for name in tyre.tables:
        lines.append(f"table [{name}]: {len(tyre.tables[name])} rows")
    for note in tyre.notes:
        lines.append(f"note: {note}")
    gammas = [f"LGA{c}" for c in "XYZ" if f"LGA{c}" in tyre.given and tyre[f"LGA{c}"] != 1.0]
    if gammas:
        lines.append(f"note: {', '.join(gammas)} ≠ 1 are not applied (as in MFeval; LKYC is)")
    if tyre.unused:
        lines.append(
            f"{len(tyre.unused)} keys read but not used by the model: "
            f"{', '.join(tyre.unused[:12])}{' …' if len(tyre.unused) > 12 else ''}"
        )
    lines.append("file OK")
    return "\n".join(lines)


@tyre_app.command("check")
def check(
    file: Annotated[Path, typer.Argument(help=".tir file (or a shipped tyre's name)")],
) -> None:
    """Validate a .tir file and summarise it."""
    typer.echo(summary(_load(file)))


def _parse_loads(given: list[str] | None, fz0: float) -> np.ndarray:
    if not given:
        return np.array([0.5, 1.0, 1.5]) * fz0
    text = ",".join(given)
    try:
        values = np.array([float(v) for v in text.split(",") if v.strip()])
    except ValueError:
        _fail(f"--fz: expected loads in N separated by commas, got {text!r}")
    if values.size == 0 or not np.all(np.isfinite(values)) or np.any(values <= 0):
        _fail(f"--fz: expected positive loads in N separated by commas, got {text!r}")
    return values


def characteristic_curves(
    tyre: MagicFormulaTyre, loads: np.ndarray, *, gamma: float = 0.0, limits: bool = True
) -> dict:
    """Fy(α) and Mz(α) at κ = 0, Fx(κ) at α = 0 and κ sweeps at fixed α (friction
    ellipse), at each load, with the file's combined-slip method and limits."""
    from .model import steady_state

    a_max = (
        min(abs(tyre["ALPMIN"]), tyre["ALPMAX"], math.radians(20.0))
        if limits
        else math.radians(20.0)
    )
    alpha = np.linspace(-a_max, a_max, 201)
    kappa = (
        np.linspace(max(tyre["KPUMIN"], -1.0), min(tyre["KPUMAX"], 1.0), 201)
        if limits
        else np.linspace(-1.0, 1.0, 201)
    )
    if kappa[0] == kappa[-1]:
        kappa = np.linspace(-1.0, 1.0, 201)
    by_load = []
    for fz in loads:
        lat = steady_state(tyre, fz, 0.0, alpha, gamma, limits=limits)
        lon = steady_state(tyre, fz, kappa, 0.0, gamma, limits=limits)
        ellipse = []
        for a in np.linspace(-a_max, a_max, 9):
            e = steady_state(tyre, fz, kappa, a, gamma, limits=limits)
            ellipse.append((e["fx"], e["fy"]))
        by_load.append({"fy": lat["fy"], "mz": lat["mz"], "fx": lon["fx"], "ellipse": ellipse})
    return {"fz": loads, "alpha": alpha, "kappa": kappa, "by_load": by_load}


@tyre_app.command("curves")
def curves(
    file: Annotated[Path, typer.Argument(help=".tir file (or a shipped tyre's name)")],
    fz: Annotated[
        list[str] | None,
        typer.Option(
            help="load in N; repeat, or separate by commas (default 0.5, 1, 1.5 × FNOMIN)"
        ),
    ] = None,
    gamma: Annotated[float, typer.Option(help="inclination angle [rad]")] = 0.0,
    plot: Annotated[Path | None, typer.Option(help="write the four-panel plot here (PNG)")] = None,
    no_limits: Annotated[
        bool, typer.Option("--no-limits", help="ignore the file's ranges")
    ] = False,
) -> None:
    """Characteristic curves: Fy(α), Fx(κ), Mz(α) and the friction ellipse."""
    tyre = _load(file)
    loads = _parse_loads(fz, tyre["FNOMIN"])
    c = characteristic_curves(tyre, loads, gamma=gamma, limits=not no_limits)
    typer.echo(
        f"characteristic curves of {tyre.name} ({VERSION_NAMES[tyre.version]}), γ = {gamma:g} rad"
    )
    typer.echo(
        f"  {'Fz [kN]':>8} {'max|Fx| [kN]':>13} {'at κ':>7} {'max|Fy| [kN]':>13} "
        f"{'at α [deg]':>11} {'max|Mz| [N m]':>14}"
    )
    for f, d in zip(c["fz"], c["by_load"], strict=True):
        i = int(np.argmax(np.abs(d["fx"])))
        j = int(np.argmax(np.abs(d["fy"])))
        typer.echo(
            f"  {f / 1e3:8.2f} {abs(d['fx'][i]) / 1e3:13.2f} {c['kappa'][i]:7.3f} "
            f"{abs(d['fy'][j]) / 1e3:13.2f} {math.degrees(c['alpha'][j]):11.2f} "
            f"{np.max(np.abs(d['mz'])):14.1f}"
        )
    if plot is not None:
        from .plots import plot_curves

        typer.echo(f"wrote {plot_curves(c, plot, title=tyre.name)}")


def read_points(path: Path) -> dict[str, np.ndarray]:
    """The operating points of a CSV with a header naming at least ``fz, kappa, alpha,
    gamma, vx`` (optional ``pressure``); errors name the file, line and column."""
    text = read_text(path, TyreFileError)
    rows = list(csv.reader(io.StringIO(text)))
    if not rows:
        raise TyreFileError(f"{path}: empty file (expected a header line)")
    header = [h.strip().lower() for h in rows[0]]
    missing = [c for c in INPUT_COLUMNS if c not in header]
    if missing:
        raise TyreFileError(
            f"{path}:1: missing column(s) {', '.join(missing)} "
            f"(need {', '.join(INPUT_COLUMNS)}; optional pressure)"
        )
    wanted = [*INPUT_COLUMNS, *(["pressure"] if "pressure" in header else [])]
    data = {c: [] for c in wanted}
    for n, row in enumerate(rows[1:], start=2):
        if not row or all(not cell.strip() for cell in row):
            continue
        if len(row) != len(header):
            raise TyreFileError(f"{path}:{n}: expected {len(header)} values, got {len(row)}")
        for c in wanted:
            cell = row[header.index(c)].strip()
            try:
                value = float(cell)
            except ValueError:
                raise TyreFileError(f"{path}:{n}: column {c}: not a number: {cell!r}") from None
            if not math.isfinite(value):
                raise TyreFileError(f"{path}:{n}: column {c}: not finite: {cell!r}")
            data[c].append(value)
    return {c: np.array(v, dtype=float) for c, v in data.items()}


@tyre_app.command("eval")
def evaluate(
    file: Annotated[Path, typer.Argument(help=".tir file (or a shipped tyre's name)")],
    input: Annotated[
        Path,
        typer.Option(
            "--input", help="CSV: fz,kappa,alpha,gamma,vx[,pressure] (SI, ISO-W), one point per row"
        ),
    ],
    output: Annotated[Path, typer.Option("--output", help="CSV to write")],
    no_limits: Annotated[
        bool, typer.Option("--no-limits", help="ignore the file's ranges")
    ] = False,
) -> None:
    """Steady-state combined-slip forces and moments at the points of a CSV."""
    from truckdyn.io.files import write_atomic

    from .mf import ELLIPSE
    from .model import flags_for, steady_state

    tyre = _load(file)
    try:
        pts = read_points(input)
    except TyreFileError as err:
        _fail(str(err))
    r = steady_state(
        tyre,
        pts["fz"],
        pts["kappa"],
        pts["alpha"],
        pts["gamma"],
        pts["vx"],
        pts.get("pressure"),
        limits=not no_limits,
    )
    cols = [*pts, *OUTPUT_COLUMNS]
    values = np.column_stack([pts[c] for c in pts] + [r[c] for c in OUTPUT_COLUMNS])
    lines = [",".join(cols)] + [",".join(repr(float(v)) for v in row) for row in values]
    text = "\n".join(lines) + "\n"
    write_atomic(output, lambda tmp: tmp.write_text(text, encoding="utf-8"))
    mode = "limit checks off" if no_limits else "limit checks on"
    method = "friction ellipse" if flags_for(tyre) & ELLIPSE else "Pacejka combined slip"
    typer.echo(f"wrote {output}: {len(values)} points ({method}, {mode})")
