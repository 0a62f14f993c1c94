"""Roads: a straight road along world x (ISO 8855, z up) with left/right track height profiles
(tables, trapezium obstacles, ISO 8608 random profiles), grade, crossfall and friction per track.

``load_road(path)`` / :class:`Road` (spec) → ``build_road(road)`` → :class:`RoadArrays`, read by
the compiled ``road_point(road, x, y) -> (z, dz_dx, dz_dy, mu)``.
"""

from truckdyn.describe.road import Road, load_road
from truckdyn.road.build import build_road
from truckdyn.road.kernel import RoadArrays, road_point

__all__ = ["Road", "RoadArrays", "build_road", "load_road", "road_point"]
