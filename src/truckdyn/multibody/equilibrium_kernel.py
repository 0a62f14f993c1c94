"""Compiled static imbalance of a tree (used by :mod:`.system` and by vehicle systems)."""

from __future__ import annotations

import numpy as np
from numba import njit

from .dynamics import element_forces, kinematics, rnea_passes
from .model import Data, ModelArrays


@njit(cache=True, error_model="numpy")
def static_residual(m: ModelArrays, d: Data, q: np.ndarray, tau: np.ndarray, fext: np.ndarray,
                    out: np.ndarray) -> None:  # fmt: skip
    """Generalised-force imbalance at rest [N, N·m]: gravity minus force elements and loads
    (zero at an equilibrium)."""
    d.qdd[:] = 0.0
    kinematics(m, d, q, d.qdd)
    d.tau[:] = tau
    d.fext[:, :] = fext
    element_forces(m, d, q, d.qdd, d.tau, d.fext)
    rnea_passes(m, d, d.qdd, d.fext, out)
    for a in range(out.shape[0]):
        out[a] -= d.tau[a]
