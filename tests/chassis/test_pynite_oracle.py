"""The beam chassis against PyNite, an independent 3-D frame finite-element code.

A 13.6 m chassis of 28 unequal segments in four sections (each with its own EI_vertical,
EI_lateral and GJ), carried by four elastic supports with different kz, ky and k_roll (two
of them between nodes), loaded by its segment weights, point loads off the nodes with every
component (one at a lateral offset, one above the neutral axis) and a uniform load over part
of its length. PyNite's answers (at its nodes, and its member deflections between them) are
exact for Euler–Bernoulli members, so both models must agree to round-off; the tolerance is
1e-6 of each quantity's largest magnitude. The axis and sign mapping is in
``pynite_chassis.py``.
"""

from __future__ import annotations

import numpy as np
import pytest
from pynite_chassis import build_pynite_chassis

from truckdyn.chassis.beam import BeamChassis
from truckdyn.chassis.values import PointLoad, Support, UniformLoad

pytestmark = pytest.mark.oracle

LENGTH = 13.6  # m
NEUTRAL_AXIS_HEIGHT = 1.1  # m
GRAVITY = 9.81  # m/s²
MASS_PER_LENGTH = 65.0  # kg/m

# section: (x_from in m, EI_vertical N m², EI_lateral N m², GJ N m²/rad)
SECTIONS = (
    (0.0, 1.6e7, 5.0e7, 1.5e5),  # gooseneck
    (2.9, 2.4e7, 6.5e7, 2.2e5),  # main rails
    (8.4, 2.0e7, 6.0e7, 1.8e5),  # over the bogie
    (11.6, 1.2e7, 4.0e7, 1.1e5),  # rear overhang
)

SUPPORTS = (
    Support.of(1.23, kz=8.0e6, ky=5.0e6, k_roll=2.0e6),  # kingpin, between nodes
    Support.of(9.6, kz=3.0e6, ky=1.2e7, k_roll=8.0e5),  # axle 1, on a node
    Support.of(10.91, kz=3.3e6, ky=1.1e7, k_roll=9.0e5),  # axle 2, between nodes
    Support.of(12.2, kz=2.7e6, ky=1.3e7, k_roll=7.0e5),  # axle 3, on a node
)

LOADS = (
    PointLoad(3.333, fz=-42000.0, fy=5000.0, mx=3000.0, my=-8000.0, mz=2500.0),
    PointLoad(7.777, fz=-60000.0, fy=-3000.0, mx=-1500.0, my=4000.0, mz=-6000.0, y=0.3),
    PointLoad(13.05, fy=2000.0, mz=900.0, z=NEUTRAL_AXIS_HEIGHT + 0.3),
    UniformLoad(2.345, 8.765, qz=-9000.0, qy=700.0),
)


def flatbed_like_chassis() -> BeamChassis:
    # 28 unequal segments; nodes at the section breaks and at axles 1 and 3
    nodes = np.unique(
        np.concatenate(
            (
                np.linspace(0.0, 2.9, 6),
                np.linspace(2.9, 8.4, 12),
                np.linspace(8.4, 11.6, 7),
                np.linspace(11.6, LENGTH, 5),
                [9.6, 12.2],
            )
        )
    )
    assert nodes.size - 1 == 28
    on_node = np.isclose(nodes[:, None], [s.x for s in SUPPORTS]).any(axis=0)
    assert on_node.tolist() == [False, True, False, True]
    lengths = np.diff(nodes)
    section = np.searchsorted([s[0] for s in SECTIONS], 0.5 * (nodes[:-1] + nodes[1:])) - 1
    props = np.array([s[1:] for s in SECTIONS])[section]
    return BeamChassis(
        lengths,
        props[:, 0],
        props[:, 1],
        props[:, 2],
        SUPPORTS,
        mass=MASS_PER_LENGTH * lengths,
        neutral_axis_height=NEUTRAL_AXIS_HEIGHT,
    )


@pytest.fixture(scope="module")
def solved():
    chassis = flatbed_like_chassis()
    frame = build_pynite_chassis(chassis, LOADS, gravity=GRAVITY)
    frame.analyze()
    return chassis, frame


def assert_close(name: str, got: np.ndarray, expected: np.ndarray, floor: float) -> None:
    """``got`` within 1e-6 of the largest |expected|, which must exceed ``floor``."""
    scale = np.max(np.abs(expected))
    assert scale > floor, f"{name}: the case must load it noticeably, max = {scale:g}"
    error = np.max(np.abs(got - expected)) / scale
    assert error <= 1e-6, f"{name}: relative error {error:.2e} against PyNite"


def test_nodes_match_pynite(solved):
    chassis, frame = solved
    ours = chassis.solve(LOADS, gravity=GRAVITY, stations=frame.stations)
    for name, expected in frame.deflections().items():
        assert_close(name, getattr(ours, name), expected, 1e-4)


def test_between_nodes_match_pynite(solved):
    chassis, frame = solved
    mids = 0.5 * (frame.stations[:-1] + frame.stations[1:])
    load_ends = [
        x
        for load in LOADS
        for x in ((load.x,) if isinstance(load, PointLoad) else (load.x_start, load.x_end))
    ]
    stations = np.concatenate((mids, load_ends))
    ours = chassis.solve(LOADS, gravity=GRAVITY, stations=stations)
    for name, expected in frame.deflections_between_nodes(stations).items():
        assert_close(name, getattr(ours, name), expected, 1e-4)


def test_support_reactions_match_pynite(solved):
    chassis, frame = solved
    ours = chassis.solve(LOADS, gravity=GRAVITY)
    got = np.array([[r.fz, r.fy, r.mx] for r in ours.support_reactions])
    expected = frame.reactions()
    for column, name in enumerate(("fz", "fy", "mx")):
        assert_close(f"reaction {name}", got[:, column], expected[:, column], 100.0)
