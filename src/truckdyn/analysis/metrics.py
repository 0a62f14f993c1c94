"""Heavy-vehicle performance measures from time histories (plain NumPy arrays in, numbers out).

Definitions follow ``docs/standards.md``, which restates the Australian
Performance-Based Standards (PBS, NTC Standards and Vehicle Assessment Rules, 2008), SAE J2179 /
ISO 14791 (lane change, rearward amplification) and the pulse-steer yaw-damping procedure.
Units SI (m, s, m/s², N); lateral positions are world y (ISO 8855, left positive) with the
vehicle driving along world x at the start; tyre vertical forces are positive in compression.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from truckdyn.constants import G

#: standard gravity (m/s²), for accelerations in g

#: PBS pass levels (NTC 2008 rules, docs/standards.md): the largest value allowed (m) at levels 1..4
PBS_MAX_BY_LEVEL = {
    "hsto": (0.6, 0.8, 1.0, 1.2),
    "lssp": (7.4, 8.7, 10.6, 13.7),
    "tasp": (2.9, 3.0, 3.1, 3.3),
}


class MetricError(ValueError):
    """A measure that cannot be computed from the signals given (too few peaks …)."""


def pbs_level(measure: str, value: float) -> int | None:
    """The best (lowest-numbered, strictest) PBS level 1..4 whose limit ``value`` meets for
    ``hsto``, ``lssp`` or ``tasp`` (m), or None if it meets none."""
    limits = PBS_MAX_BY_LEVEL[measure]
    return next((level for level, limit in enumerate(limits, start=1) if value <= limit), None)


# -- peaks ----------------------------------------------------------------------------------
@dataclass(frozen=True)
class Peaks:
    """Largest and smallest value of a signal and when they occur (s)."""

    max: float
    t_max: float
    min: float
    t_min: float

    @property
    def abs_max(self) -> float:
        """The largest magnitude, max |x|."""
        return max(abs(self.max), abs(self.min))

    @property
    def t_abs_max(self) -> float:
        """When the largest magnitude occurs."""
        return self.t_max if abs(self.max) >= abs(self.min) else self.t_min


def _series(time: np.ndarray, x: np.ndarray, what: str = "signal") -> tuple[np.ndarray, ...]:
    t = np.asarray(time, dtype=float)
    x = np.asarray(x, dtype=float)
    if t.ndim != 1 or x.shape != t.shape:
        raise MetricError(f"{what}: expected a 1-D array shaped like time {t.shape}, got {x.shape}")
    if not np.isfinite(x).any():
        raise MetricError(f"{what}: no finite sample")
    return t, x


def peaks(time: np.ndarray, x: np.ndarray) -> Peaks:
    """Maximum and minimum of ``x`` with their times (non-finite samples ignored)."""
    t, x = _series(time, x)
    x = np.where(np.isfinite(x), x, np.nan)
    i, j = int(np.nanargmax(x)), int(np.nanargmin(x))
    return Peaks(float(x[i]), float(t[i]), float(x[j]), float(t[j]))


# -- load transfer and lift-off -------------------------------------------------------------
def load_transfer_ratio(
    fz_left: np.ndarray | Sequence[np.ndarray], fz_right: np.ndarray | Sequence[np.ndarray]
) -> np.ndarray:
    """Load transfer ratio LTR = (ΣFz_right − ΣFz_left) / (ΣFz_right + ΣFz_left).

    docs/standards.md (closed forms; PBS SRT is read where the rearmost roll-coupled unit's LTR
    reaches 1). One axle: its left and right tyre forces; a unit or a roll-coupled group: a
    sequence of the left and of the right forces of all its axles (summed). +1 when all
    load is on the right wheels (a left turn), −1 on the left; NaN where no load at all.
    """
    left = np.sum(np.atleast_2d(np.asarray(fz_left, dtype=float)), axis=0)
    right = np.sum(np.atleast_2d(np.asarray(fz_right, dtype=float)), axis=0)
    total = right + left
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(total != 0.0, (right - left) / np.where(total != 0.0, total, 1.0), np.nan)


@dataclass(frozen=True)
class LiftOff:
    """The first wheel to lift off and when (s); ``times``: each lifted wheel's first time."""

    wheel: str
    time: float
    times: dict[str, float]


def wheel_lift_off(
    time: np.ndarray, fz: Mapping[str, np.ndarray], threshold: float = 0.0
) -> LiftOff | None:
    """First time a wheel's vertical force falls to ``threshold`` (N, default 0), or None.

    ``fz`` maps a wheel's name to its tyre vertical force history. The time is interpolated
    linearly between the samples around the crossing; a wheel already unloaded at the first
    sample lifted at that time.
    """
    times = {}
    for name, f in fz.items():
        t, f = _series(time, f, f"{name}")
        off = np.flatnonzero(f <= threshold)
        if off.size == 0:
            continue
        i = int(off[0])
        if i == 0:
            times[name] = float(t[0])
        else:
            s = (f[i - 1] - threshold) / (f[i - 1] - f[i])
            times[name] = float(t[i - 1] + s * (t[i] - t[i - 1]))
    if not times:
        return None
    first = min(times, key=times.__getitem__)
    return LiftOff(first, times[first], times)


def static_rollover_threshold_from_ramp(ay: np.ndarray, ltr: np.ndarray, g: float = G) -> float:
    """SRT (g) from a slowly increasing turn: |a_y| / g where |LTR| of the rearmost
    roll-coupled unit first reaches 1 (PBS SRT, docs/standards.md), interpolated; NaN if it never
    does."""
    ay = np.abs(np.asarray(ay, dtype=float))
    ltr = np.abs(np.asarray(ltr, dtype=float))
    hit = np.flatnonzero(ltr >= 1.0)
    if hit.size == 0:
        return math.nan
    i = int(hit[0])
    if i == 0:
        return float(ay[0] / g)
    s = (1.0 - ltr[i - 1]) / (ltr[i] - ltr[i - 1])
    return float((ay[i - 1] + s * (ay[i] - ay[i - 1])) / g)


# -- lane change: rearward amplification, transient offtracking -----------------------------
def roll_coupled_group_acceleration(
    ay_units: Sequence[np.ndarray], masses: Sequence[float], cg_heights: Sequence[float]
) -> np.ndarray:
    """Lateral acceleration of a roll-coupled group of units: Σ m_i h_i a_y,i / Σ m_i h_i
    (PBS, docs/standards.md), m_i the units' masses (kg), h_i their CG heights above ground (m)."""
    a = np.asarray(ay_units, dtype=float)
    if a.ndim != 2 or not len(masses) == len(cg_heights) == a.shape[0]:
        raise MetricError(
            f"expected one acceleration history per unit and one mass and CG "
            f"height each: {a.shape[0] if a.ndim == 2 else a.shape} histories, "
            f"{len(masses)} masses, {len(cg_heights)} heights"
        )
    w = np.asarray(masses, dtype=float) * np.asarray(cg_heights, dtype=float)
    if np.any(w <= 0.0):
        raise MetricError("masses and CG heights must be positive")
    return w @ a / w.sum()


@dataclass(frozen=True)
class RearwardAmplification:
    """RA = peak |a_y| of the rearmost roll-coupled unit ÷ peak |a_y| of the steer axle
    (time domain), the peaks (m/s²) and their times (s); ``valid`` per the run's check."""

    value: float
    peak_rear: float
    peak_steer: float
    time_rear: float
    time_steer: float
    valid: bool
    reason: str


def rearward_amplification(
    time: np.ndarray,
    ay_rear: np.ndarray,
    ay_steer: np.ndarray,
    *,
    min_peak_g: float = 0.15,
    checked: str = "steer",
    g: float = G,
) -> RearwardAmplification:
    """Rearward amplification in the single lane change (PBS RA; SAE J2179, ISO 14791).

    ``ay_rear`` is the rearmost roll-coupled unit's lateral acceleration (for a group of
    units, :func:`roll_coupled_group_acceleration`), ``ay_steer`` the steer axle's. The run
    is valid only if the peak lateral acceleration reaches ``min_peak_g`` (0.15 g,
    docs/standards.md); which signal's peak is checked is ``checked`` = ``"steer"`` (the input
    the manoeuvre sets; default) or ``"rear"``, since the sources read differently. This is
    the time-domain RA, not the frequency-domain gain of a linear model.
    """
    rear, steer = peaks(time, ay_rear), peaks(time, ay_steer)
    if steer.abs_max == 0.0:
        raise MetricError("steer-axle lateral acceleration is zero throughout: no RA")
    if checked not in ("steer", "rear"):
        raise MetricError(f"checked must be 'steer' or 'rear', got {checked!r}")
    peak = steer.abs_max if checked == "steer" else rear.abs_max
    valid = peak >= min_peak_g * g
    reason = (
        f"peak {checked} lateral acceleration {peak / g:.3f} g "
        f"{'reaches' if valid else 'is below'} {min_peak_g:g} g"
    )
    return RearwardAmplification(
        rear.abs_max / steer.abs_max,
        rear.abs_max,
        steer.abs_max,
        rear.t_abs_max,
        steer.t_abs_max,
        bool(valid),
        reason,
    )


def high_speed_transient_offtracking(y_steer: np.ndarray, y_last: np.ndarray) -> float:
    """HSTO (m): overshoot of the last axle's lateral path beyond the steer axle's final
    lateral offset, in the single lane change (PBS HSTO, docs/standards.md).

    ``y_steer`` and ``y_last`` are the lateral positions (world y) of the steer axle's and
    the last axle's centres over the run; the steer axle's final offset is its last sample,
    and its direction (relative to its first sample) says which way is "beyond". 0 when the
    last axle never passes the final offset.
    """
    y_steer = np.asarray(y_steer, dtype=float)
    y_last = np.asarray(y_last, dtype=float)
    final = y_steer[-1]
    direction = math.copysign(1.0, final - y_steer[0])
    if final == y_steer[0]:
        raise MetricError("the steer axle ends where it started: no lane change to measure")
    return max(0.0, float(np.nanmax(direction * (y_last - final))))


# -- low-speed swept path -------------------------------------------------------------------
@dataclass(frozen=True)
class SweptPath:
    """Largest swept width (m), the reference-path point where it occurs (x, y in m), and
    the width at every (resampled) reference point (NaN where no other path crosses its
    normal)."""

    width: float
    at: tuple[float, float]
    widths: np.ndarray


def _by_arc_length(path: np.ndarray, ds: float) -> np.ndarray:
    """The polyline ``path`` resampled at equal steps of about ``ds`` along its length (its
    standstill samples dropped); a single point if it does not move."""
    step = np.hypot(*np.diff(path, axis=0).T)
    path = path[np.concatenate([[True], step > 0.0])]
    s = np.concatenate([[0.0], np.cumsum(step[step > 0.0])])
    if s[-1] == 0.0:
        return path[:1]
    at = np.linspace(0.0, s[-1], max(2, math.ceil(s[-1] / ds) + 1))
    return np.column_stack([np.interp(at, s, path[:, 0]), np.interp(at, s, path[:, 1])])


def swept_path_width(
    paths: Sequence[np.ndarray],
    reference: int = 0,
    max_width: float = 30.0,
    ds: float = 0.05,
    block: int = 256,
) -> SweptPath:
    """Low-speed swept path width (PBS LSSP, docs/standards.md) from point paths in world x, y.

    ``paths`` are the trajectories (arrays of shape (n, 2), m) of the points that bound the
    swept path: outer and inner wheels, body corners. At each point of the reference path
    (``paths[reference]``, e.g. the outer steer wheel's) the width is measured along the
    path's normal: the spread between the outermost and innermost crossing of that normal
    with the paths (for each path, its crossing nearest the reference point, within
    ``max_width`` and moving the same way as the reference, which leaves out the far side
    of a turn; the reference point itself counts). The result is the largest width.
    Every path is first resampled every ``ds`` (m) along its length, so the cost does not
    grow with the sampling rate and standstill samples drop out; a chord of length ds on
    a radius R lies within ds² / (8 R) of the arc (25 µm at 5 cm on 12.5 m).
    """
    pts = [np.asarray(p, dtype=float) for p in paths]
    for i, p in enumerate(pts):
        if p.ndim != 2 or p.shape[1] != 2 or len(p) < 2:
            raise MetricError(f"path {i}: expected an array of shape (n >= 2, 2), got {p.shape}")
    pts = [_by_arc_length(p, ds) for p in pts]
    ref = pts[reference]
    if len(ref) < 2:
        raise MetricError("the reference path does not move")
    tangent = np.gradient(ref, axis=0)
    tangent /= np.hypot(tangent[:, 0], tangent[:, 1])[:, None]
    normal = np.column_stack([-tangent[:, 1], tangent[:, 0]])
    lo = np.zeros(len(ref))
    hi = np.zeros(len(ref))
    crossed = np.zeros(len(ref), bool)
    for k, p in enumerate(pts):
        if k == reference:
            continue
        for s in range(0, len(ref), block):
            sl = slice(s, s + block)
            rel = p[None, :, :] - ref[sl, None, :]
            along = np.einsum("jmk,jk->jm", rel, tangent[sl])
            side = np.einsum("jmk,jk->jm", rel, normal[sl])
            a0, a1 = along[:, :-1], along[:, 1:]
            hit = (a0 <= 0.0) & (a1 >= 0.0) & (a1 > a0)  # crossing forwards
            with np.errstate(divide="ignore", invalid="ignore"):
                f = np.where(hit, a0 / (a0 - a1), 0.0)
            c = side[:, :-1] + f * (side[:, 1:] - side[:, :-1])
            c = np.where(hit & (np.abs(c) <= max_width), c, np.nan)
            ok = ~np.all(np.isnan(c), axis=1)
            rows = np.flatnonzero(ok)
            nearest = c[rows, np.nanargmin(np.abs(c[rows]), axis=1)]
            lo[s + rows] = np.minimum(lo[s + rows], nearest)
            hi[s + rows] = np.maximum(hi[s + rows], nearest)
            crossed[s + rows] = True
    widths = np.where(crossed, hi - lo, np.nan)
    if not crossed.any():
        raise MetricError("no path crosses the reference path's normals within max_width")
    j = int(np.nanargmax(widths))
    return SweptPath(float(widths[j]), (float(ref[j, 0]), float(ref[j, 1])), widths)


# -- yaw damping ----------------------------------------------------------------------------
def zeta_from_half_cycle_ratio(a_bar: float) -> float:
    """ζ = ln Ā / √(π² + ln² Ā), Ā the mean ratio of successive HALF-cycle peak magnitudes
    (docs/standards.md, pulse steer). Do not pass a full-cycle ratio."""
    la = math.log(a_bar)
    return la / math.sqrt(math.pi**2 + la**2)


def zeta_from_full_cycle_ratio(a_bar: float) -> float:
    """ζ = ln Ā / √(4π² + ln² Ā), Ā the mean ratio of peaks one FULL cycle apart
    (docs/standards.md). Applied to a half-cycle ratio it would give about ζ/2."""
    la = math.log(a_bar)
    return la / math.sqrt(4.0 * math.pi**2 + la**2)


@dataclass(frozen=True)
class YawDamping:
    """Damping ratio of a decaying oscillation by both formulas, kept apart: ``zeta_half``
    from successive half-cycle peaks, ``zeta_full`` from peaks one full cycle apart; the
    mean ratios, the peaks used (times in s, values signed) and the run's validity."""

    zeta_half: float
    zeta_full: float
    ratio_half: float
    ratio_full: float
    peak_times: np.ndarray
    peak_values: np.ndarray
    valid: bool
    reason: str


def oscillation_peaks(
    time: np.ndarray, x: np.ndarray, t_start: float | None = None, min_fraction: float = 0.05
) -> tuple[np.ndarray, np.ndarray]:
    """Successive extrema (alternating in sign) of a decaying oscillation about zero.

    From ``t_start`` (default: where |x| is largest, that peak first) on, the largest |x| of
    each lobe (run of one sign); those below ``min_fraction`` of the largest are noise and
    left out, neighbours of one sign keep the larger; each is refined by a least-squares
    parabola through the samples within ±1/6 of the median half-period around it (at least
    its two neighbours), which averages noise out and, every peak of a damped sinusoid
    having the same shape scaled, keeps the peak ratios exact (times in s, values signed).
    """
    t, x = _series(time, x)
    start = int(np.nanargmax(np.abs(x))) if t_start is None else int(np.searchsorted(t, t_start))
    floor = min_fraction * np.nanmax(np.abs(x[start:]))
    # one candidate per lobe (a run of one sign): its largest |x|
    cuts = start + 1 + np.flatnonzero(np.diff(np.signbit(x[start:])))
    idx = []
    for lo, hi in zip([start, *cuts], [*cuts, x.size], strict=True):
        i = lo + int(np.nanargmax(np.abs(x[lo:hi])))
        if abs(x[i]) < floor or i == 0 or i == x.size - 1 or (i == start and t_start is not None):
            continue
        if idx and np.signbit(x[i]) == np.signbit(x[idx[-1]]):
            if abs(x[i]) > abs(x[idx[-1]]):
                idx[-1] = i
            continue
        idx.append(i)
    half = float(np.median(np.diff(t[idx]))) / 6.0 if len(idx) > 1 else 0.0
    times, values = [], []
    for i in idx:
        near = slice(
            int(np.searchsorted(t, t[i] - half)), int(np.searchsorted(t, t[i] + half, "right"))
        )
        if near.stop - near.start < 3:
            near = slice(i - 1, i + 2)
        c2, c1, c0 = np.polyfit(t[near] - t[i], x[near], 2)
        tp = -c1 / (2.0 * c2) if c2 != 0.0 else 0.0
        times.append(t[i] + tp)
        values.append(c0 + c1 * tp + c2 * tp**2)
    return np.array(times), np.array(values)


def yaw_damping(
    time: np.ndarray,
    x: np.ndarray,
    *,
    t_start: float | None = None,
    min_fraction: float = 0.05,
    max_peaks: int | None = None,
    ay: np.ndarray | None = None,
    max_ay: float = 2.0,
) -> YawDamping:
    """Yaw damping coefficient (PBS YDC, docs/standards.md) of the rearmost unit's yaw rate or
    articulation angle ``x`` after a pulse steer, by both formulas.

    Peaks from :func:`oscillation_peaks` (the first ``max_peaks`` of them if given);
    half-cycle: Ā = mean |x_k| / |x_{k+1}|, full-cycle: Ā = mean x_k / x_{k+2}. With ``ay``
    (the run's lateral acceleration, m/s²) the run is valid only if its peak stays below
    ``max_ay`` (2 m/s²).
    """
    times, values = oscillation_peaks(time, x, t_start, min_fraction)
    if max_peaks is not None:
        times, values = times[:max_peaks], values[:max_peaks]
    if len(values) < 3:
        raise MetricError(
            f"yaw damping needs 3 or more successive peaks above "
            f"{min_fraction:g} of the largest, found {len(values)}"
        )
    amps = np.abs(values)
    ratio_half = float(np.mean(amps[:-1] / amps[1:]))
    ratio_full = float(np.mean(amps[:-2] / amps[2:]))
    valid, reason = True, "no lateral acceleration given: validity not checked"
    if ay is not None:
        peak_ay = float(np.nanmax(np.abs(ay)))
        valid = peak_ay < max_ay
        reason = (
            f"peak lateral acceleration {peak_ay:.3g} m/s^2 "
            f"{'stays below' if valid else 'reaches'} {max_ay:g} m/s^2"
        )
    return YawDamping(
        zeta_from_half_cycle_ratio(ratio_half),
        zeta_from_full_cycle_ratio(ratio_full),
        ratio_half,
        ratio_full,
        times,
        values,
        valid,
        reason,
    )
