"""Zero-phase Butterworth low-pass: against SciPy's own filtfilt, the closed-form magnitude
of forward-backward filtering, and a sine that must pass without delay."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import signal

from truckdyn.analysis.filters import (
    FilterError,
    filtfilt_gain,
    lowpass_result,
    sampling_rate,
    zero_phase_lowpass,
)
from truckdyn.io.result import Result

FS = 1000.0
T = np.arange(0.0, 4.0, 1.0 / FS)


def sine_fit(t: np.ndarray, y: np.ndarray, f: float) -> tuple[float, float]:
    """Amplitude and phase (rad) of the f-Hz component of y, by least squares."""
    basis = np.column_stack([np.sin(2 * np.pi * f * t), np.cos(2 * np.pi * f * t), np.ones_like(t)])
    (s, c, _), *_ = np.linalg.lstsq(basis, y, rcond=None)
    return float(np.hypot(s, c)), float(np.arctan2(c, s))


def test_matches_scipy_filtfilt_on_noise():
    x = np.random.default_rng(3).normal(size=(3, T.size))
    b, a = signal.butter(2, 45.0, fs=FS)
    reference = signal.filtfilt(b, a, x, axis=-1)  # transfer-function form, SciPy's own path
    assert np.max(np.abs(zero_phase_lowpass(T, x) - reference)) < 1e-10


@pytest.mark.parametrize("f", [5.0, 30.0, 45.0, 80.0, 150.0])
def test_gain_is_the_squared_butterworth_magnitude(f):
    y = zero_phase_lowpass(T, np.sin(2 * np.pi * f * T), 45.0)
    middle = slice(T.size // 4, 3 * T.size // 4)  # away from the end transients
    gain, _ = sine_fit(T[middle], y[middle], f)
    expected = filtfilt_gain(f, 45.0, FS)
    assert gain == pytest.approx(expected, rel=2e-3)
    _, h = signal.sosfreqz(signal.butter(2, 45.0, output="sos", fs=FS), [f], fs=FS)
    assert expected == pytest.approx(abs(h[0]) ** 2, rel=1e-10)  # |H_ff| = |H|²


def test_half_gain_at_the_cutoff_and_fourth_order_roll_off():
    assert filtfilt_gain(45.0, 45.0, FS) == pytest.approx(0.5, abs=1e-15)
    # well above the cutoff (far below Nyquist) the slope is 4th order: ×1e-4 a decade
    ratio = filtfilt_gain(200.0, 20.0, 1e6) / filtfilt_gain(2000.0, 20.0, 1e6)
    assert np.log10(ratio) == pytest.approx(4.0, abs=0.05)


def test_zero_phase_a_sine_passes_without_delay():
    f = 8.0
    x = np.sin(2 * np.pi * f * T + 0.3)
    y = zero_phase_lowpass(T, x, 45.0)
    middle = slice(T.size // 4, 3 * T.size // 4)
    _, phase_in = sine_fit(T[middle], x[middle], f)
    _, phase_out = sine_fit(T[middle], y[middle], f)
    assert abs(phase_out - phase_in) < 1e-6
    # a single causal pass of the same filter does delay it (the check can fail)
    causal = signal.sosfilt(signal.butter(2, 45.0, output="sos", fs=FS), x)
    _, phase_causal = sine_fit(T[middle], causal[middle], f)
    assert phase_in - phase_causal > 0.05


def test_bad_input_is_refused_clearly():
    jitter = T.copy()
    jitter[1000] += 0.2e-3
    with pytest.raises(FilterError, match=r"not uniformly sampled: the step at t = 0\.999"):
        zero_phase_lowpass(jitter, np.zeros(T.size))
    with pytest.raises(FilterError, match=r"below the Nyquist frequency 40 Hz"):
        zero_phase_lowpass(np.arange(80) / 80.0, np.zeros(80), 45.0)
    x = np.zeros(T.size)
    x[-1] = np.nan
    with pytest.raises(FilterError, match="non-finite"):
        zero_phase_lowpass(T, x)
    with pytest.raises(FilterError, match="too short"):
        zero_phase_lowpass(T[:8], np.zeros(8), 45.0)
    with pytest.raises(FilterError, match="expected 4000 samples"):
        zero_phase_lowpass(T, np.zeros(10))
    with pytest.raises(FilterError, match="increase strictly"):
        sampling_rate(np.array([0.0, 1.0, 1.0, 2.0]))
    assert sampling_rate(np.arange(11) * 0.005) == pytest.approx(200.0)


def test_lowpass_result_filters_the_named_channels_only():
    rng = np.random.default_rng(0)
    r = Result(
        T,
        {"a.x": rng.normal(size=T.size), "a.y": rng.normal(size=T.size)},
        {"a.x": "m", "a.y": "m"},
    )
    f = lowpass_result(r, 20.0, ["a.x"])
    assert np.array_equal(f["a.y"], r["a.y"])
    assert np.allclose(f["a.x"], zero_phase_lowpass(T, r["a.x"], 20.0))
    assert f.units == r.units
