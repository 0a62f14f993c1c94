"""Left/right symmetry figures of tractor_semitrailer_4x2 (lumped chassis, default step):

* straight running, no steering, 80 km/h for 500 m: the trailer's articulation at the end
  [deg] and the lateral drift of the front and the last axle [m] (``straight_*``);
* low-speed: the swept-path width of the PBS 90° turn (``pbs_low_speed_turn``, left and
  right) [m] and the steady offtracking on a 25 m circle at 5 km/h (front-axle path radius
  less the last axle's, from the last 25 s) [m];
* 80 km/h on a 500 m circle (path follower, left and right): the steady articulation [deg]
  and the front axle's path radius [m], from the last 10 s.

``python benchmarks/sides.py`` prints one JSON object.
"""

from __future__ import annotations

import json

import numpy as np

from truckdyn.analysis.metrics import swept_path_width
from truckdyn.analysis.offtracking import circle_radius
from truckdyn.analysis.pbs import _wheel_paths
from truckdyn.describe.manoeuvre import Manoeuvre
from truckdyn.describe.vehicle import shipped_vehicle
from truckdyn.run import prepare, simulate

V80 = 80 / 3.6


def _manoeuvre(duration: float, speed: float, steering: dict) -> Manoeuvre:
    return Manoeuvre.model_validate(
        {
            "schema_version": 1,
            "name": "sides",
            "duration": duration,
            "initial_speed": speed,
            "driver": {
                "steering": steering,
                "pedals": {"kind": "speed_controller", "speed": [[0.0, speed]]},
            },
            "output_rate_hz": 20.0,
        }
    )


def run() -> dict[str, float]:
    vm = prepare(shipped_vehicle("tractor_semitrailer_4x2"))
    first, last = vm.combination.units[0], vm.combination.units[-1]
    front, rear = f"{first.name}.{first.axles[0].name}", f"{last.name}.{last.axles[-1].name}"
    out: dict[str, float] = {}
    straight = simulate(
        vm, _manoeuvre(500 / V80, V80, {"kind": "table", "angle_deg": [[0.0, 0.0]]})
    )
    out["straight_articulation_deg"] = float(np.degrees(straight["trailer.articulation"][-1]))
    out["straight_front_drift_m"] = float(straight[f"{front}.y"][-1])
    out["straight_last_axle_drift_m"] = float(straight[f"{rear}.y"][-1])
    for d in ("left", "right"):
        turn = simulate(
            vm,
            _manoeuvre(
                52.0,
                1.3889,
                {
                    "kind": "path_follower",
                    "preview_min": 3.0,
                    "path": {
                        "kind": "pbs_turn_90",
                        "outer_wheel_radius": 12.5,
                        "entry_length": 18.288,
                        "exit_length": 32.004,
                        "direction": d,
                    },
                },
            ),
        )
        out[f"lssp_{d}_m"] = swept_path_width(_wheel_paths(turn, vm)).width
        slow = simulate(
            vm,
            _manoeuvre(
                80.0,
                1.3889,
                {
                    "kind": "path_follower",
                    "preview_min": 3.0,
                    "path": {
                        "kind": "circle",
                        "radius": 25.0,
                        "direction": d,
                        "entry_length": 10.0,
                        "laps": 2.0,
                    },
                },
            ),
        )
        tail = slow["time"] > 55.0
        r_front = circle_radius(slow[f"{front}.x"][tail], slow[f"{front}.y"][tail])
        r_last = circle_radius(slow[f"{rear}.x"][tail], slow[f"{rear}.y"][tail])
        out[f"offtracking_25m_{d}_m"] = r_front - r_last
        fast = simulate(
            vm,
            _manoeuvre(
                60.0,
                V80,
                {
                    "kind": "path_follower",
                    "path": {
                        "kind": "circle",
                        "radius": 500.0,
                        "direction": d,
                        "entry_length": 50.0,
                        "laps": 1.0,
                    },
                },
            ),
        )
        tail = fast["time"] > 50.0
        out[f"articulation_80kmh_{d}_deg"] = float(
            np.degrees(fast["trailer.articulation"][tail].mean())
        )
        out[f"radius_80kmh_{d}_m"] = circle_radius(
            fast[f"{front}.x"][tail], fast[f"{front}.y"][tail]
        )
        out[f"offtracking_80kmh_{d}_m"] = out[f"radius_80kmh_{d}_m"] - circle_radius(
            fast[f"{rear}.x"][tail], fast[f"{rear}.y"][tail]
        )
    for key in (
        "lssp_{}_m",
        "offtracking_25m_{}_m",
        "articulation_80kmh_{}_deg",
        "radius_80kmh_{}_m",
        "offtracking_80kmh_{}_m",
    ):
        left, right = abs(out[key.format("left")]), abs(out[key.format("right")])
        out[key.format("left_right").rsplit("_", 1)[0] + "_mismatch"] = abs(left - right) / (
            0.5 * (left + right)
        )
    return out


if __name__ == "__main__":
    print(json.dumps(run(), indent=1))
