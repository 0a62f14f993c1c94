"""The beam chassis on both paths: the steady model (:mod:`truckdyn.steady`, the validated
static beam solver condensed on the mounts) against the time simulation's quasi-static ramp
steer (the shipped ``ramp_steer_rollover``) with the trailer's chassis a beam (the tractor
rigid), on the 4x2 and on the flatbed. One physics on both: the sections twist about the
neutral axis, the masses' weights and the loads the suspensions (at their roll centres) and
the kingpin carry act at their heights, with the roll feedback of their turned points; in
the simulation the feedback's resultant acts on the frame body too (without it the frame
rolled 3 % less than the steady model's). The left and right ramps are halved at the same
|a_y|: the propshaft torque's roll (the same in both turns, which the steady model lacks)
cancels (see ``test_steady_vs_dynamic.py``).

The roll and twist are compared on the shipped ramp slowed four times (0.5°/s of steering
wheel): at the shipped 2°/s the ramp is not quasi-static for the twist. The gap is a lag in
proportion to the rate, the same at every a_y: on the 4x2 the halved twist exceeds the
steady model's by 0.100 / 0.091 / 0.100° at 0.1 / 0.2 / 0.3 g at the shipped rate, by
0.032 / 0.028 / 0.032° at half of it and by +0.002 / −0.002 / −0.002° at a quarter (with no
fifth-wheel lash the same 0.10°, so not the lash); the tractor's roll gap goes 0.064 →
0.037 → 0.023° (0.1 g). The SRT is taken from the shipped ramp.

Measured at a quarter of the rate (halved / steady − 1, a_y 0.1 / 0.2 / 0.3 g): 4x2 trailer
front end +0.72 / +0.38 / +0.01 %, the supports' mean (the frame body) +0.04 / −0.19 /
−0.33 %, rear end +0.91 / +0.53 / +0.04 %, twist front − rear +0.19 / −0.19 / −0.14 %
(0.7623 against 0.7608°), the tractor +1.27 / +0.68 / +0.19 %; SRT (shipped left ramp)
0.3854 g, steady 0.3848 g. Flatbed (a_y 0.1 / 0.2 g; its SRT is 0.31 g): front +0.66 /
+0.24 %, supports −0.03 / −0.25 %, rear −0.95 / −1.54 %, twist −2.59 / −2.99 % (at the
shipped rate −9.7 / −6.1 %, at an eighth −1.6 / −2.6 %: 2–2.5 % of its 2–5° twist is not
the rate and is left open — the ramp shares the tridem's lateral forces by the axles' slip,
the steady model by their loads); SRT 0.319 g, steady 0.315 g. The tolerances are those
gaps with a margin of the rate's remainder; before the beam had one roll physics, the twist
was 25–34 % apart and the rear-end roll 9–10 %. Angles in rad.
"""

import numpy as np
import pytest
from test_steady_vs_dynamic import TRAILER_AXLES, _ramp, trailer_ay

from truckdyn.analysis.metrics import load_transfer_ratio, static_rollover_threshold_from_ramp
from truckdyn.constants import G
from truckdyn.describe.manoeuvre import find_manoeuvre, load_manoeuvre
from truckdyn.describe.vehicle import load_vehicle, shipped_vehicle, with_chassis
from truckdyn.run import prepare, simulate
from truckdyn.steady.rollover import rollover_threshold
from truckdyn.steady.solve import steady_state
from truckdyn.steady.vehicle import SteadyVehicle

FRAME = (
    "trailer.frame.front_roll",
    "trailer.chassis.cg.roll",
    "trailer.frame.rear_roll",
    "trailer.frame.twist",
    "tractor.chassis.cg.roll",
)


SLOWER = 4.0
"""The roll and twist comparison's ramp is the shipped one this many times slower."""
TWIST_TOL = {"tractor_semitrailer_4x2": 0.01, "flatbed": 0.035}


def _slow_ramp(vm, sign: float):
    """The shipped ramp steer, :data:`SLOWER` times slower, to the left (``sign`` 1) or
    right."""
    man = load_manoeuvre(find_manoeuvre("ramp_steer_rollover"))
    steering = man.driver.steering.model_copy(
        update={"angle_deg": [[SLOWER * t, sign * a] for t, a in man.driver.steering.angle_deg]}
    )
    man = man.model_copy(
        update={
            "duration": SLOWER * man.duration,
            "driver": man.driver.model_copy(update={"steering": steering}),
        }
    )
    return simulate(vm, man, output_rate_hz=20.0)


@pytest.fixture(scope="module", params=["tractor_semitrailer_4x2", "flatbed"])
def ramps(request):
    c = with_chassis(
        load_vehicle(shipped_vehicle(request.param)), {"tractor": "rigid", "trailer": "beam"}
    )
    # the run's deformation tolerance below the 1 % asked of the twist (0.013° at 0.1 g on
    # the 4x2): 1e-4° and 0.01 mm, where the default 0.01° is most of that twist
    units = [
        u.model_copy(
            update={
                "chassis": u.chassis.model_copy(
                    update={
                        "beam": u.chassis.beam.model_copy(
                            update={"twist_tol_deg": 1e-4, "deflection_tol": 1e-5}
                        )
                    }
                )
            }
        )
        if u.name == "trailer"
        else u
        for u in c.units
    ]
    c = c.model_copy(update={"units": units})
    vm = prepare(c)
    shipped, _ = _ramp(vm, [], 1.0)
    return request.param, c, SteadyVehicle(c), _slow_ramp(vm, 1.0), _slow_ramp(vm, -1.0), shipped


def _halved(left, right, ay_g: float):
    """Index of the left ramp's first sample beyond ``ay_g`` and the halved outputs there."""
    ay, ay_right = trailer_ay(left), -trailer_ay(right)
    i = int(np.argmax(ay > ay_g * G))
    k = int(np.argmax(ay_right > ay[i]))
    s = (ay[i] - ay_right[k - 1]) / (ay_right[k] - ay_right[k - 1])
    out = {}
    for key in FRAME:
        mirrored = right[key][k - 1] + s * (right[key][k] - right[key][k - 1])
        out[key] = 0.5 * (left[key][i] - mirrored)
    return ay[i], out


@pytest.mark.parametrize("ay_g", [0.1, 0.2, 0.3])
def test_the_beam_trailer_rolls_and_twists_as_the_steady_model_says(ramps, ay_g):
    name, c, vehicle, left, right, _ = ramps
    if name == "flatbed" and ay_g > 0.25:
        pytest.skip("the flatbed's SRT is 0.31 g")
    ay, halved = _halved(left, right, ay_g)
    steady = steady_state(c, ay, compiled=vehicle)
    u = c.unit("trailer")
    supports = [c.couplings[0].x_towed, float(np.mean([a.x for a in u.axles]))]
    front, rear = steady.roll("trailer", [0.0, u.chassis.length])
    assert halved["trailer.frame.front_roll"] == pytest.approx(front, rel=0.02)
    assert halved["trailer.chassis.cg.roll"] == pytest.approx(
        np.mean(steady.roll("trailer", supports)), rel=0.02
    )
    assert halved["trailer.frame.rear_roll"] == pytest.approx(rear, rel=0.02)
    assert halved["trailer.frame.twist"] == pytest.approx(
        steady.unit("trailer").twist, rel=TWIST_TOL[name]
    )
    assert halved["tractor.chassis.cg.roll"] == pytest.approx(
        steady.roll("tractor", [3.0])[0], rel=0.02
    )


def test_the_beam_trailer_srt_of_the_ramp_steer_matches_the_steady_model(ramps):
    """Within 0.01 g (the lumped and rigid chassis' bound)."""
    _, c, vehicle, _, _, left = ramps
    ltr = load_transfer_ratio(
        [left[f"trailer.{a}.left.fz"] for a in TRAILER_AXLES],
        [left[f"trailer.{a}.right.fz"] for a in TRAILER_AXLES],
    )
    dynamic = static_rollover_threshold_from_ramp(trailer_ay(left), ltr)
    assert dynamic == pytest.approx(
        rollover_threshold(c, tilt_table=False, compiled=vehicle).srt_g, abs=0.01
    )
