"""Piecewise-constant properties along a chassis (EI, GJ, mass per length, CG height): a
number, or a table ``[[x_from, value], ...]`` whose value holds from its station to the next
row's, the last row's to the chassis' end. Stations in m from the front end."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, eq=False)
class Piecewise:
    """``value[i]`` on [``x_from[i]``, ``x_from[i+1]``); ``x_from[0]`` is 0."""

    x_from: np.ndarray
    value: np.ndarray

    @classmethod
    def of(cls, prop: float | list[list[float]] | Piecewise) -> Piecewise:
        """The property of a number or a table (validated where it was read)."""
        if isinstance(prop, Piecewise):
            return prop
        rows = (
            np.asarray(prop, dtype=float).reshape(-1, 2)
            if np.ndim(prop)
            else np.array([[0.0, float(prop)]])
        )
        return cls(rows[:, 0].copy(), rows[:, 1].copy())

    @property
    def breaks(self) -> np.ndarray:
        """The stations where the value changes."""
        return self.x_from[1:]

    def at(self, x) -> np.ndarray:
        """Values at stations ``x`` (at a break, the value that starts there)."""
        return self.value[
            np.searchsorted(self.x_from, np.asarray(x, dtype=float), side="right") - 1
        ]

    def spans(self, a: float, b: float) -> list[tuple[float, float, float]]:
        """(start, end, value) of each constant stretch of [a, b]."""
        ends = np.append(self.x_from[1:], np.inf)
        return [
            (max(a, x0), min(b, x1), float(v))
            for x0, x1, v in zip(self.x_from, ends, self.value, strict=True)
            if min(b, x1) > max(a, x0)
        ]

    def integral_of_inverse(self, a: float, b: float) -> float:
        """∫ dx / value over [a, b] (b < a is the same stretch): for GJ, the twist per unit
        torque [rad/(N m)] of that stretch of frame."""
        a, b = min(a, b), max(a, b)
        return sum((hi - lo) / v for lo, hi, v in self.spans(a, b))
