"""The reference 4x2 rolled over by a ramp steer, the ISO 3888-2 lane change and a violent
step steer, with each chassis kind: the fifth wheel holds the units together in roll, and
the lumped tractor twists no more than its frame's torsion joint and the torque on it allow.

Bounds from statics, with the static loads: the roll moment the fifth wheel can pass is
what the tractor's tyres can react about the coupling, M ≤ W (t/2 + μ h) (W the tractor's
axle loads, t/2 its widest half track, h the coupling height, μ ≤ the road's friction scale
times the tyres' peak friction, taken as 1 times the scale), so its spring sees at most
lash + M/k; the plate pitches at most to its stops plus M/k. The front span of the lumped
tractor takes at most its steer axle's W_f (t_f/2 + μ h_a) (h_a the joint axis' height)
plus its own masses' weight and lateral inertia, Σ m (1 + μ) g |z − h_a|, so the joint
twists at most that over its stiffness. The checks stop when either unit has rolled past
30°: on its side a unit's tyres no longer bound the coupling's moments.
"""

import math

import numpy as np
import pytest

from truckdyn.assemble.statics import lumped_joint_stiffness
from truckdyn.constants import G
from truckdyn.describe.manoeuvre import Manoeuvre, find_manoeuvre, load_manoeuvre
from truckdyn.describe.vehicle import shipped_vehicle
from truckdyn.multibody import forward_kinematics
from truckdyn.run import loop, prepare
from truckdyn.run.simulation import start_run

TIPPED = math.radians(30.0)
CHUNK = 5  # steps between checks (20 ms)


def _table(name: str, speed: float, angle_deg: list, friction: float = 1.0) -> Manoeuvre:
    duration = angle_deg[-1][0]
    return Manoeuvre.model_validate(
        {
            "schema_version": 1,
            "name": name,
            "duration": duration,
            "initial_speed": speed,
            "road": {"friction": friction},
            "driver": {
                "steering": {"kind": "table", "angle_deg": angle_deg},
                "pedals": {"kind": "speed_controller", "speed": [[0.0, speed]]},
            },
        }
    )


MANOEUVRES = {  # (manoeuvre, its road's friction scale)
    # the shipped ramp's (2 deg/s) at 10 deg/s on its friction 2, to roll over in 10 s, not 40
    "ramp": lambda: (
        _table("ramp_10deg_s", 16.6667, [[0.0, 0.0], [0.5, 0.0], [20.0, 195.0]], 2.0),
        2.0,
    ),
    "iso3888_2": lambda: (load_manoeuvre(find_manoeuvre("iso3888_2")), 1.0),
    "step": lambda: (
        _table("step_200deg_90kmh", 25.0, [[0.0, 0.0], [0.5, 0.0], [0.8, 200.0], [4.0, 200.0]]),
        1.0,
    ),
}


def _roll(R: np.ndarray) -> float:
    return math.atan2(R[2, 1], R[2, 2])


@pytest.mark.parametrize("chassis", ["rigid", "lumped", "beam"])
@pytest.mark.parametrize("manoeuvre", list(MANOEUVRES))
def test_the_fifth_wheel_holds_the_units_together_as_they_roll_over(manoeuvre, chassis):
    vm = prepare(shipped_vehicle("tractor_semitrailer_4x2"), chassis)
    man, mu = MANOEUVRES[manoeuvre]()
    m, c = vm.tree, vm.combination
    cp, tractor = c.couplings[0], c.units[0]
    loads = [a for a in vm.static_loads.axles if a.unit == tractor.name]
    weight = sum(a.fz_left + a.fz_right for a in loads)
    moment = weight * (max(a.track for a in tractor.axles) / 2 + mu * cp.height)
    roll_bound = math.radians(cp.lash_deg) + moment / cp.roll_stiffness
    pitch_bound = math.radians(cp.pitch_limit_deg) + moment / cp.roll_stiffness
    twist_bound, joint = math.inf, None
    if chassis == "lumped":
        joint = m.q_slice(f"{tractor.name}.frame_2").start
        twist_bound = _front_span_moment(vm, mu) / lumped_joint_stiffness(tractor)[0]
    roll = m.q_slice(f"{cp.towed}.fifth_wheel_roll").start
    roll_v = m.v_slice(f"{cp.towed}.fifth_wheel_roll").start
    pitch = m.q_slice(f"{cp.towed}.kingpin").start
    watched = [m.body_index(b) for u in vm.units for b in u.chassis.names]
    run = start_run(vm, man)
    step, status, worst = 0, loop.RUNNING, np.zeros(3)
    while status == loop.RUNNING and step <= run.n_steps:
        status, last, _ = run.advance(step, min(CHUNK, run.n_steps + 1 - step))
        step = last + 1
        k = forward_kinematics(m, run.q, run.v)
        if max(abs(_roll(k.R[i])) for i in watched) > TIPPED:
            break
        spring = run.q[roll] - run.x.beam.joint_twist[roll_v]  # the angle its spring sees
        twist = run.q[joint] if joint is not None else 0.0
        worst = np.maximum(worst, np.abs([spring, run.q[pitch], twist]))
    assert status in (loop.RUNNING, loop.LIFTED)
    assert step * run.dt < man.duration  # it rolled over (or tipped past 30°) in the run
    assert worst[0] <= roll_bound, (
        f"fifth wheel roll {math.degrees(worst[0]):.2f}° > {math.degrees(roll_bound):.2f}°"
    )
    assert worst[1] <= pitch_bound, (
        f"plate pitch {math.degrees(worst[1]):.2f}° > {math.degrees(pitch_bound):.2f}°"
    )
    assert worst[2] <= twist_bound, (
        f"tractor twist {math.degrees(worst[2]):.2f}° > {math.degrees(twist_bound):.2f}°"
    )


def _front_span_moment(vm, mu: float) -> float:
    """N m, the largest torque the lumped tractor's front span can put on its torsion joint:
    its steer axle's tyres and its own masses (the module docstring)."""
    m = vm.tree
    tractor = vm.combination.units[0]
    steer = tractor.axles[0]
    load = next(a for a in vm.static_loads.axles if a.unit == tractor.name)
    eq = vm.equilibrium()
    k = forward_kinematics(m, eq.q, np.zeros(m.nv))
    rear = m.body_index(f"{tractor.name}.frame_2")
    axle = m.body_index(f"{tractor.name}.{steer.name}")
    h_axis = float(k.position[rear][2])
    total = (load.fz_left + load.fz_right) * (steer.track / 2 + mu * h_axis)
    front = m.body_index(f"{tractor.name}.frame_1")
    for b in range(m.nb):
        chain = [b]
        while chain[-1] > front:
            chain.append(int(m.arrays.parent[chain[-1]]))
        if chain[-1] != front or rear in chain or axle in chain:
            continue  # not on the front span, or on the rear span or the steer axle
        z = float((k.position[b] + k.R[b] @ m.arrays.com[b])[2])
        total += m.arrays.mass[b] * (1.0 + mu) * G * abs(z - h_axis)
    return total
