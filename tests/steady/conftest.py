"""Fixtures of the steady-state tests (vehicles in ``steady_vehicles.py``)."""

import shutil

import pytest
from steady_vehicles import truck_file

from truckdyn.describe.vehicle import load_vehicle


@pytest.fixture
def truck(tmp_path):
    """``truck(**options)`` → the loaded test truck (see :func:`truck_file`)."""

    def make(**options):
        return load_vehicle(truck_file(tmp_path, **options))

    return make


@pytest.fixture
def shipped_copy(tmp_path):
    """A copy of the shipped vehicle folder (to damage files in)."""
    from truckdyn.describe.vehicle import shipped_vehicle

    target = tmp_path / "vehicles"
    shutil.copytree(shipped_vehicle("flatbed").parent, target)
    return target
