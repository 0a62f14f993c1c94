"""The flatbed of the study in docs/physics.md (steady-state turning), its payload height
calibrated by scripts/calibrate_flatbed.py: the shipped file gives the study's static
rollover threshold, 0.31 g, and bends by less than the study's 70 mm under its load."""

import pytest

from truckdyn.describe.vehicle import load_vehicle, shipped_vehicle
from truckdyn.steady.calibrate import static_deflection, with_payload_height
from truckdyn.steady.rollover import rollover_threshold


def test_the_calibrated_flatbed_has_the_studys_rollover_threshold_and_deflection():
    c = load_vehicle(shipped_vehicle("flatbed"))
    assert rollover_threshold(c, tilt_table=False).srt_g == pytest.approx(0.31, abs=0.005)
    assert static_deflection(c, "trailer") < 0.070


def test_a_payload_below_its_deck_is_refused():
    c = load_vehicle(shipped_vehicle("flatbed"))
    with pytest.raises(ValueError, match="above the deck"):
        with_payload_height(c, "trailer", 1.2, 1.30)
