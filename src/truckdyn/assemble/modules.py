"""Module builders: each adds its bodies, joints and force elements at its one mount on a
chassis body (docs/physics.md, modular vehicle). Positions come from the spec in unit coordinates.

Preloads make the design pose (the file's heights) the static state: every spring carries
its share of the static loads (:func:`truckdyn.assemble.statics.static_axle_loads`; a cabin's
corners by its own weight and CG) there, so the equilibrium finder only settles the tyres,
the mounts and the compliant parts.
"""

from __future__ import annotations

from truckdyn.assemble.statics import AxleLoad, mount_loads, spring_loads
from truckdyn.describe.files import SpecError
from truckdyn.describe.vehicle import Axle, Cabin, Driveline, LinearLaw
from truckdyn.tyres import load_tyre, with_rolling_resistance
from truckdyn.tyres.params import P

from .builder import VehicleBuilder


def add_axle(vb: VehicleBuilder, unit: str, axle: Axle, chassis: str, load: AxleLoad,
             group: str | None) -> dict:  # fmt: skip
    """A rigid beam axle on bounce + roll about its roll centre (the joint sits at
    ``roll_centre_height``, so the chassis rolls about it), two springs and two dampers
    along the chassis z axis with bump stops, the anti-roll bar as the joint's roll
    stiffness, and a wheel body per side spinning about y carrying one or two tyres.

    Wheel mass (per side) 2 I/R0² (a disc of the given spin inertia I), taken out of the
    unsprung mass with its roll inertia (m (track/2)²); the axle beam's pitch inertia is that
    of its mass at 0.15 m (a guess; nothing here depends on it). Air springs (with
    levelling) of an axle in ``group`` share their load with the group's, side by side, and
    one levelling valve per group (or per axle).
    Returns the wheel bodies by side."""
    s = axle.suspension
    tyre = load_tyre(axle.tyre.path)
    if axle.tyre.rolling_resistance is not None:
        tyre = with_rolling_resistance(tyre, axle.tyre.rolling_resistance)
    r0 = float(tyre.params[P.UNLOADED_RADIUS])
    per_side = 2 if axle.tyres == "twin" else 1
    spin = per_side * axle.wheel_spin_inertia
    m_wheel = 2.0 * spin / r0**2
    m_beam = axle.unsprung_mass - 2.0 * m_wheel
    roll_beam = axle.roll_inertia - 2.0 * m_wheel * (0.5 * axle.track) ** 2
    where = f"{unit}.axles.{axle.name}"
    if m_beam <= 0.0 or roll_beam <= 0.0:
        raise SpecError(
            f"{where}: unsprung_mass {axle.unsprung_mass:g} kg / roll_inertia "
            f"{axle.roll_inertia:g} kg m² leave nothing for the axle beam once the wheels "
            f"({m_wheel:.1f} kg per side from wheel_spin_inertia and the tyre's radius) are "
            "taken out; raise them"
        )
    name = f"{unit}.{axle.name}"
    rc = vb.world(unit, axle.x, 0.0, s.roll_centre_height)
    centre = vb.world(unit, axle.x, 0.0, axle.z)
    vb.add_body(name, chassis, "bounce_roll", rc, mass=m_beam, cg=centre,
                inertia=(roll_beam, m_beam * 0.15**2, roll_beam), unit=unit,
                stiffness=(0.0, s.anti_roll_stiffness))  # fmt: skip
    sprung = dict(zip(("left", "right"), spring_loads(axle, load), strict=True))
    wheels = {}
    for side, sgn in (("left", 1.0), ("right", -1.0)):
        vb.add_strut(
            f"{name}.{side}.spring",
            chassis,
            name,
            vb.world(unit, axle.x, sgn * 0.5 * s.spring_spacing, s.roll_centre_height),
            "z",
            1.0,
            preload=sprung[side],
            spring=s.spring,
            stops=s.bump_stops,
            levelling=s.levelling.time_constant if s.levelling else 0.0,
            share=f"{unit}.{group}.{side}" if group and s.levelling else None,
            valve=f"{unit}.{group or axle.name}",
        )
        vb.add_strut(
            f"{name}.{side}.damper",
            chassis,
            name,
            vb.world(unit, axle.x, sgn * 0.5 * s.damper_spacing, s.roll_centre_height),
            "z",
            1.0,
            damper=s.damper,
        )
        wheel = f"{name}.{side}.wheel"
        tilt = 0.5 * spin + (m_wheel * (0.5 * axle.twin_spacing) ** 2 if per_side == 2 else 0.0)
        at = vb.world(unit, axle.x, sgn * 0.5 * axle.track, axle.z)
        vb.add_body(
            wheel,
            name,
            "revolute",
            at,
            mass=m_wheel,
            cg=at,
            inertia=(tilt, spin, tilt),
            unit=unit,
            axis=(0.0, 1.0, 0.0),
        )
        offsets = (0.0,) if per_side == 1 else (0.5 * axle.twin_spacing, -0.5 * axle.twin_spacing)
        names = (
            ("",) if per_side == 1 else (".outer", ".inner") if sgn > 0 else (".inner", ".outer")
        )
        for dy, tag in zip(offsets, names, strict=True):
            vb.add_tyre(f"{name}.{side}{tag}", wheel, name, (0.0, dy, 0.0), tyre, side)
        wheels[side] = wheel
    return wheels


def add_cabin(vb: VehicleBuilder, unit: str, cabin: Cabin, chassis: str) -> str:
    """The cabin: a rigid body on a free joint at its mount, four vertical corners (spring,
    damper, bump stops, levelling), the front pivots (springs and dampers along x and y at
    the front corners: the cab pitches about the line through them), the rear lateral
    links (along y at the rear corners) and its roll stiffness on the joint. Corner
    preloads share its weight by its CG."""
    name = f"{unit}.cabin"
    mx, my, mz = cabin.mount
    vb.add_body(name, chassis, "free", vb.world(unit, mx, my, mz), mass=cabin.mass,
                cg=vb.world(unit, mx + cabin.cg[0], my + cabin.cg[1], mz + cabin.cg[2]),
                inertia=cabin.inertia, unit=unit,
                stiffness=(0.0, 0.0, 0.0, cabin.roll_stiffness, 0.0, 0.0))  # fmt: skip
    front_load, rear_load = mount_loads(cabin.mass, cabin.cg[0], cabin.front.x, cabin.rear.x)
    level = cabin.levelling.time_constant if cabin.levelling else 0.0
    pivots, links = cabin.front_pivots, cabin.rear_lateral
    restraints = {"front": (("x", pivots.longitudinal, pivots.damping),
                            ("y", pivots.lateral, pivots.damping)),
                  "rear": (("y", links.rate, links.damping),)}  # fmt: skip
    for tag, corner, load in (("front", cabin.front, front_load),
                              ("rear", cabin.rear, rear_load)):  # fmt: skip
        for side, sgn in (("left", 1.0), ("right", -1.0)):
            at = vb.world(unit, mx + corner.x, my + sgn * corner.y, mz + corner.z)
            vb.add_strut(
                f"{name}.{tag}_{side}",
                chassis,
                name,
                at,
                "z",
                -1.0,
                preload=load,
                spring=corner.spring,
                damper=corner.damper,
                stops=corner.bump_stops,
                levelling=level,
                valve=name,
            )
            for axis, rate, damping in restraints[tag]:
                vb.add_strut(
                    f"{name}.{tag}_{side}.{axis}",
                    chassis,
                    name,
                    at,
                    axis,
                    1.0,
                    spring=_linear(rate),
                    damper=_linear(damping),
                )
    return name


def _linear(rate: float) -> LinearLaw | None:
    """A linear law of ``rate``, None for zero (no element)."""
    return LinearLaw(kind="linear", rate=rate) if rate > 0.0 else None


FLYWHEEL_MASS = 60.0
"""kg of the engine's mass carried by its crankshaft-and-flywheel body (guess)."""


def add_driveline(vb: VehicleBuilder, unit: str, dl: Driveline, chassis: str) -> str:
    """Engine and gearbox: a rigid body on a free joint at its mount, held by four linear
    bushings (front and rear pairs) along the chassis axes, and the rotating engine (crank,
    flywheel, clutch: ``engine_inertia``) on a revolute joint about x at its CG — the
    drive-line's own degree of freedom, coupled to the driven wheels by the run's
    drive-line (:mod:`truckdyn.run.inputs`). Its mass comes out of the engine body's."""
    name = f"{unit}.engine"
    mx, my, mz = dl.mount
    cg = vb.world(unit, mx + dl.cg[0], my + dl.cg[1], mz + dl.cg[2])
    spin = dl.engine_inertia
    own = (spin, 0.5 * spin, 0.5 * spin)
    rest = tuple(a - b for a, b in zip(dl.inertia, own, strict=True))
    if dl.mass <= FLYWHEEL_MASS or min(rest) <= 0.0 or 2.0 * max(rest) > sum(rest):
        raise SpecError(
            f"{unit}.driveline: engine_inertia {spin:g} kg m² does not fit in the "
            f"engine's inertia {dl.inertia}; lower it or raise the inertia"
        )
    vb.add_body(
        name,
        chassis,
        "free",
        vb.world(unit, mx, my, mz),
        mass=dl.mass - FLYWHEEL_MASS,
        cg=cg,
        inertia=rest,
        unit=unit,
    )
    vb.add_body(
        f"{unit}.crank",
        name,
        "revolute",
        cg,
        mass=FLYWHEEL_MASS,
        cg=cg,
        inertia=own,
        unit=unit,
        axis=(1.0, 0.0, 0.0),
    )
    for tag, pair in (("front", dl.front_mounts), ("rear", dl.rear_mounts)):
        for side, sgn in (("left", 1.0), ("right", -1.0)):
            at = vb.world(unit, mx + pair.x, my + sgn * pair.y, mz + pair.z)
            vb.tree.add_bushing(
                f"{name}.{tag}_{side}",
                chassis,
                vb.local(chassis, at),
                name,
                vb.local(name, at),
                stiffness=(pair.longitudinal, pair.lateral, pair.vertical),
                damping=pair.damping,
            )
    return name


def unsprung_check(axle: Axle, load: AxleLoad, unit: str) -> None:
    """The static spring load must be positive (the sprung mass rests on the springs)."""
    if min(spring_loads(axle, load)) <= 0.0:
        raise SpecError(
            f"{unit}.axles.{axle.name}: the static load {load.kg:.0f} kg does not exceed the "
            f"axle's unsprung mass {axle.unsprung_mass:g} kg: its springs would pull"
        )
