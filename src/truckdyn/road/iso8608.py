"""ISO 8608 random road profiles: displacement PSD and seeded sampling on a uniform grid.

The standard's displacement power spectral density (one-sided, over spatial frequency n in
cycles/m) is Gd(n) = Gd(n0) (n / n0)^-w with n0 = 0.1 cycles/m and waviness w (2 for the
classes). A profile is the sum of cosines at the frequencies k / L of a record of length L,
amplitude sqrt(2 Gd(n_k) Δn) each (so its periodogram is Gd) and a uniformly random phase,
summed by an inverse FFT (the spectral-representation method, Shinozuka & Deodatis 1991).
"""

from __future__ import annotations

import numpy as np

N0 = 0.1  # cycles/m, the reference spatial frequency of ISO 8608


def displacement_psd(n: np.ndarray, gd_n0: float, waviness: float = 2.0) -> np.ndarray:
    """Gd(n) [m³] at spatial frequencies ``n`` [cycles/m]."""
    return gd_n0 * (np.asarray(n, dtype=float) / N0) ** -waviness


def band_variance(gd_n0: float, band: tuple[float, float], waviness: float = 2.0) -> float:
    """∫ Gd(n) dn over ``band`` [m²]: the variance of a profile limited to that band."""
    n1, n2 = band
    if waviness == 1.0:
        return gd_n0 * N0 * np.log(n2 / n1)
    p = 1.0 - waviness
    return gd_n0 * N0**waviness * (n2**p - n1**p) / p


def sample_profiles(
    gd_n0: float,
    waviness: float,
    band: tuple[float, float],
    spacing: float,
    length: float,
    rng: np.random.Generator,
    count: int,
) -> np.ndarray:
    """``count`` independent profiles [m] on the grid 0, spacing, …, ≥ length: shape
    (count, N + 1), periodic (the last sample repeats the first)."""
    n = int(np.ceil(length / spacing / 2.0)) * 2  # even number of intervals
    dn = 1.0 / (n * spacing)
    k = np.arange(n // 2 + 1)
    freq = k * dn
    inside = (freq >= band[0]) & (freq <= band[1]) & (k > 0) & (k < n // 2)
    amplitude = np.zeros(k.size)
    amplitude[inside] = np.sqrt(2.0 * displacement_psd(freq[inside], gd_n0, waviness) * dn)
    phase = rng.uniform(0.0, 2.0 * np.pi, size=(count, k.size))
    z = np.fft.irfft(0.5 * n * amplitude * np.exp(1j * phase), n=n, axis=1)
    return np.concatenate([z, z[:, :1]], axis=1)
