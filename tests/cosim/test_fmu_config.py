"""What an FMU is built from, without building one: the payload parameters move the payload
the way they say (checked on the vehicle's weight at rest), and ``truckdyn fmu`` refuses a
bad name or file before building, in one line naming it."""

import pytest
from typer.testing import CliRunner

import truckdyn.cli as cli
from truckdyn.constants import G
from truckdyn.cosim import Cosim
from truckdyn.cosim.fmu import _payload, with_payload
from truckdyn.describe.driver import Driver
from truckdyn.describe.vehicle import load_vehicle, shipped_vehicle

PARKED = Driver.model_validate(
    {"pedals": {"kind": "tables", "brake": [[0.0, 1.0]]}, "gear": [[0.0, 0]]}
)


def _weight(c) -> float:
    """N, the sum of every tyre's load at rest (the start's sample)."""
    cosim = Cosim(c, chassis="rigid", driver=PARKED)
    names = [n for n in cosim.channels() if n.endswith((".left.fz", ".right.fz"))]
    return float(cosim.get(names).sum())


def test_payload_mass_and_cg_height_move_the_payload_alike():
    c = load_vehicle(shipped_vehicle("tractor_semitrailer_4x2"))
    mass, height = _payload(c)
    assert mass > 10_000.0  # kg: the curtain-sider's
    lighter = with_payload(c, 0.5 * mass, height + 0.3)
    assert _payload(lighter) == pytest.approx((0.5 * mass, height + 0.3), rel=1e-12)
    items = [p for u in c.units for p in u.payload]
    moved = [p for u in lighter.units for p in u.payload]
    assert all(b.cg[2] - a.cg[2] == pytest.approx(0.3) for a, b in zip(items, moved, strict=True))
    # the tyres carry the whole weight at rest: half the payload less
    assert _weight(c) - _weight(lighter) == pytest.approx(0.5 * mass * G, rel=2e-3)


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--inputs", "steer"], "--inputs: 'steer' is not an input"),
        (["--inputs", "nope.force"], "--inputs: 'nope.force' is not an input"),
        (["--outputs", "tractor.chassis.cg.nope"], "--outputs: no channel"),
        (["--dt", "0"], "--dt: expected a positive time step"),
    ],
)
def test_the_command_refuses_bad_names_in_one_line(tmp_path, extra, message):
    res = CliRunner().invoke(
        cli.app, ["fmu", "tractor_semitrailer_4x2", "-o", str(tmp_path / "t.fmu"), *extra]
    )
    assert res.exit_code == 2, res.output
    assert message in res.output
    assert not (tmp_path / "t.fmu").exists()
