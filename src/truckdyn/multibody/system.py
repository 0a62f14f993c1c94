"""What the equilibrium finder and the linearisation need of a dynamic system: its joint
accelerations and its static imbalance as functions of the tree's coordinates.

:class:`TreeDynamics` is the plain tree (gravity, its joint springs and bushings, constant
loads). A vehicle adds its own force elements (suspensions, tyres) by offering the same two
methods, so :func:`~.equilibrium.static_equilibrium` and :func:`~.modes.linearise` serve both.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from .dynamics import forward_dynamics_kernel
from .equilibrium_kernel import static_residual
from .model import Model


class Dynamics(Protocol):
    """A system on a tree ``model``: ``accelerations(q, v, out)`` writes the joint
    accelerations (nv) [m/s², rad/s²]; ``residual(q, out)`` writes the generalised-force
    imbalance at rest (nv) [N, N·m], zero at an equilibrium."""

    model: Model

    def accelerations(self, q: np.ndarray, v: np.ndarray, out: np.ndarray) -> None: ...

    def residual(self, q: np.ndarray, out: np.ndarray) -> None: ...


class TreeDynamics:
    """The tree alone under gravity, its force elements, generalised forces ``tau`` and
    external wrenches ``fext`` (held constant)."""

    def __init__(self, model: Model, tau: object | None = None, fext: object | None = None):
        self.model = model
        self._m, self._d = model.arrays, model.new_data()
        self._tau, self._fext = model.check_tau(tau), model.check_fext(fext)

    def accelerations(self, q: np.ndarray, v: np.ndarray, out: np.ndarray) -> None:
        forward_dynamics_kernel(self._m, self._d, q, v, self._tau, self._fext, out)

    def residual(self, q: np.ndarray, out: np.ndarray) -> None:
        static_residual(self._m, self._d, q, self._tau, self._fext, out)
