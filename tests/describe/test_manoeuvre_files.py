"""Manoeuvre files: every shipped one loads and builds its road and driver; includes; bad input
names the file and the key."""

import shutil

import numpy as np
import pytest

from truckdyn.describe.files import SpecError
from truckdyn.describe.manoeuvre import (
    find_manoeuvre,
    load_manoeuvre,
    manoeuvres_dir,
    shipped_manoeuvre,
    shipped_manoeuvres,
)
from truckdyn.driver import N_OUT, build_driver, driver_step, path_of
from truckdyn.road import build_road, road_point

SHIPPED = [
    "acceleration_first_gear",
    "double_lane_change_60kmh",
    "emergency_braking_60kmh",
    "iso3888_2",
    "obstacle_right",
    "pbs_low_speed_turn",
    "pulse_steer",
    "ramp_steer_rollover",
    "sae_j2179_single_lane_change",
    "steady_circle_iso14792",
]
RATIO, WHEELBASE, TRACK = 20.0, 3.8, 2.05


def test_the_shipped_manoeuvres_are_these():
    assert shipped_manoeuvres() == SHIPPED


@pytest.mark.parametrize("name", SHIPPED)
def test_every_shipped_manoeuvre_loads_and_builds(name):
    m = load_manoeuvre(shipped_manoeuvre(name))
    assert m.name == name and m.duration > 0 and m.description
    road = build_road(m.road)
    assert np.isfinite(road_point(road, 10.0, -1.0)).all()
    drv, state = build_driver(m.driver, RATIO, WHEELBASE, steer_track=TRACK)
    out = np.zeros(N_OUT)
    for step in range(3):
        driver_step(drv, state, step * 1e-3, 1e-3, 0.0, 0.0, 0.0, m.initial_speed, 0.0, out)
    assert np.isfinite(out).all()
    assert 0 <= out[1] <= 1 and 0 <= out[2] <= 1 and 0 <= out[4] <= 1
    if m.driver.pedals.kind == "speed_controller":  # starts at its own target speed
        assert m.driver.pedals.speed[0][1] == pytest.approx(m.initial_speed)


def test_double_lane_change_table_peaks_near_100_deg():
    m = load_manoeuvre(shipped_manoeuvre("double_lane_change_60kmh"))
    table = np.array(m.driver.steering.angle_deg)
    assert 35 <= len(table) <= 45
    assert table[:, 1].max() == pytest.approx(100.0, abs=1.0)
    assert table[:, 1].min() == pytest.approx(-100.0, abs=1.0)
    assert m.initial_speed == pytest.approx(60 / 3.6, rel=1e-4)


def test_obstacle_road_comes_from_its_included_file():
    road = build_road(load_manoeuvre(shipped_manoeuvre("obstacle_right")).road)
    assert road_point(road, 30.75, -1.0)[0] == pytest.approx(0.05)
    assert road_point(road, 30.75, 1.0)[0] == 0.0


def test_standard_paths_of_the_shipped_files():
    sae = load_manoeuvre(shipped_manoeuvre("sae_j2179_single_lane_change")).driver
    assert path_of(sae, WHEELBASE)[-1, 1] == pytest.approx(1.46, abs=0.01)
    circle = path_of(load_manoeuvre(shipped_manoeuvre("steady_circle_iso14792")).driver, 3.8)
    arc = circle[circle[:, 0] > 30.0 + 1e-9]
    assert np.hypot(arc[:, 0] - 30.0, arc[:, 1] - 100.0) == pytest.approx(100.0)


@pytest.fixture
def folder(tmp_path):
    """A writable copy of the shipped manoeuvres."""
    return shutil.copytree(manoeuvres_dir(), tmp_path / "manoeuvres")


def edit(path, old, new):
    text = path.read_text()
    assert old in text, (path.name, old)
    path.write_text(text.replace(old, new, 1))


def test_an_include_can_be_overridden(folder):
    path = folder / "obstacle_right.yaml"
    edit(
        path,
        "road: {include: roads/obstacle_right.yaml}",
        "road: {include: roads/obstacle_right.yaml, grade: 0.02}",
    )
    m = load_manoeuvre(path)
    assert m.road.grade == 0.02 and m.road.profiles[0].height == 0.05


@pytest.mark.parametrize(
    ("file", "old", "new", "message"),
    [
        (
            "pulse_steer.yaml",
            "initial_speed:",
            "initial_speed_kmh:",
            r"pulse_steer\.yaml: initial_speed_kmh: unknown key.*"
            r"keys here are: schema_version, name",
        ),
        (
            "pulse_steer.yaml",
            "angle_deg:",
            "angle:",
            r"driver\.steering\.angle: unknown key \(this angle is given in degrees as angle_deg\)",
        ),
        (
            "pulse_steer.yaml",
            "kind: table",
            "kind: sine",
            r"driver\.steering\.kind: expected kind to be one of: table, path_follower "
            r"\(got 'sine'\)",
        ),
        (
            "iso3888_2.yaml",
            "kind: iso3888_2",
            "kind: iso3888_3",
            r"driver\.steering\.path\.kind: expected kind to be one of: polyline, iso3888_1, "
            r"iso3888_2, sae_j2179, circle, pbs_turn_90",
        ),
        (
            "pulse_steer.yaml",
            "duration: 12.0",
            "duration: -1",
            r"pulse_steer\.yaml: duration: .*greater than 0",
        ),
        (
            "pulse_steer.yaml",
            "duration: 12.0",
            "",
            r"pulse_steer\.yaml: duration: required key is missing",
        ),
        (
            "pulse_steer.yaml",
            "schema_version: 1",
            "schema_version: 2",
            r"schema_version: .*unsupported schema_version 2",
        ),
        (
            "acceleration_first_gear.yaml",
            "gear: [[0.0, 1]]",
            "gear: [[0.0, 1.5]]",
            r"driver\.gear: .*whole numbers from 0 \(neutral\); row 0 has 1.5",
        ),
        (
            "acceleration_first_gear.yaml",
            "gear: [[0.0, 1]]",
            "gear: automatic",
            r"driver\.gear: expected auto or a table",
        ),
        (
            "emergency_braking_60kmh.yaml",
            "[1.2, 0.5]]",
            "[1.2, 1.5]]",
            r"driver\.pedals\.brake: .*within 0\.\.1; row 2 has 1.5",
        ),
        (
            "emergency_braking_60kmh.yaml",
            "[1.0, 0.0], [1.2, 0.5]]",
            "[1.2, 0.0], [1.2, 0.5]]",
            r"driver\.pedals\.brake: .*increase strictly; row 2",
        ),
        (
            "obstacle_right.yaml",
            "stop: {x_above: 80.0}",
            "stop: {min_time: 1.0}",
            r"stop: give at least one of speed_below, speed_above, x_above",
        ),
        (
            "obstacle_right.yaml",
            "roads/obstacle_right.yaml",
            "roads/missing.yaml",
            r"obstacle_right\.yaml: road\.include: included file 'roads/missing.yaml' not found",
        ),
        (
            "roads/obstacle_right.yaml",
            "height: 0.05",
            "height: high",
            r"roads/obstacle_right\.yaml: profiles\[0\]\.height: .*\(included from .*"
            r"obstacle_right\.yaml at road\.include\)",
        ),
        (
            "roads/obstacle_right.yaml",
            "schema_version: 1\n",
            "",
            r"roads/obstacle_right\.yaml: schema_version: required key is missing",
        ),
        (
            "iso3888_2.yaml",
            "preview_time: 0.6",
            "preview_time: 0.6\n    offset_between: centre_lines",
            r"driver\.steering\.offset_between: unknown key",
        ),
    ],
)
def test_bad_manoeuvre_files_name_file_and_key(folder, file, old, new, message):
    edit(folder / file, old, new)
    main = "obstacle_right.yaml" if file.startswith("roads/") else file
    with pytest.raises(SpecError, match=message):
        load_manoeuvre(folder / main)


def test_a_manoeuvre_is_a_file_or_a_shipped_name(folder):
    assert find_manoeuvre("pulse_steer") == shipped_manoeuvre("pulse_steer")
    assert find_manoeuvre(folder / "pulse_steer.yaml") == folder / "pulse_steer.yaml"


def test_unknown_shipped_manoeuvre_lists_the_names():
    with pytest.raises(
        SpecError,
        match=r"unknown manoeuvre 'dlc'; shipped manoeuvres are: "
        r"acceleration_first_gear, double_lane_change_60kmh",
    ):
        shipped_manoeuvre("dlc")
