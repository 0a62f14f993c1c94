"""Left and right: the reference tractor–semitrailer is symmetric about its centre plane
(every tyre on the right is the mirror image of its left twin, :mod:`truckdyn.tyres.model`),
so with no steering it runs straight, and a right turn is the mirror image of the left one.
Before the G275 trailer tyres (TYRESIDE 'UNKNOWN') were mirrored, each gave −894 N at zero
slip on both sides: the trailer ran crabbed at 0.21° and the 80 km/h turns' articulation
differed by a factor two. Also: the trailer axles' rolling resistance (the vehicle file's
C_rr, the tyre file has none) at constant speed."""

import numpy as np
import pytest

from truckdyn.analysis.offtracking import circle_radius
from truckdyn.describe.manoeuvre import Manoeuvre
from truckdyn.describe.vehicle import shipped_vehicle
from truckdyn.run import prepare, simulate
from truckdyn.tyres import load_tyre, radii
from truckdyn.tyres.params import P

V80 = 80 / 3.6  # m/s


def _manoeuvre(duration: float, speed: float, wheel_deg: float) -> Manoeuvre:
    """Constant speed (speed controller), the steering wheel ramped to ``wheel_deg`` in 2 s."""
    return Manoeuvre.model_validate(
        {
            "schema_version": 1,
            "name": "sides",
            "duration": duration,
            "initial_speed": speed,
            "driver": {
                "steering": {
                    "kind": "table",
                    "angle_deg": [[0.0, 0.0], [1.0, 0.0], [3.0, wheel_deg]],
                },
                "pedals": {"kind": "speed_controller", "speed": [[0.0, speed]]},
            },
            "output_rate_hz": 20.0,
        }
    )


@pytest.fixture(scope="module")
def vm():
    return prepare(shipped_vehicle("tractor_semitrailer_4x2"))


@pytest.fixture(scope="module")
def straight(vm):
    """80 km/h, no steering, 500 m."""
    r = simulate(vm, _manoeuvre(500 / V80, V80, 0.0))
    assert r.info.status == "success"
    return r


def test_no_steering_runs_straight(straight):
    """The trailer follows the tractor: no articulation, its last axle on the steer axle's
    path. (The whole vehicle does drift, 0.26 m in 500 m: the drive-line's torque reaction
    rolls the tractor by 1–2 mrad, the load transfer, ±300 N per axle, leaves the mirrored
    ply-steer and conicity of the two sides uneven, ~10 N per axle — not the tyre sides.)"""
    assert np.abs(np.degrees(straight["trailer.articulation"])).max() < 0.01
    offset = straight["trailer.axle3.y"] - np.interp(
        straight["trailer.axle3.x"], straight["tractor.steer.x"], straight["tractor.steer.y"]
    )
    assert np.abs(offset).max() < 0.05


@pytest.fixture(scope="module")
def coasting(vm):
    """From 80 km/h in neutral, no pedals, no steering, 500 m: no drive-line torque."""
    man = Manoeuvre.model_validate(
        {
            "schema_version": 1,
            "name": "coast",
            "duration": 40.0,
            "initial_speed": V80,
            "driver": {"pedals": {"kind": "tables"}, "gear": [[0.0, 0.0]]},
            "stop": {"x_above": 500.0},
            "output_rate_hz": 20.0,
        }
    )
    r = simulate(vm, man)
    assert r["tractor.chassis.cg.x"][-1] - r["tractor.chassis.cg.x"][0] > 490.0
    return r


def test_coasting_without_steering_runs_straight(coasting):
    """With nothing but the tyres and the road to steer it, the mirrored tyres cancel: the
    articulation stays below 0.01° and every axle within 0.05 m of its starting line over
    500 m (before the mirroring the trailer tyres' −894 N each crabbed the trailer at 0.21°;
    with the trailer split at 4.143 and 6.687 m its front span leaned onto the fifth wheel's
    lash, 0.014°)."""
    assert np.abs(np.degrees(coasting["trailer.articulation"])).max() < 0.01
    for axle in ("tractor.steer", "trailer.axle3"):
        y = coasting[f"{axle}.y"]
        assert np.abs(y - y[0]).max() < 0.05, axle


def test_trailer_axles_carry_their_rolling_resistance(vm, straight):
    """At constant speed a free-rolling tyre carries Fx = −C_rr Fz r_l(FNOMIN) / r_l(Fz):
    its spin balanced, Fx r_l = My, My = −C_rr r_l(FNOMIN) Fz (the 37 kN running load
    is 1.6 % above the 30 kN FNOMIN's radius ratio). Within 0.5 %: the radius at speed."""
    steady = straight["time"] > straight["time"][-1] - 5.0
    for a in vm.combination.units[1].axles:
        c_rr = a.tyre.rolling_resistance
        assert c_rr == 0.0055
        tyre = load_tyre(a.tyre.path)
        for side in ("left", "right"):
            fx = straight[f"trailer.{a.name}.{side}.fx"][steady].mean()
            fz = straight[f"trailer.{a.name}.{side}.fz"][steady].mean()
            rl = radii(tyre, [tyre.params[P.FNOMIN], fz])["rl"]
            assert fx == pytest.approx(-c_rr * fz * rl[0] / rl[1], rel=5e-3), (a.name, side)


@pytest.mark.parametrize(
    ("speed", "wheel_deg", "duration"),
    [
        (V80, 15.0, 40.0),  # R ≈ 380 m, 0.13 g
        (1.3889, 200.0, 90.0),  # 5 km/h, R ≈ 25 m: low-speed offtracking
    ],
)
def test_a_right_turn_mirrors_a_left_turn(vm, speed, wheel_deg, duration):
    """The same steering-wheel angle left and right: radius of the steer axle's path,
    articulation and offtracking (that radius less the last axle's) agree within 0.5 %
    (the steady state is reached to better than that: the last quarter of the run)."""
    out = {}
    for sign in (1.0, -1.0):
        r = simulate(vm, _manoeuvre(duration, speed, sign * wheel_deg))
        assert r.info.status == "success"
        tail = r["time"] > 0.75 * duration
        front = circle_radius(r["tractor.steer.x"][tail], r["tractor.steer.y"][tail])
        last = circle_radius(r["trailer.axle3.x"][tail], r["trailer.axle3.y"][tail])
        art = float(r["trailer.articulation"][tail].mean())
        assert np.sign(art) == -sign  # ψ_trailer − ψ_tractor: negative turning left
        out[sign] = np.array([front, abs(art), front - last])
    np.testing.assert_allclose(out[-1.0][:2], out[1.0][:2], rtol=5e-3)
    # at speed the offtracking is −0.18 m, a difference of two 380 m radii: within 5 mm
    # (the drive-line's torque reaction is not mirrored: it rolls the tractor the same way
    # in both turns); at 5 km/h, 1.46 m, within 0.5 %
    np.testing.assert_allclose(
        out[-1.0][2], out[1.0][2], rtol=5e-3, atol=5e-3 if speed > 10.0 else 0.0
    )
