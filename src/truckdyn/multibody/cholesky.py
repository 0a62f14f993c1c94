"""Cholesky factorisation and solve of a small symmetric positive-definite matrix, compiled."""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, error_model="numpy", inline="always")
def cholesky(A: np.ndarray, n: int) -> bool:
    """In place: the leading n×n block of the symmetric A (its lower triangle is read) becomes
    its lower Cholesky factor L (A = L Lᵀ), with 1/L_cc stored on the diagonal (no divisions
    in solves). False, with A part-factored, if A is not positive definite."""
    for c in range(n):
        s = A[c, c]
        for k in range(c):
            s -= A[c, k] * A[c, k]
        if not s > 0.0:
            return False
        inv = 1.0 / np.sqrt(s)
        A[c, c] = inv
        for r in range(c + 1, n):
            s = A[r, c]
            for k in range(c):
                s -= A[r, k] * A[c, k]
            A[r, c] = s * inv
    return True


@njit(cache=True, error_model="numpy", inline="always")
def cholesky_solve(L: np.ndarray, n: int, x: np.ndarray) -> None:
    """In place: x ← (L Lᵀ)⁻¹ x for a factor from :func:`cholesky`."""
    for r in range(n):
        s = x[r]
        for k in range(r):
            s -= L[r, k] * x[k]
        x[r] = s * L[r, r]
    for r in range(n - 1, -1, -1):
        s = x[r]
        for k in range(r + 1, n):
            s -= L[k, r] * x[k]
        x[r] = s * L[r, r]


def positive_definite_solve(J: np.ndarray, b: np.ndarray) -> np.ndarray | None:
    """x with J x = b by Cholesky (compiled: LAPACK through NumPy costs more than the whole
    factorisation at these sizes); None if J is not positive definite."""
    L = np.array(J, dtype=float)
    n = L.shape[0]
    if not cholesky(L, n):
        return None
    x = np.array(b, dtype=float)
    cholesky_solve(L, n, x)
    return x
