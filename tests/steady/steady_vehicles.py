"""Test vehicle: a two-axle rigid truck built for closed forms: one sprung box, tiny
unsprung masses, equal axles either side of the CG, a tyre file whose vertical stiffness the
test chooses."""

import re
from pathlib import Path

import yaml

from truckdyn.describe.vehicle import shipped_tyres

TRACK = 2.0
CG_HEIGHT = 1.6
ROLL_CENTRE = 0.6
SPRUNG_MASS = 10000.0


def stiff_tyre(folder: Path, stiffness: float) -> str:
    """The CityBus tyre (PAC2002, linear vertical law) with another vertical stiffness."""
    text = (shipped_tyres() / "CityBus_Pac02Tire.tir").read_text(encoding="utf-8")
    text, n = re.subn(r"(?m)^(VERTICAL_STIFFNESS\s*=\s*)\S+", rf"\g<1>{stiffness:.6e}", text)
    assert n == 1
    name = f"stiff_{stiffness:.0e}.tir".replace("+", "")
    (folder / name).write_text(text, encoding="utf-8")
    return name


def truck_file(
    folder: Path,
    *,
    spring: float,
    anti_roll: float,
    tyre_stiffness: float,
    chassis: str = "rigid",
    unsprung: float = 1.0,
    gj: float = 1.0e6,
    bump: float = 1.0,
    table: bool = False,
    cabin: dict | None = None,
    shared: bool = False,
) -> Path:
    """Write the test truck (``table``: the spring as a two-row table of the same rate;
    ``cabin``: a cabin section; ``shared``: air springs with levelling and the rear axle a
    load-sharing tandem at 5.5 and 6.5 m, a lumped chassis split at 6.0 m between them);
    returns the vehicle file."""
    tyre = stiff_tyre(folder, tyre_stiffness)
    law = {"kind": "linear", "rate": spring}
    if table:
        law = {"kind": "table", "table": [[-0.5, -0.5 * spring], [0.5, 0.5 * spring]]}
    suspension = {
        "spring": law,
        "spring_spacing": 1.0,
        "damper": {"kind": "linear", "rate": 1.0e4},
        "damper_spacing": 1.0,
        "bump_stops": {"bump": bump, "rebound": 1.0, "rate": 1.0e6},
        "anti_roll_stiffness": anti_roll,
        "roll_centre_height": ROLL_CENTRE,
    }
    axle = {
        "kind": "trailer",
        "z": 0.5,
        "track": TRACK,
        "tyre": {"file": tyre},
        "unsprung_mass": unsprung,
        "roll_inertia": 1.0,
        "wheel_spin_inertia": 1.0,
        "suspension": suspension,
    }
    ch = {"kind": chassis, "length": 8.0, "neutral_axis_height": 0.9}
    if chassis != "rigid":
        ch |= {
            "EI_vertical": 100 * gj,
            "EI_lateral": 100 * gj,
            "GJ": gj,
            "lumped": {"split_stations": [4.0]},
        }
    data = {
        "schema_version": 1,
        "name": "test_truck",
        "units": [
            {
                "name": "truck",
                "kind": "rigid_truck",
                "chassis": ch,
                "masses": [
                    {
                        "name": "body",
                        "mass": SPRUNG_MASS,
                        "cg": [4.0, 0.0, CG_HEIGHT],
                        "inertia": [1.0e4, 1.0e5, 1.0e5],
                    }
                ],
                "axles": [{"name": "front", "x": 2.0, **axle}, {"name": "rear", "x": 6.0, **axle}],
            }
        ],
    }
    if cabin is not None:
        data["units"][0]["cabin"] = cabin
    if shared:
        suspension["levelling"] = {"time_constant": 7.5}
        unit = data["units"][0]
        unit["axles"][1:] = [
            {"name": "rear", "x": 5.5, **axle},
            {"name": "rear2", "x": 6.5, **axle},
        ]
        unit["axle_groups"] = [{"name": "tandem", "axles": ["rear", "rear2"]}]
        if chassis == "lumped":
            ch["lumped"] = {"split_stations": [6.0]}
    path = folder / "truck.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path


def cabin(
    *,
    mass: float,
    height: float,
    corner_rate: float,
    half_spacing: float,
    roll_stiffness: float,
    lateral_rate: float = 1.0e10,
    bump: float = 1.0,
) -> dict:
    """A cabin section: mounted at station 0.5, 1.2 m up, its CG ``height`` above the mounts
    midway between the front and rear corner pairs (at 0 and 1.6 m behind the mount), four
    corners of ``corner_rate`` at ±``half_spacing``, front pivots of ``lateral_rate`` (in y
    and x) and rear lateral links of ``lateral_rate``, all at the mounts' height."""
    corner = {
        "y": half_spacing,
        "spring": {"kind": "linear", "rate": corner_rate},
        "damper": {"kind": "linear", "rate": 1.0e3},
        "bump_stops": {"bump": bump, "rebound": bump, "rate": 1.0e6},
    }
    return {
        "mount": [0.5, 0.0, 1.2],
        "mass": mass,
        "cg": [0.8, 0.0, height],
        "inertia": [1000.0, 1000.0, 1000.0],
        "front": {"x": 0.0, **corner},
        "rear": {"x": 1.6, **corner},
        "front_pivots": {"longitudinal": lateral_rate, "lateral": lateral_rate, "damping": 1.0e3},
        "rear_lateral": {"rate": lateral_rate, "damping": 1.0e3},
        "roll_stiffness": roll_stiffness,
    }
