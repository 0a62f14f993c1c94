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

Measured (halved / steady − 1, a_y 0.1 / 0.2 / 0.3 g): 4x2 trailer front end +2.4 / +1.3 /
+0.6 %, the supports' mean (the frame body) +1.0 / +0.3 / 0.0 %, rear end −1.3 / −0.5 /
−0.7 %, twist front − rear +11.8 / +7.4 / +6.4 % (0.92 against 0.82°, 1.25 / 1.16°, 1.51 /
1.42°), the tractor +3.3 / +1.6 / +0.8 %; SRT (left ramp) 0.3818 g, steady 0.3820 g.
Flatbed (a_y 0.1 / 0.2 g; its SRT is 0.31 g): front +2.9 / +1.4 %, supports +1.2 / +0.4 %,
rear −3.5 / −2.8 %, twist −10.3 / −6.4 % (−2.05 against −2.28°, −4.77 / −5.09°); SRT
0.3209 g, steady 0.3137 g. With GJ 10⁹ the 4x2's rolls agree within 0.6 % and its SRT to
0.0002 g: what is left is in the twist, open (the ramp shares the lateral forces by the
axles' slip, the steady model by the loads; the twist's gap is nearly constant on the 4x2,
0.07–0.1°). The tolerances are those gaps with a margin; before, the twist was 25–34 %
apart and the rear-end roll 9–10 %. Angles in rad.
"""

import numpy as np
import pytest
from test_steady_vs_dynamic import TRAILER_AXLES, _ramp, trailer_ay

from truckdyn.analysis.metrics import load_transfer_ratio, static_rollover_threshold_from_ramp
from truckdyn.constants import G
from truckdyn.describe.vehicle import load_vehicle, shipped_vehicle, with_chassis
from truckdyn.run import prepare
from truckdyn.steady.model import SteadyModel, steady_state
from truckdyn.steady.rollover import rollover_threshold

FRAME = ("trailer.frame.front_roll", "trailer.chassis.cg.roll", "trailer.frame.rear_roll",
         "trailer.frame.twist", "tractor.chassis.cg.roll")


@pytest.fixture(scope="module", params=["tractor_semitrailer_4x2", "flatbed"])
def ramps(request):
    c = with_chassis(load_vehicle(shipped_vehicle(request.param)),
                     {"tractor": "rigid", "trailer": "beam"})
    vm = prepare(c)
    left, _ = _ramp(vm, [], 1.0)
    right, _ = _ramp(vm, [], -1.0)
    return request.param, c, SteadyModel(c), left, right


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
    name, c, model, left, right = ramps
    if name == "flatbed" and ay_g > 0.25:
        pytest.skip("the flatbed's SRT is 0.31 g")
    ay, halved = _halved(left, right, ay_g)
    steady = steady_state(c, ay, model=model)
    u = c.unit("trailer")
    supports = [c.couplings[0].x_towed, float(np.mean([a.x for a in u.axles]))]
    front, rear = steady.roll("trailer", [0.0, u.chassis.length])
    assert halved["trailer.frame.front_roll"] == pytest.approx(front, rel=0.035)
    assert halved["trailer.chassis.cg.roll"] == pytest.approx(
        np.mean(steady.roll("trailer", supports)), rel=0.02)
    assert halved["trailer.frame.rear_roll"] == pytest.approx(rear, rel=0.045)
    assert halved["trailer.frame.twist"] == pytest.approx(steady.unit("trailer").twist,
                                                          rel=0.13)
    assert halved["tractor.chassis.cg.roll"] == pytest.approx(
        steady.roll("tractor", [3.0])[0], rel=0.045)


def test_the_beam_trailer_srt_of_the_ramp_steer_matches_the_steady_model(ramps):
    """Within 0.01 g (the lumped and rigid chassis' bound)."""
    _, c, model, left, _ = ramps
    ltr = load_transfer_ratio([left[f"trailer.{a}.left.fz"] for a in TRAILER_AXLES],
                              [left[f"trailer.{a}.right.fz"] for a in TRAILER_AXLES])
    dynamic = static_rollover_threshold_from_ramp(trailer_ay(left), ltr)
    assert dynamic == pytest.approx(rollover_threshold(c, tilt_table=False, model=model).srt_g,
                                    abs=0.01)
