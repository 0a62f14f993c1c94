"""Sensor post-processing of time histories: measurement noise and displacement
normalisation, as the reference validation (docs/validation.md) treated its signals.

Noise: white Gaussian, zero mean, of a given rms per channel. Each channel draws from its
own stream, seeded by the seed and the channel's name, so a channel's noise is the same
whatever other channels are in the set and whatever their order.

Displacement normalisation: a displacement sensor (suspension travel) reads with an unknown
offset, so displacements are compared as

    x_n(t) = (x(t) − mean of x over a reference window) / scale,

with the reference window the quiet part before the event (default: the whole record) and
``scale`` the peak-to-peak of x (max − min over the record), making x_n dimensionless with a
range of exactly 1. Dividing by the signal's own range also removes any amplitude error;
``scale=None`` keeps the unit and removes only the offset.
"""

from __future__ import annotations

import hashlib
import math
from collections.abc import Mapping

import numpy as np

#: noise rms of the reference measurement by unit (docs/validation.md): about 1 mm on
#: displacements, 0.025 °/s on angular rates, 0.1 m/s² on accelerations
REFERENCE_NOISE_RMS = {"m": 1e-3, "rad/s": math.radians(0.025), "m/s^2": 0.1}


def _stream(seed: int, name: str) -> np.random.Generator:
    key = int.from_bytes(hashlib.sha256(name.encode()).digest()[:8], "little")
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(key,)))


def add_noise(
    signals: Mapping[str, np.ndarray], rms: float | Mapping[str, float], seed: int
) -> dict[str, np.ndarray]:
    """The signals with white Gaussian noise of the given rms added (same seed, same noise).

    ``rms`` is one value for every signal, or a mapping name → rms for the signals to make
    noisy (the others are returned unchanged; a name not among the signals is an error).
    """
    levels = dict.fromkeys(signals, float(rms)) if not isinstance(rms, Mapping) else dict(rms)
    unknown = sorted(set(levels) - set(signals))
    if unknown:
        raise ValueError(f"noise rms given for unknown signal(s): {', '.join(unknown)}")
    out = {}
    for name, x in signals.items():
        x = np.asarray(x, dtype=float)
        level = levels.get(name, 0.0)
        if not (math.isfinite(level) and level >= 0.0):
            raise ValueError(f"{name}: noise rms must be finite and non-negative, got {level}")
        out[name] = x + level * _stream(seed, name).standard_normal(x.shape) if level else x
    return out


def rms_by_unit(
    units: Mapping[str, str], table: Mapping[str, float] = REFERENCE_NOISE_RMS
) -> dict[str, float]:
    """Noise rms for each channel whose unit is in ``table`` (default: the reference
    measurement's levels, :data:`REFERENCE_NOISE_RMS`)."""
    return {name: table[unit] for name, unit in units.items() if unit in table}


def noisy_result(result, rms: float | Mapping[str, float] | None = None, seed: int = 0):
    """A copy of a :class:`~truckdyn.io.result.Result` with noise added; by default at the
    reference measurement's levels for the channels of those units (m, rad/s, m/s^2)."""
    levels = rms_by_unit(result.units) if rms is None else rms
    names = result.channels if not isinstance(levels, Mapping) else list(levels)
    return result.with_channels(add_noise({n: result[n] for n in names}, levels, seed))


def normalise_displacement(
    time: np.ndarray,
    x: np.ndarray,
    window: tuple[float, float] | None = None,
    scale: str | None = "peak_to_peak",
) -> np.ndarray:
    """``(x − mean of x over window) / (max x − min x)``, see the module docstring.

    ``window`` is (t_start, t_end) in s, inclusive (default the whole record);
    ``scale="peak_to_peak"`` or ``None`` (offset removed only, unit kept).
    """
    t = np.asarray(time, dtype=float)
    x = np.asarray(x, dtype=float)
    if x.shape != t.shape:
        raise ValueError(f"signal: expected shape {t.shape} (as time), got {x.shape}")
    inside = np.ones(t.shape, bool) if window is None else (t >= window[0]) & (t <= window[1])
    if not inside.any():
        raise ValueError(
            f"reference window {window} s holds no sample (record {t[0]:g}..{t[-1]:g} s)"
        )
    centred = x - x[inside].mean()
    if scale is None:
        return centred
    if scale != "peak_to_peak":
        raise ValueError(f"scale must be 'peak_to_peak' or None, got {scale!r}")
    span = float(x.max() - x.min())
    if span == 0.0:
        raise ValueError("cannot normalise a constant signal by its peak-to-peak (zero)")
    return centred / span
