"""Simulated against measured signals, treated the same way (docs/validation.md).

A measurement CSV has a header line, then one row per sample: the first column ``time`` (s,
strictly increasing, uniformly sampled), the others named like result channels
(``tractor.cabin.front_centre.ay``), each optionally with its unit in brackets
(``tractor.cabin.front_centre.ay [m/s^2]``, as :meth:`Result.write_csv` writes them); a unit
given must be the result channel's. Blank lines are skipped.

:func:`compare` resamples the simulation onto the measured time base (linear interpolation,
over the time span both cover), optionally normalises displacement channels
(:func:`~truckdyn.analysis.sensors.normalise_displacement`, both signals alike), filters both
with the same zero-phase Butterworth low-pass (45 Hz by default) and reports, per channel:

* ``rms_error``: √(mean (s − m)²), the channel's unit;
* ``max_abs_error``: max |s − m|;
* ``peak_measured``, ``peak_simulated``: max |m|, max |s|; ``peak_error`` = peak_simulated −
  peak_measured; ``relative_peak_error`` = peak_error / peak_measured;
* ``correlation``: Pearson's r of s and m (NaN if either is constant);
* ``time_shift`` (s): the lag maximising the cross-correlation of the mean-free signals,
  refined by a parabola, within ±``max_shift_s``; positive when the simulation lags.

The simulation is interpolated onto the measured samples before the filter, so content of
the simulated signal above the measurement's Nyquist frequency would alias; at the usual
rates (simulation 1 kHz, measurement 200 Hz or more) it is negligible, and otherwise low-pass
the result first (:func:`~truckdyn.analysis.filters.lowpass_result`).
"""

from __future__ import annotations

import csv
import fnmatch
import io
import math
import re
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
from scipy import signal

from truckdyn.analysis.filters import DEFAULT_CUTOFF_HZ, FilterError, zero_phase_lowpass
from truckdyn.analysis.sensors import normalise_displacement
from truckdyn.io.result import (
    Result,
    ResultError,
    check_channel_name,
    close_matches,
    save_figure,
)

_HEADER_CELL = re.compile(r"^\s*([^\[\]]*?)\s*(?:\[([^\[\]]*)\])?\s*$")
MIN_SAMPLES = 16


class ComparisonError(ValueError):
    """A measurement file or a comparison that cannot be used; the message names the file."""


@dataclass(frozen=True)
class Measurement:
    """Measured time histories read from a CSV: ``units`` holds the unit a column's header
    gave, or None."""

    path: Path
    time: np.ndarray
    signals: dict[str, np.ndarray]
    units: dict[str, str | None]


def _header(path: Path, row: list[str]) -> tuple[list[str], dict[str, str | None]]:
    names, units, problems = [], {}, []
    for k, cell in enumerate(row, start=1):
        m = _HEADER_CELL.match(cell)
        name, unit = (m.group(1), m.group(2)) if m else (cell, None)
        if k == 1:
            if name != "time" or unit not in (None, "s"):
                raise ComparisonError(
                    f"{path}:1: the first column must be 'time' (in s), got {cell!r}"
                )
            continue
        try:
            check_channel_name(name)
        except ResultError as err:
            problems.append(f"column {k}: {err}")
            continue
        if name in units:
            problems.append(f"column {k}: {name!r} repeats column {names.index(name) + 2}")
            continue
        names.append(name)
        units[name] = unit.strip() if unit is not None and unit.strip() else None
    if problems:
        raise ComparisonError(f"{path}:1: " + "; ".join(problems))
    return names, units


def _hinted(names: Iterable[str], pool: Iterable[str]) -> str:
    """``'a' (did you mean b, c); 'd' (no close match)``."""
    pool = list(pool)
    parts = []
    for n in names:
        near = close_matches(n, pool, n=3)
        parts.append(f"{n!r} ({'did you mean ' + ', '.join(near) if near else 'no close match'})")
    return "; ".join(parts)


def read_measurement(path: str | Path, known: Iterable[str] | None = None) -> Measurement:
    """Read a measurement CSV (module docstring). With ``known`` (the result's channel
    names), every column must be one of them: an error lists those that are not, with the
    close matches. Errors name the file and the line (and column) at fault."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as err:
        raise ComparisonError(
            f"{path}: cannot read: {getattr(err, 'strerror', None) or err}"
        ) from None
    lines = [
        (n, row)
        for n, row in enumerate(csv.reader(io.StringIO(text)), start=1)
        if row and any(c.strip() for c in row)
    ]
    if not lines:
        raise ComparisonError(f"{path}: empty file (expected a header line starting with time)")
    names, units = _header(path, lines[0][1])
    if known is not None:
        known = list(known)
        unknown = [n for n in names if n not in known]
        if unknown:
            raise ComparisonError(
                f"{path}:1: column(s) not among the result's channels: {_hinted(unknown, known)}"
            )
    rows = lines[1:]
    if len(rows) < 2:
        raise ComparisonError(f"{path}: expected two or more rows of samples, got {len(rows)}")
    width = len(names) + 1
    for n, row in rows:
        if len(row) != width:
            raise ComparisonError(f"{path}:{n}: expected {width} values, got {len(row)}")
    columns = ["time", *names]
    try:
        data = np.array([row for _, row in rows], dtype=float)
    except ValueError:
        for n, row in rows:
            for k, cell in enumerate(row):
                try:
                    float(cell)
                except ValueError:
                    raise ComparisonError(
                        f"{path}:{n}: column {columns[k]}: not a number: {cell!r}"
                    ) from None
        raise
    bad = np.argwhere(~np.isfinite(data))
    if bad.size:
        r, k = bad[0]
        raise ComparisonError(
            f"{path}:{rows[r][0]}: column {columns[k]}: not finite: {rows[r][1][k]!r}"
        )
    time = data[:, 0]
    steps = np.diff(time)
    if np.any(steps <= 0.0):
        i = int(np.argmax(steps <= 0.0)) + 1
        raise ComparisonError(
            f"{path}:{rows[i][0]}: time must increase strictly: "
            f"{float(time[i])!r} s follows {float(time[i - 1])!r} s"
        )
    return Measurement(path, time, {n: data[:, k + 1] for k, n in enumerate(names)}, units)


@dataclass(frozen=True)
class ChannelComparison:
    """Error metrics of one channel (module docstring), in ``unit``."""

    unit: str
    rms_error: float
    max_abs_error: float
    peak_measured: float
    peak_simulated: float
    peak_error: float
    relative_peak_error: float
    correlation: float
    time_shift: float


@dataclass(frozen=True)
class Comparison:
    """Both signals per channel on the common time base (filtered, normalised as asked) and
    their error metrics."""

    source: str
    time: np.ndarray
    measured: dict[str, np.ndarray]
    simulated: dict[str, np.ndarray]
    metrics: dict[str, ChannelComparison]
    cutoff_hz: float | None
    normalised: tuple[str, ...]

    def to_dict(self) -> dict:
        """JSON types (NaN as null): settings, time window and metrics per channel."""

        def clean(v):
            return None if isinstance(v, float) and not math.isfinite(v) else v

        return {
            "measurement": self.source,
            "cutoff_hz": self.cutoff_hz,
            "time_window": [float(self.time[0]), float(self.time[-1])],
            "samples": int(self.time.size),
            "normalised": list(self.normalised),
            "channels": {
                n: {k: clean(v) for k, v in asdict(c).items()} for n, c in self.metrics.items()
            },
        }

    def table(self) -> str:
        """The metrics as a fixed-width text table, one channel a line."""
        w = max([len("channel"), *map(len, self.metrics)])
        head = (
            f"{'channel':<{w}} {'unit':>7} {'rms err':>10} {'peak meas':>10} "
            f"{'peak sim':>10} {'rel peak':>9} {'r':>6} {'shift s':>8}"
        )
        lines = [head]
        for n, c in self.metrics.items():
            lines.append(
                f"{n:<{w}} {c.unit:>7} {c.rms_error:10.4g} {c.peak_measured:10.4g} "
                f"{c.peak_simulated:10.4g} {c.relative_peak_error:9.1%} "
                f"{c.correlation:6.3f} {c.time_shift:8.3f}"
            )
        return "\n".join(lines)


def time_shift(
    time: np.ndarray, simulated: np.ndarray, measured: np.ndarray, max_shift_s: float | None = None
) -> float:
    """Delay (s) of ``simulated`` behind ``measured`` (uniform ``time``) at the peak of their
    cross-correlation (mean removed), refined by a parabola through the peak's neighbours.

    Meaningful for transients that return to where they started (a pulse, a lane change);
    for a step that stays, the shrinking overlap of the shifted records pulls it towards 0.
    """
    dt = (time[-1] - time[0]) / (time.size - 1)
    s, m = simulated - simulated.mean(), measured - measured.mean()
    corr = signal.correlate(s, m, mode="full")
    lags = signal.correlation_lags(s.size, m.size, mode="full")
    if max_shift_s is not None:
        keep = np.abs(lags) * dt <= max_shift_s
        corr, lags = corr[keep], lags[keep]
    i = int(np.argmax(corr))
    frac = 0.0
    if 0 < i < corr.size - 1:
        y0, y1, y2 = corr[i - 1], corr[i], corr[i + 1]
        den = y0 - 2.0 * y1 + y2
        frac = 0.5 * (y0 - y2) / den if den != 0.0 else 0.0
    return float((lags[i] + frac) * dt)


def _metrics(time, s, m, unit, max_shift_s) -> ChannelComparison:
    err = s - m
    peak_m, peak_s = float(np.max(np.abs(m))), float(np.max(np.abs(s)))
    with np.errstate(invalid="ignore", divide="ignore"):
        r = float(np.corrcoef(s, m)[0, 1]) if np.std(s) > 0 and np.std(m) > 0 else math.nan
        rel = (peak_s - peak_m) / peak_m if peak_m > 0 else math.nan
    return ChannelComparison(
        unit,
        float(np.sqrt(np.mean(err**2))),
        float(np.max(np.abs(err))),
        peak_m,
        peak_s,
        peak_s - peak_m,
        rel,
        r,
        time_shift(time, s, m, max_shift_s),
    )


def compare(
    result: Result,
    measurement: Measurement,
    *,
    channels: Sequence[str] | None = None,
    cutoff_hz: float | None = DEFAULT_CUTOFF_HZ,
    normalise: Iterable[str] = (),
    reference_window: tuple[float, float] | None = None,
    max_shift_s: float | None = 1.0,
) -> Comparison:
    """Compare a result with a measurement, channel by channel (module docstring).

    ``channels``: the measured columns to compare (default all); ``cutoff_hz=None`` skips the
    filter; ``normalise``: channel names or shell patterns (``*.suspension.*.dz``) of
    displacements to normalise (reference window in s, default the whole common span).
    """
    src = measurement.path
    names = list(measurement.signals) if channels is None else list(channels)
    missing = [n for n in names if n not in measurement.signals]
    if missing:
        raise ComparisonError(f"{src}: column(s) missing: {_hinted(missing, measurement.signals)}")
    absent = [n for n in names if n not in result]
    if absent:
        raise ComparisonError(
            f"{src}: column(s) not among the result's channels: {_hinted(absent, result.channels)}"
        )
    for n in names:
        given = measurement.units[n]
        if given is not None and given != result.unit(n):
            raise ComparisonError(
                f"{src}: column {n} is in [{given}] but the result channel is in [{result.unit(n)}]"
            )
    patterns = list(normalise)
    to_normalise = [n for n in names if any(fnmatch.fnmatchcase(n, p) for p in patterns)]
    t_sim = result.time
    inside = (measurement.time >= t_sim[0]) & (measurement.time <= t_sim[-1])
    time = measurement.time[inside]
    if time.size < MIN_SAMPLES:
        raise ComparisonError(
            f"{src}: only {time.size} measured samples lie within the simulated span "
            f"{t_sim[0]:g}..{t_sim[-1]:g} s (measured {measurement.time[0]:g}.."
            f"{measurement.time[-1]:g} s); need {MIN_SAMPLES} or more"
        )
    measured, simulated, metrics = {}, {}, {}
    for n in names:
        sim = result[n]
        if not np.isfinite(sim[(t_sim >= time[0]) & (t_sim <= time[-1])]).all():
            raise ComparisonError(
                f"{src}: channel {n}: the simulated values are not finite "
                f"within {time[0]:g}..{time[-1]:g} s (run status "
                f"{result.info.status!r}: {result.info.message})"
            )
        pair = [measurement.signals[n][inside], np.interp(time, t_sim, sim)]
        unit = result.unit(n)
        if n in to_normalise:
            pair = [normalise_displacement(time, x, reference_window) for x in pair]
            unit = "1"
        if cutoff_hz is not None:
            try:
                pair = [zero_phase_lowpass(time, x, cutoff_hz) for x in pair]
            except FilterError as err:
                raise ComparisonError(f"{src}: {err}") from None
        measured[n], simulated[n] = pair
        metrics[n] = _metrics(time, pair[1], pair[0], unit, max_shift_s)
    return Comparison(str(src), time, measured, simulated, metrics, cutoff_hz, tuple(to_normalise))


def plot_comparison(
    comparison: Comparison,
    channels: Sequence[str] | None = None,
    *,
    corners: Sequence[str] | None = None,
    title: str = "",
    path: str | Path | None = None,
):
    """Paper-style figure: measured solid, simulated dashed, one panel per channel (stacked),
    or with ``corners`` four channels in a 2×2 grid (front left, front right, rear left,
    rear right). Returns the figure; writes it too when ``path`` is given."""
    import matplotlib.pyplot as plt

    if corners is not None:
        names, shape = list(corners), (2, 2)
        if len(names) != 4:
            raise ComparisonError(
                f"corners: expected four channels (FL, FR, RL, RR), got {len(names)}"
            )
    else:
        names = list(comparison.metrics if channels is None else channels)
        shape = (len(names), 1)
    for n in names:
        if n not in comparison.metrics:
            raise ComparisonError(
                f"plot: channel {n!r} was not compared (compared: {', '.join(comparison.metrics)})"
            )
    size = (10.0, 6.5) if corners is not None else (9.0, 1.2 + 2.0 * len(names))
    fig, axes = plt.subplots(
        *shape, sharex=True, squeeze=False, figsize=size, constrained_layout=True
    )
    t = comparison.time
    for ax, n in zip(axes.flat, names, strict=True):
        ax.plot(t, comparison.measured[n], color="black", lw=1.2, ls="-", label="measured")
        ax.plot(t, comparison.simulated[n], color="tab:red", lw=1.4, ls="--", label="simulated")
        ax.set_title(n, loc="left", fontsize=9)
        norm = "normalised " if n in comparison.normalised else ""
        ax.set_ylabel(f"{norm}[{comparison.metrics[n].unit}]")
        ax.grid(True, alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
        ax.set_xlim(t[0], t[-1])
    axes.flat[0].legend(loc="best", fontsize=8, frameon=False)
    filt = (
        f"zero-phase Butterworth low-pass {comparison.cutoff_hz:g} Hz"
        if comparison.cutoff_hz is not None
        else "unfiltered"
    )
    fig.suptitle(f"{title + ': ' if title else ''}measured vs simulated ({filt})", fontsize=10)
    if path is not None:
        save_figure(fig, path)
    return fig


def compare_files(results: str | Path, measured: str | Path, **options) -> Comparison:
    """:func:`compare` of a Parquet results file with a measurement CSV (``options`` as
    for :func:`compare`)."""
    result = Result.read_parquet(results)
    return compare(result, read_measurement(measured, result.channels), **options)
