"""Road spec → :class:`RoadArrays`: the piecewise-linear profiles of each track merged into
one table (exact: a sum of piecewise-linear functions is piecewise linear on the union of
their breakpoints), the random profile pre-sampled on its grid."""

from __future__ import annotations

import numpy as np

from truckdyn.describe.road import ISO8608Profile, Road
from truckdyn.road.iso8608 import sample_profiles
from truckdyn.road.kernel import RoadArrays, pack_road

TRACKS = ("left", "right")


def _track_table(road: Road, track: str) -> tuple[np.ndarray, np.ndarray]:
    tables = [
        np.array(p.heights(), dtype=float)
        for p in road.profiles
        if p.kind != "iso8608" and p.side in (track, "both")
    ]
    if not tables:
        return np.array([0.0]), np.array([0.0])
    xs = np.unique(np.concatenate([t[:, 0] for t in tables]))
    zs = sum(np.interp(xs, t[:, 0], t[:, 1]) for t in tables)
    return xs, zs


def _random_grid(p: ISO8608Profile) -> tuple[np.ndarray, float, float]:
    rng = np.random.default_rng(p.seed)
    count = 1 if p.tracks == "identical" else 2
    z = sample_profiles(p.psd_n0, p.waviness, tuple(p.band), p.spacing, p.length, rng, count)
    z = np.repeat(z, 2, axis=0) if count == 1 else z
    for j, track in enumerate(TRACKS):
        if p.side not in (track, "both"):
            z[j] = 0.0
    return np.ascontiguousarray(z), p.x_start, p.spacing


def build_road(road: Road) -> RoadArrays:
    """The compiled form of ``road``."""
    random = [p for p in road.profiles if p.kind == "iso8608"]
    grid_z, x0, dx = _random_grid(random[0]) if random else (np.zeros((2, 2)), 0.0, 1.0)
    mu = [np.array(getattr(road.friction, t), dtype=float) for t in TRACKS]
    tables = [_track_table(road, t) for t in TRACKS] + [(m[:, 0], m[:, 1]) for m in mu]
    return pack_road(road.track_y, road.grade, road.crossfall, x0, dx, grid_z, tables)
