"""Seeded measurement noise and displacement normalisation."""

from __future__ import annotations

import math

import numpy as np
import pytest

from truckdyn.analysis.sensors import (
    REFERENCE_NOISE_RMS,
    add_noise,
    noisy_result,
    normalise_displacement,
    rms_by_unit,
)
from truckdyn.io.result import Result

N = 100_000


def test_same_seed_same_noise_of_the_given_rms():
    clean = {"a.x": np.zeros(N), "a.y": np.ones(N)}
    one, two = add_noise(clean, 0.1, seed=7), add_noise(clean, 0.1, seed=7)
    assert all(np.array_equal(one[k], two[k]) for k in clean)
    other = add_noise(clean, 0.1, seed=8)
    assert not np.array_equal(one["a.x"], other["a.x"])
    for k in clean:
        noise = one[k] - clean[k]
        assert np.sqrt(np.mean(noise**2)) == pytest.approx(0.1, rel=0.02)
        assert abs(noise.mean()) < 5 * 0.1 / math.sqrt(N)
    assert abs(np.corrcoef(one["a.x"], one["a.y"])[0, 1]) < 0.02  # independent channels


def test_a_channels_noise_does_not_depend_on_the_others():
    alone = add_noise({"a.x": np.zeros(100)}, 1.0, seed=3)["a.x"]
    among = add_noise({"b.z": np.zeros(100), "a.x": np.zeros(100)}, 1.0, seed=3)["a.x"]
    assert np.array_equal(alone, among)


def test_noise_per_channel_and_errors():
    clean = {"a.x": np.zeros(10), "a.y": np.zeros(10)}
    out = add_noise(clean, {"a.x": 0.5}, seed=0)
    assert np.array_equal(out["a.y"], clean["a.y"]) and np.any(out["a.x"] != 0)
    with pytest.raises(ValueError, match="unknown signal"):
        add_noise(clean, {"a.z": 0.5}, seed=0)
    with pytest.raises(ValueError, match="non-negative"):
        add_noise(clean, -1.0, seed=0)


def test_reference_levels_by_unit():
    t = np.arange(2000) * 1e-3
    units = {
        "tractor.cabin.front_centre.ay": "m/s^2",
        "tractor.cabin.roll_rate": "rad/s",
        "tractor.axle1.left.dz": "m",
        "tractor.axle1.left.fz": "N",
    }
    assert rms_by_unit(units) == {
        "tractor.cabin.front_centre.ay": 0.1,
        "tractor.cabin.roll_rate": math.radians(0.025),
        "tractor.axle1.left.dz": 1e-3,
    }
    r = Result(t, dict.fromkeys(units, np.zeros(t.size)), units)
    noisy = noisy_result(r, seed=1)
    assert np.array_equal(noisy["tractor.axle1.left.fz"], r["tractor.axle1.left.fz"])
    for name, level in rms_by_unit(units).items():
        assert np.std(noisy[name]) == pytest.approx(level, rel=0.1)
    assert REFERENCE_NOISE_RMS["m"] == 1e-3


def test_normalised_displacement_has_zero_reference_mean_and_unit_range():
    t = np.linspace(0.0, 5.0, 501)
    x = np.where(t > 1.0, 0.04 * np.sin(3.0 * (t - 1.0)) * np.exp(-(t - 1.0)), 0.0)
    n = normalise_displacement(t, x, window=(0.0, 1.0))
    assert np.ptp(n) == pytest.approx(1.0) and np.all(n[t <= 1.0] == 0.0)
    # a sensor with another offset and gain reads the same after normalisation
    assert np.allclose(normalise_displacement(t, 0.3 + 2.5 * x, window=(0.0, 1.0)), n)
    offset_only = normalise_displacement(t, 0.3 + x, window=(0.0, 1.0), scale=None)
    assert np.allclose(offset_only, x)
    whole = normalise_displacement(t, x)
    assert whole.mean() == pytest.approx(0.0, abs=1e-15)
    with pytest.raises(ValueError, match="holds no sample"):
        normalise_displacement(t, x, window=(6.0, 7.0))
    with pytest.raises(ValueError, match="constant signal"):
        normalise_displacement(t, np.ones_like(t))
