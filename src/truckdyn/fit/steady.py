"""Vehicle parameters fitted to steady roll data: measured roll at named chassis stations
against lateral acceleration, the steady model of :mod:`truckdyn.steady` in place of
the time simulation, the solver and uncertainty of :func:`truckdyn.fit.identify.solve`.

A steady-roll CSV has a header line, then one row per steady state: the first column ``ay``
(m/s², positive left), the others ``UNIT@X`` (the roll, rad, positive right side down by ISO
8855, of the unit's chassis at X m from its front end: ``trailer@12.0``), each optionally
with its unit in brackets, which must be ``rad``.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from truckdyn.fit.identify import FitError, FitResult, Parameter, solve
from truckdyn.steady.solve import SteadyStateError, steady_state
from truckdyn.steady.vehicle import SteadyVehicle


@dataclass(frozen=True)
class SteadyRoll:
    """Measured steady roll: ``ay`` (m/s²) and per sensor ``(unit, x)`` the roll (rad)."""

    path: Path
    ay: np.ndarray
    roll: dict[tuple[str, float], np.ndarray]


def read_steady_roll(path: str | Path) -> SteadyRoll:
    """Read a steady-roll CSV (module docstring); errors name the file, line and column."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as err:
        raise FitError(f"{path}: cannot read: {getattr(err, 'strerror', None) or err}") from None
    rows = [
        (n, r) for n, r in enumerate(csv.reader(io.StringIO(text)), 1) if any(c.strip() for c in r)
    ]
    if len(rows) < 2:
        raise FitError(f"{path}: expected a header line (ay, UNIT@X ...) and rows of steady states")
    cells = [c.split("[")[0].strip() for c in rows[0][1]]
    units = [c.partition("[")[2].rstrip("] ").strip() or None for c in rows[0][1]]
    if cells[0] != "ay" or units[0] not in (None, "m/s^2"):
        raise FitError(f"{path}:1: the first column must be 'ay' (in m/s^2), got {rows[0][1][0]!r}")
    sensors = []
    for k, (name, unit) in enumerate(zip(cells[1:], units[1:], strict=True), start=2):
        unit_name, _, x = name.partition("@")
        try:
            station = float(x)
        except ValueError:
            raise FitError(
                f"{path}:1: column {k} {name!r}: expected UNIT@X (trailer@12.0)"
            ) from None
        if unit not in (None, "rad"):
            raise FitError(f"{path}:1: column {name}: roll must be in rad, got [{unit}]")
        sensors.append((unit_name, station))
    data = []
    for n, row in rows[1:]:
        if len(row) != len(cells):
            raise FitError(f"{path}:{n}: expected {len(cells)} values, got {len(row)}")
        try:
            values = [float(v) for v in row]
        except ValueError:
            raise FitError(f"{path}:{n}: a value is not a number: {row}") from None
        bad = [cells[k] for k, v in enumerate(values) if not math.isfinite(v)]
        if bad:
            raise FitError(f"{path}:{n}: column {bad[0]}: not finite")
        data.append(values)
    a = np.array(data)
    return SteadyRoll(path, a[:, 0], {s: a[:, k + 1] for k, s in enumerate(sensors)})


def steady_roll(combination, ay: np.ndarray, sensors: Sequence[tuple[str, float]]) -> np.ndarray:
    """The steady model's roll (rad), shape (len(sensors), len(ay))."""
    compiled = SteadyVehicle(combination)
    out = np.empty((len(sensors), len(ay)))
    for j, a in enumerate(ay):
        r = steady_state(combination, float(a), compiled=compiled)
        for i, (unit, x) in enumerate(sensors):
            out[i, j] = r.roll(unit, [x])[0]
    return out


def fit_steady(
    vehicle: str | Path,
    data: SteadyRoll | str | Path,
    params: Sequence[Parameter],
    noise_rms: float,
    *,
    max_evaluations: int = 100,
) -> FitResult:
    """Fit ``params`` of ``vehicle`` to the steady roll ``data``, each reading's residual in
    units of the sensors' ``noise_rms`` (rad); ``misfit`` is the residuals' rms (1 when the
    model reproduces the data to its noise)."""
    data = data if isinstance(data, SteadyRoll) else read_steady_roll(data)
    if not noise_rms > 0:
        raise FitError(f"noise_rms: must be positive (rad), got {noise_rms!r}")
    sensors = list(data.roll)
    measured = np.stack([data.roll[s] for s in sensors])

    def evaluate(combination):
        for unit, x in sensors:
            try:
                length = combination.unit(unit).chassis.length
            except KeyError:
                raise FitError(f"{data.path}: column {unit}@{x:g}: no unit {unit!r}") from None
            if not 0.0 <= x <= length:
                raise FitError(
                    f"{data.path}: column {unit}@{x:g}: off the chassis [0, {length:g}] m"
                )
        try:
            model = steady_roll(combination, data.ay, sensors)
        except SteadyStateError:  # rolls over below the data's largest a_y: far off
            return np.full(measured.size, 1e3), np.full(measured.shape, np.nan)
        return ((model - measured) / noise_rms).ravel(), model

    out = solve(vehicle, params, evaluate, max_evaluations)
    for key, rms in (("initial", out.rms_initial), ("final", out.rms_final)):
        model = out.comparisons[key]
        for i, (unit, x) in enumerate(sensors):
            rms[f"{unit}@{x:g}"] = float(np.sqrt(np.mean((model[i] - measured[i]) ** 2)))
    return out
