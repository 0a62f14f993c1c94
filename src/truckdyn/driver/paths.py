"""Paths for the path follower as (x, y) polylines [m] in the world frame (x forward, y left),
from the geometry of the standard manoeuvres. Every generated path starts at the origin heading
+x; the follower extends the first and last segments straight beyond the ends.

Lane-change paths run through the lane centres, straight inside each lane and joined across
each gap by a quintic y = y0 + (y1 − y0)(10ξ³ − 15ξ⁴ + 6ξ⁵) (zero slope and curvature at both
ends, ξ the fraction of the gap).
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import pairwise

import numpy as np

from truckdyn.describe import driver as ds

SPACING = 0.25  # m between path points (chord error on a 12.5 m radius: 0.6 mm)
RUN_OUT = 60.0  # m of straight path after the last lane


@dataclass(frozen=True)
class Lane:
    """A lane of a lane-change course: from ``x_start`` to ``x_end`` between ``y_right`` and
    ``y_left`` (m)."""

    name: str
    x_start: float
    x_end: float
    y_right: float
    y_left: float

    @property
    def centre(self) -> float:
        return 0.5 * (self.y_right + self.y_left)


def _lane(name: str, x0: float, length: float, centre: float, width: float) -> Lane:
    return Lane(name, x0, x0 + length, centre - 0.5 * width, centre + 0.5 * width)


def _aligned(entry: Lane, width: float, on: str) -> float:
    """Centre of a lane of ``width`` lined up with ``entry`` on its centre line or an edge."""
    if on == "centre_lines":
        return entry.centre
    return entry.y_right + 0.5 * width if on == "right_edges" else entry.y_left - 0.5 * width


def iso3888_1_lanes(p: ds.ISO3888_1) -> list[Lane]:
    """The three lanes of ISO 3888-1 (for a change to the left; mirrored for the right)."""
    b = p.vehicle_width
    wa, wb, wc = 1.1 * b + 0.25, 1.2 * b + 0.25, 1.3 * b + 0.25
    a = _lane("A", p.x_start, 15.0, 0.0, wa)
    shifted = Lane("", 0.0, 0.0, a.y_right + p.offset, a.y_left + p.offset)
    yb = _aligned(shifted, wb, p.offset_between)
    lanes = [a, _lane("B", a.x_end + 30.0, 25.0, yb, wb)]
    lanes.append(_lane("C", lanes[1].x_end + 25.0, 15.0, _aligned(a, wc, p.exit_aligned_on), wc))
    return _mirrored(lanes, p.direction)


def iso3888_2_lanes(p: ds.ISO3888_2) -> list[Lane]:
    """The three lanes of ISO 3888-2 (for a change to the left; mirrored for the right)."""
    b = p.vehicle_width
    wa, wb = 1.1 * b + 0.25, b + 1.0
    a = _lane("A", p.x_start, 12.0, 0.0, wa)
    lanes = [a, _lane("B", a.x_end + 13.5, 11.0, a.y_left + 1.0 + 0.5 * wb, wb)]
    c = _aligned(a, p.exit_width, p.exit_aligned_on)
    lanes.append(_lane("C", lanes[1].x_end + 12.5, 12.0, c, p.exit_width))
    return _mirrored(lanes, p.direction)


def _mirrored(lanes: list[Lane], direction: str) -> list[Lane]:
    if direction == "left":
        return lanes
    return [Lane(n.name, n.x_start, n.x_end, -n.y_left, -n.y_right) for n in lanes]


def lane_centre_path(lanes: list[Lane]) -> np.ndarray:
    """The path through the lane centres: (N, 2)."""
    x = np.arange(0.0, lanes[-1].x_end + RUN_OUT + SPACING, SPACING)
    y = np.full_like(x, lanes[0].centre)
    for a, b in pairwise(lanes):
        xi = np.clip((x - a.x_end) / (b.x_start - a.x_end), 0.0, 1.0)
        y += (b.centre - a.centre) * xi**3 * (10.0 - 15.0 * xi + 6.0 * xi**2)
    return np.column_stack([x, y])


def sae_j2179_path(p: ds.SAEJ2179) -> np.ndarray:
    """Lateral offset y(x) of a point at constant forward speed whose lateral acceleration is
    A sin(ω t) for one period: y = A/ω (t − sin(ω t)/ω), t = (x − x_start) / speed."""
    w = 2.0 * np.pi * p.frequency
    x_end = p.x_start + p.speed / p.frequency
    x = np.arange(0.0, x_end + RUN_OUT + SPACING, SPACING)
    t = np.clip((x - p.x_start) / p.speed, 0.0, 1.0 / p.frequency)
    y = p.amplitude / w * (t - np.sin(w * t) / w)
    return np.column_stack([x, y if p.direction == "left" else -y])


def _entry_arc(entry: float, radius: float, sweep: float, direction: str) -> np.ndarray:
    """A straight ``entry`` along +x from the origin, then an arc of ``sweep`` rad."""
    side = 1.0 if direction == "left" else -1.0
    straight = np.arange(0.0, entry, SPACING)
    theta = np.linspace(0.0, sweep, max(2, int(np.ceil(radius * sweep / SPACING)) + 1))
    x = np.concatenate([straight, entry + radius * np.sin(theta)])
    y = np.concatenate([0.0 * straight, side * radius * (1.0 - np.cos(theta))])
    return np.column_stack([x, y])


def circle_path(p: ds.Circle) -> np.ndarray:
    """Entry straight, then ``laps`` laps of the circle."""
    return _entry_arc(p.entry_length, p.radius, 2.0 * np.pi * p.laps, p.direction)


def pbs_turn_radius(outer_wheel_radius: float, wheelbase: float, steer_track: float) -> float:
    """Radius of the steer-axle centre's path when its outer wheel runs on
    ``outer_wheel_radius`` in kinematic steady turning (turn centre on the rear-axle line)."""
    rear = np.sqrt(outer_wheel_radius**2 - wheelbase**2) - 0.5 * steer_track
    return float(np.hypot(rear, wheelbase))


def pbs_turn_path(p: ds.PBSTurn90, wheelbase: float, steer_track: float) -> np.ndarray:
    """Entry straight, the 90° arc of the steer-axle centre, exit straight."""
    r = pbs_turn_radius(p.outer_wheel_radius, wheelbase, steer_track)
    arc = _entry_arc(p.entry_length, r, 0.5 * np.pi, p.direction)
    side = 1.0 if p.direction == "left" else -1.0
    run = np.arange(SPACING, p.exit_length + SPACING / 2, SPACING)
    exit_ = np.column_stack([np.full_like(run, arc[-1, 0]), arc[-1, 1] + side * run])
    return np.concatenate([arc, exit_])


def offset_path(points: np.ndarray, offset: float) -> np.ndarray:
    """``points`` moved ``offset`` m to the left of the direction of travel (along the
    vertex normals)."""
    if offset == 0.0:
        return points
    tangent = np.gradient(points, axis=0)
    tangent /= np.linalg.norm(tangent, axis=1)[:, None]
    return points + offset * np.column_stack([-tangent[:, 1], tangent[:, 0]])


def _pbs(p: ds.PBSTurn90, wheelbase: float, steer_track: float | None) -> np.ndarray:
    if steer_track is None:
        raise ValueError("the pbs_turn_90 path needs the steer axle's track (steer_track)")
    return pbs_turn_path(p, wheelbase, steer_track)


#: kind → (spec, wheelbase [m], steer track [m] or None) → polyline (N, 2)
PATH_BUILDERS = {
    "polyline": lambda p, wheelbase, track: np.array(p.points, dtype=float),
    "iso3888_1": lambda p, wheelbase, track: lane_centre_path(iso3888_1_lanes(p)),
    "iso3888_2": lambda p, wheelbase, track: lane_centre_path(iso3888_2_lanes(p)),
    "sae_j2179": lambda p, wheelbase, track: sae_j2179_path(p),
    "circle": lambda p, wheelbase, track: circle_path(p),
    "pbs_turn_90": _pbs,
}
