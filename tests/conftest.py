"""Helpers shared by the test tiers."""

import numpy as np
import pytest


def _key_paths(node, here=()):
    """Every key path of a parsed YAML tree: () first, then ('a',), ('a', 0), …"""
    yield here
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _key_paths(v, (*here, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _key_paths(v, (*here, i))


@pytest.fixture(scope="session")
def key_paths():
    """The function that lists a YAML tree's key paths (for damaging files at random)."""
    return _key_paths


class Parked:
    """A vehicle standing still in neutral (no pedals, no steering) for ``duration`` s, with
    constant wrenches on some bodies (``{body: (fx, fy, fz, mx, my, mz)}``, world axes, N and
    N m) from the start: the run's states ``t``, ``v`` and struts' outputs as a controller
    sees them at ``rate`` Hz, and the result."""

    def __init__(self, vm, duration: float, wrenches: dict | None = None, rate: float = 100.0):
        from truckdyn.describe.manoeuvre import Manoeuvre
        from truckdyn.run import simulate

        seen = []

        def controller(view):
            seen.append((view.t, view.v.copy(), view.struts.copy()))
            return {"body_wrenches": wrenches} if wrenches else None

        man = Manoeuvre.model_validate(
            {
                "schema_version": 1,
                "name": "parked",
                "duration": duration,
                "initial_speed": 0.0,
                "driver": {"pedals": {"kind": "tables"}, "gear": [[0.0, 0.0]]},
            }
        )
        self.result = simulate(vm, man, controller=controller, controller_rate_hz=rate)
        self.t = np.array([s[0] for s in seen])
        self.v = np.array([s[1] for s in seen])
        self.struts = np.array([s[2] for s in seen])


@pytest.fixture(scope="session")
def parked():
    """:class:`Parked`: runs a vehicle standing still under constant loads."""
    return Parked
