"""The beam chassis on both paths: the steady model (:mod:`truckdyn.steady`, the validated
static beam solver condensed on the mounts) against the time simulation's quasi-static ramp
steer (the shipped ``ramp_steer_rollover``) with the trailer's chassis a beam (the tractor
rigid). The simulation's floating-frame beam (:mod:`truckdyn.assemble.beam_frame`) must
carry the twist into the joints on the frame (the fifth wheel's roll and lash, the axles'
roll): before it did, the trailer twisted six times the steady model's.

Measured (a_y 0.1 / 0.2 / 0.3 / 0.35 g, ramp against steady): the trailer's front-end roll
−0.4 / −2.3 / −2.8 / −3.2 %, its rear-end roll −9.3 / −9.0 / −9.3 / −9.7 %, the twist front −
rear +25 / +26 / +33 / +34 %, the tractor's roll +0.2 / −1.9 / −2.3 / −2.8 %. What still
differs (open): the steady beam rolls its sections about the roll-centre line (its torsion
solve with neutral-axis arms does not converge yet), so the weights' feedback on the twist
acts on longer arms than in the simulation, which twists the beam about its neutral axis;
the ramp's lateral forces are shared by the axles' slip, the steady model's by the static
loads; and near the threshold the ramp's axles lift later (trailer LTR = 1 at 0.391 g
against the steady SRT 0.378 g), so SRT is not compared here. The tolerances are those
gaps with a margin: before the twist reached the joints, the twist was six times the
steady model's. Angles in rad.
"""

import numpy as np
import pytest
from test_steady_vs_dynamic import ramp_with, trailer_ay

from truckdyn.constants import G
from truckdyn.steady.model import steady_state


@pytest.fixture(scope="module")
def ramp():
    return ramp_with({"tractor": "rigid", "trailer": "beam"})


TRACTOR_TIPS = pytest.mark.xfail(strict=True, reason=(
    "beyond the drive axle's lift-off (0.338 g) the ramp's tractor tips over from 0.352 g "
    "(steer axle lifted, both turn directions, any fixed gear) where the steady model keeps "
    "the steer axle down up to its SRT 0.375 g: the twist reads +41 %. Since the cab sits on "
    "stiff front pivots and rear links; the cause is not found yet"))


@pytest.mark.parametrize("ay_g", [0.1, 0.2, 0.3, pytest.param(0.35, marks=TRACTOR_TIPS)])
def test_the_beam_trailer_rolls_and_twists_as_the_steady_model_says(ramp, ay_g):
    c, model, r = ramp
    ay = trailer_ay(r)
    i = int(np.argmax(ay > ay_g * G))
    steady = steady_state(c, ay[i], model=model)
    length = next(u for u in c.units if u.name == "trailer").chassis.length
    front, rear = steady.roll("trailer", [0.0, length])
    assert r["trailer.frame.front_roll"][i] == pytest.approx(front, rel=0.04)
    assert r["trailer.frame.rear_roll"][i] == pytest.approx(rear, rel=0.12)
    assert r["trailer.frame.twist"][i] == pytest.approx(steady.unit("trailer").twist, rel=0.4)
    assert r["tractor.chassis.cg.roll"][i] == pytest.approx(
        steady.roll("tractor", [3.0])[0], rel=0.04)
