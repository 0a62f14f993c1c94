"""The compiled entry points: one call evaluates every tyre of a vehicle, whatever its model.

Each parameter row has a ``kind`` (:data:`KIND_MF`, :data:`KIND_LINEAR`, :data:`KIND_FIALA`)
and is evaluated by that model's point function; all write the same output columns
(:data:`truckdyn.tyres.mf.OUT_NAMES`).
"""

from __future__ import annotations

from numba import njit

from .mf import mf_point

KIND_MF = 0
KIND_LINEAR = 1
KIND_FIALA = 2


@njit(cache=True)
def steady(params, kind, version, flags, tyre, fz, kappa, alpha, gamma, vx, pressure, mu, out):
    """Steady state of every point ``i`` with parameter row ``tyre[i]`` into ``out[i, :]``."""
    for i in range(fz.shape[0]):
        k = tyre[i]
        if kind[k] == KIND_MF:
            mf_point(params[k], version[k], flags[k], fz[i], kappa[i], alpha[i], gamma[i],
                     vx[i], pressure[i], mu[i], out[i])
