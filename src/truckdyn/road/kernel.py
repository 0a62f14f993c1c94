"""The compiled road: :class:`RoadArrays` and :func:`road_point` (ground height, slopes and
friction at a world point).

Height z(x, y) = z_R(x) + w(y) (z_L(x) − z_R(x)) + grade · x + crossfall · y with the track
profiles z_L, z_R (sum of a piecewise-linear table and a uniform-grid random profile) and
w(y) = (y + track_y) / (2 track_y) clamped to [0, 1]: linear between the tracks, constant
outside them. The friction scale is the left track's for y ≥ 0, the right track's for y < 0.

All numbers sit in one float64 array: inside a compiled function with branches, every array
taken out of a tuple costs an atomic reference-count increment and decrement per call (about
8 ns each here), more than the look-ups themselves.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

# header of RoadArrays.data
TRACK_Y, GRADE, CROSSFALL, GRID_X0, GRID_DX, GRID_N, GRID_AT, TAB_ROWS = range(8)
TAB_AT = 8  # 5 entries: where the rows of table k start (the fifth: where the last ends)
HEADER = TAB_AT + 5
# the tables
LEFT_Z, RIGHT_Z, LEFT_MU, RIGHT_MU = range(4)


class RoadArrays(NamedTuple):
    """The road's numbers (read-only), in one float64 array ``data``:

    ``data[:HEADER]``: track_y [m], grade, crossfall, grid_x0 [m], grid_dx [m], grid_n,
    grid_at, tab_rows, tab_at[5] (counts and indices stored as floats).
    Random part: the left track's grid_n heights [m] at x = grid_x0 + i · grid_dx from
    ``data[grid_at]``, the right track's right after (zeros when the road has none).
    Tables (``LEFT_Z``, ``RIGHT_Z``: height [m]; ``LEFT_MU``, ``RIGHT_MU``: friction scale):
    table k's x [m] in ``data[tab_at[k]:tab_at[k+1]]``, non-decreasing (strictly for
    heights; a repeated x is a step), each row's value ``tab_rows`` entries further on."""

    data: np.ndarray  # float64[HEADER + 2 grid_n + 2 tab_rows]

    def table(self, k: int) -> tuple[np.ndarray, np.ndarray]:
        """Table ``k``'s rows (x, value), for inspection."""
        d = self.data
        a, b, n = int(d[TAB_AT + k]), int(d[TAB_AT + k + 1]), int(d[TAB_ROWS])
        return d[a:b], d[a + n : b + n]

    def grid(self) -> tuple[float, float, np.ndarray]:
        """The random part: (x0 [m], dx [m], heights [m] shape (2, n): left, right)."""
        d = self.data
        n, at = int(d[GRID_N]), int(d[GRID_AT])
        return d[GRID_X0], d[GRID_DX], d[at : at + 2 * n].reshape(2, n)


def pack_road(
    track_y: float,
    grade: float,
    crossfall: float,
    grid_x0: float,
    grid_dx: float,
    grid_z: np.ndarray,
    tables: list[tuple[np.ndarray, np.ndarray]],
) -> RoadArrays:
    """:class:`RoadArrays` from its parts: ``grid_z`` (2, n ≥ 2) and the four tables in the
    order LEFT_Z, RIGHT_Z, LEFT_MU, RIGHT_MU."""
    n = grid_z.shape[1]
    rows = sum(len(x) for x, _ in tables)
    head = np.zeros(HEADER)
    head[[TRACK_Y, GRADE, CROSSFALL]] = track_y, grade, crossfall
    head[GRID_X0], head[GRID_DX] = grid_x0, grid_dx
    head[GRID_N], head[GRID_AT], head[TAB_ROWS] = n, HEADER, rows
    head[TAB_AT:] = HEADER + 2 * n + np.cumsum([0] + [len(x) for x, _ in tables])
    data = np.concatenate([head, grid_z.ravel(), *[x for x, _ in tables], *[v for _, v in tables]])
    return RoadArrays(np.ascontiguousarray(data, dtype=np.float64))


@njit(cache=True)
def road_point(road: RoadArrays, x: float, y: float):
    """Ground at the world point (x, y) [m]: (z [m], dz/dx, dz/dy, friction scale).

    Allocates nothing; the look-ups are written out here rather than called (a compiled helper
    taking arrays costs tens of ns per call)."""
    d = road.data
    # random part: uniform grid, index by division; end values held outside
    dx = d[GRID_DX]
    n = int(d[GRID_N])
    left = int(d[GRID_AT])
    u = (x - d[GRID_X0]) / dx
    if u <= 0.0:
        zl, zr, sl, sr = d[left], d[left + n], 0.0, 0.0
    elif u >= n - 1:
        zl, zr, sl, sr = d[left + n - 1], d[left + 2 * n - 1], 0.0, 0.0
    else:
        i = int(u)
        a = left + i
        b = a + n
        sl = (d[a + 1] - d[a]) / dx
        sr = (d[b + 1] - d[b]) / dx
        zl = d[a] + sl * (x - d[GRID_X0] - i * dx)
        zr = d[b] + sr * (x - d[GRID_X0] - i * dx)
    # piecewise-linear tables by bisection: left height, right height, the side's friction
    rows = int(d[TAB_ROWS])
    mu = 0.0
    for k in (LEFT_Z, RIGHT_Z, LEFT_MU if y >= 0.0 else RIGHT_MU):
        lo, hi = int(d[TAB_AT + k]), int(d[TAB_AT + k + 1]) - 1
        if x < d[lo]:
            v, dv = d[lo + rows], 0.0
        elif x >= d[hi]:
            v, dv = d[hi + rows], 0.0
        else:
            while hi - lo > 1:  # d[lo] <= x < d[hi]
                mid = (lo + hi) >> 1
                if d[mid] <= x:
                    lo = mid
                else:
                    hi = mid
            dv = (d[hi + rows] - d[lo + rows]) / (d[hi] - d[lo])
            v = d[lo + rows] + dv * (x - d[lo])
        if k == LEFT_Z:
            zl += v
            sl += dv
        elif k == RIGHT_Z:
            zr += v
            sr += dv
        else:
            mu = v
    ty = d[TRACK_Y]
    if y >= ty:
        w, dw = 1.0, 0.0
    elif y <= -ty:
        w, dw = 0.0, 0.0
    else:
        w, dw = (y + ty) / (2.0 * ty), 1.0 / (2.0 * ty)
    z = zr + w * (zl - zr) + d[GRADE] * x + d[CROSSFALL] * y
    dz_dx = sr + w * (sl - sr) + d[GRADE]
    dz_dy = dw * (zl - zr) + d[CROSSFALL]
    return z, dz_dx, dz_dy, mu
