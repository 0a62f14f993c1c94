"""The beam checked by refinement: a lumped trailer chassis on the beam's own frame data
(:func:`truckdyn.describe.refinement.lumped_of`, spans centred on the kingpin and the axles)
converges to the beam in the steady turn at second order, roll at the mounts and twist
front − rear end (docs/physics.md, lumped against beam).

The lumped chassis is the cell-centred finite-difference form of GJ φ'' = −t: with the
concentrated loads at the span centres its error is O(h²), so cutting every span in three
divides it by about nine. The beam's own discretisation is made negligible beside it: its
roll feedback acts at the centres of pieces of :data:`truckdyn.steady.model.PIECE`
(0.5 m shipped, an O(PIECE²) error of 0.03 % on the 4x2 and 0.2–0.6 % on the flatbed at
0.2 g), refined here to 0.125 m.

Measured (tractor rigid, 0.2 g; largest roll error at the kingpin and axles, twist error):
4x2 6 / 18 / 54 spans 2.39 / 0.25 / 0.026 %, 37.4 / 3.8 / 0.39 % (orders 2.05–2.08);
flatbed 16.1 / 1.79 / 0.11 %, 20.3 / 2.6 / 0.44 % (orders 1.6–2.55). Equal spans (3, 6,
12) converge at first order and not monotonically (4x2 twist 145 / 48 / 30 %): a mount's
offset from its span's centre (scripts/lumped_refinement.py).
"""

import numpy as np
import pytest

import truckdyn.steady.model as steady_model
from truckdyn.constants import G
from truckdyn.describe.refinement import centred_splits, lumped_of, mount_stations
from truckdyn.describe.vehicle import load_vehicle, with_chassis
from truckdyn.steady.model import steady_state

REFINE = (1, 3, 9)


@pytest.fixture(scope="module", params=["tractor_semitrailer_4x2", "flatbed"])
def errors(request):
    piece = steady_model.PIECE
    steady_model.PIECE = 0.125
    try:
        c = with_chassis(load_vehicle(request.param), {"tractor": "rigid"})
        beam = with_chassis(c, {"trailer": "beam"})
        stations = mount_stations(beam, "trailer")
        span = beam.unit("trailer").chassis.length / 3
        ay = 0.2 * G
        ref = steady_state(beam, ay)
        roll, twist = ref.roll("trailer", stations), ref.unit("trailer").twist
        out = []
        for r in REFINE:
            s = steady_state(lumped_of(c, "trailer", span, r), ay)
            out.append(
                (
                    np.max(np.abs(s.roll("trailer", stations) / roll - 1.0)),
                    abs(s.unit("trailer").twist / twist - 1.0),
                )
            )
    finally:
        steady_model.PIECE = piece
    return request.param, np.array(out)


def test_the_lumped_trailer_converges_to_the_beam_at_second_order(errors):
    """Each refinement (spans cut in three) divides the roll and twist errors by 3^p with
    p between 1.5 and 3 (second order: 9; first order, 3, fails); the finest is within
    0.2 % (roll) and 1 % (twist, whose end rolls are the end spans' centres')."""
    _, e = errors
    order = np.log(e[:-1] / e[1:]) / np.log(3.0)
    assert np.all(order > 1.5) and np.all(order < 3.0), order
    assert e[-1, 0] < 0.002 and e[-1, 1] < 0.01, e[-1]


def test_mount_centred_spans():
    """Every mount sits at the centre of its span, and stays there when the spans are cut
    in odd numbers."""
    mounts = [1.6, 7.92, 9.23, 10.54]
    for refine in (1, 3):
        faces = np.array([0.0, *centred_splits(13.6, mounts, 13.6 / 6, refine), 13.6])
        for x in mounts:
            k = np.searchsorted(faces, x) - 1
            assert 0.5 * (faces[k] + faces[k + 1]) == pytest.approx(x, abs=1e-12)
    with pytest.raises(ValueError, match="odd"):
        centred_splits(13.6, mounts, 2.0, 2)
