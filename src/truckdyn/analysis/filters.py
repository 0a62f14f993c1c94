"""Zero-phase low-pass filtering of uniformly sampled signals (docs/validation.md).

The reference validation filtered measured and simulated signals "causally and anti-causally"
with a second-order Butterworth low-pass at 45 Hz: the same digital filter run forward, then
backward over the reversed signal (``scipy.signal.butter`` + ``sosfiltfilt``).

What forward-backward filtering does to the response: the phase cancels exactly (no delay
at any frequency) and the magnitude is applied twice, |H_ff(f)| = |H(f)|². For the digital
Butterworth of order n (bilinear transform, cutoff pre-warped)

    |H_ff(f)| = 1 / (1 + (tan(π f / fs) / tan(π fc / fs))^(2n)),

so order 2 forward-backward falls off like a 4th-order filter (−80 dB/decade far above the
cutoff) and is −6.02 dB (×0.5) at the cutoff itself, not −3.01 dB.
"""

from __future__ import annotations

import numpy as np

DEFAULT_CUTOFF_HZ = 45.0


class FilterError(ValueError):
    """A signal that cannot be filtered as asked (non-uniform time, cutoff too high …)."""


def sampling_rate(time: np.ndarray, rtol: float = 1e-3) -> float:
    """Sampling rate (Hz) of a uniformly sampled time base.

    Every step must be positive and within ``rtol`` (relative) of the mean step, else a
    :class:`FilterError` says where the sampling is not uniform.
    """
    t = np.asarray(time, dtype=float)
    if t.ndim != 1 or t.size < 2:
        raise FilterError(f"time: expected a 1-D array of two or more samples, got shape {t.shape}")
    steps = np.diff(t)
    mean = (t[-1] - t[0]) / (t.size - 1)
    if not np.isfinite(mean) or mean <= 0.0 or np.any(steps <= 0.0):
        raise FilterError("time must be finite and increase strictly")
    worst = int(np.argmax(np.abs(steps - mean)))
    if abs(steps[worst] - mean) > rtol * mean:
        raise FilterError(
            f"time is not uniformly sampled: the step at t = {t[worst]:.6g} s is "
            f"{steps[worst]:.6g} s, the mean step {mean:.6g} s (tolerance {rtol:.0e} "
            f"relative); resample onto a uniform time base first (numpy.interp)"
        )
    return 1.0 / mean


def butterworth_lowpass(cutoff_hz: float, fs: float, order: int = 2) -> np.ndarray:
    """Second-order sections of a digital Butterworth low-pass (``scipy.signal.butter``)."""
    if not 0.0 < cutoff_hz < 0.5 * fs:
        raise FilterError(
            f"cutoff {cutoff_hz:g} Hz must be positive and below the Nyquist "
            f"frequency {0.5 * fs:g} Hz (sampling at {fs:g} Hz)"
        )
    if order < 1:
        raise FilterError(f"filter order must be 1 or more, got {order}")
    from scipy import signal  # here, not at import: scipy.signal takes a second to load

    return signal.butter(order, cutoff_hz, btype="low", output="sos", fs=fs)


def zero_phase_lowpass(
    time: np.ndarray, x: np.ndarray, cutoff_hz: float = DEFAULT_CUTOFF_HZ, *, order: int = 2
) -> np.ndarray:
    """``x`` filtered forward and backward by an order-``order`` Butterworth low-pass.

    ``time`` (s) must be uniformly sampled; ``x`` has the time samples on its last axis
    (one signal, or several stacked: shape (..., len(time))) and must be finite. The
    magnitude response is |H|² of the single pass (see the module docstring): zero phase,
    ×0.5 at ``cutoff_hz``.
    """
    fs = sampling_rate(time)
    sos = butterworth_lowpass(cutoff_hz, fs, order)
    x = np.asarray(x, dtype=float)
    n = np.asarray(time).size
    if x.shape[-1:] != (n,):
        raise FilterError(
            f"signal: expected {n} samples on the last axis (as time), got shape {x.shape}"
        )
    if not np.all(np.isfinite(x)):
        raise FilterError(
            "signal contains non-finite values (NaN or inf): cut the record "
            "to its finite part before filtering"
        )
    padlen = 3 * (2 * len(sos) + 1)
    if n <= padlen:
        raise FilterError(f"signal too short to filter: {n} samples, need more than {padlen}")
    from scipy import signal

    return signal.sosfiltfilt(sos, x, axis=-1, padlen=padlen)


def filtfilt_gain(f_hz: np.ndarray, cutoff_hz: float, fs: float, order: int = 2) -> np.ndarray:
    """Closed-form magnitude of the forward-backward digital Butterworth at ``f_hz``:
    1 / (1 + (tan(π f/fs) / tan(π fc/fs))^(2 order))."""
    ratio = np.tan(np.pi * np.asarray(f_hz, dtype=float) / fs) / np.tan(np.pi * cutoff_hz / fs)
    return 1.0 / (1.0 + ratio ** (2 * order))


def lowpass_result(result, cutoff_hz: float = DEFAULT_CUTOFF_HZ, channels=None, *, order: int = 2):
    """A copy of a :class:`~truckdyn.io.result.Result` with the channels (all, or those
    named) filtered by :func:`zero_phase_lowpass`."""
    names = list(result.channels if channels is None else channels)
    if not names:
        return result
    filtered = zero_phase_lowpass(
        result.time, np.stack([result[n] for n in names]), cutoff_hz, order=order
    )
    return result.with_channels(dict(zip(names, filtered, strict=True)))
