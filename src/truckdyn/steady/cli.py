"""``truckdyn steady``, ``truckdyn srt`` and ``truckdyn steady-compare``: the steady-state
model from the command line (registered in :mod:`truckdyn.cli`).

A VEHICLE is a vehicle file or the name of a shipped vehicle. ``--chassis UNIT=KIND``
(repeatable) switches a unit's chassis to rigid, lumped or beam. Accelerations on the
command line and in the JSON are in g (positive: left turn); roll in degrees, right side
down positive; stations in m from each chassis's front end. Bad input exits with 2 and one
message naming the file and key; a turn with no stable equilibrium exits with 1.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

if TYPE_CHECKING:
    from truckdyn.describe.vehicle import Combination

VehicleArg = Annotated[str, typer.Argument(help="vehicle file (YAML), or a shipped vehicle's name")]
JsonOpt = Annotated[Path | None, typer.Option("--json", help="write the result as JSON here")]
PlotOpt = Annotated[Path | None, typer.Option("--plot", help="write a plot here (PNG or SVG)")]
ChassisOpt = Annotated[
    list[str] | None,
    typer.Option(
        "--chassis",
        help="UNIT=KIND: take this chassis kind (rigid, lumped, beam) for the unit; repeatable",
    ),
]


def _fail(message: str, code: int) -> None:
    for line in message.splitlines():
        typer.echo(f"error: {line}", err=True)
    raise typer.Exit(code)


def _vehicle(name: str, chassis: list[str] | None) -> Combination:
    from truckdyn.describe.files import SpecError
    from truckdyn.describe.vehicle import load_vehicle, shipped_vehicle, with_chassis

    path = Path(name)
    if not path.exists() and shipped_vehicle(name).is_file():
        path = shipped_vehicle(name)
    kinds = {}
    for text in chassis or []:
        unit, sep, kind = text.partition("=")
        if not sep or not unit or not kind:
            _fail(f"--chassis: expected UNIT=KIND, got {text!r}", 2)
        kinds[unit.strip()] = kind.strip()
    try:
        c = load_vehicle(path)
        return with_chassis(c, kinds) if kinds else c
    except SpecError as err:
        _fail(str(err), 2)
    except KeyError as err:
        _fail(f"--chassis: {err.args[0]}", 2)


def _accel(value: float, name: str) -> float:
    if not math.isfinite(value) or abs(value) > 5.0:
        _fail(f"{name}: expected a lateral acceleration in g (|a_y| <= 5), got {value}", 2)
    return value


def _compiled(c: Combination):
    from truckdyn.describe.files import SpecError
    from truckdyn.steady.vehicle import SteadyVehicle

    try:
        return SteadyVehicle(c)
    except SpecError as err:
        _fail(str(err), 2)


def describe_steady(r) -> str:
    """The text ``truckdyn steady`` prints."""
    from truckdyn.constants import G

    lines = [
        f"steady turn at a_y = {r.ay / G:.4f} g (roll deg, right side down +)",
        f"  {'unit':<14} {'chassis':<7} {'front':>7} {'rear':>7} {'twist':>7}",
    ]
    for u in r.units:
        lines.append(
            f"  {u.name:<14} {u.kind:<7} {math.degrees(u.roll[0]):7.3f} "
            f"{math.degrees(u.roll[-1]):7.3f} {math.degrees(u.twist):7.3f}"
        )
    lines.append(f"  {'unit':<14} {'axle':<10} {'left [N]':>10} {'right [N]':>10} {'LTR':>7}")
    for a in r.axles:
        lines.append(
            f"  {a.unit:<14} {a.axle:<10} {a.fz_left:10.0f} {a.fz_right:10.0f} {a.ltr:7.3f}"
        )
    return "\n".join(lines)


def steady(
    vehicle: VehicleArg,
    ay: Annotated[
        float | None, typer.Option("--ay", help="lateral acceleration in g (+ left turn)")
    ] = None,
    radius: Annotated[
        float | None, typer.Option(help="turn radius in m (+ left), with --speed instead of --ay")
    ] = None,
    speed: Annotated[float | None, typer.Option(help="speed in m/s, with --radius")] = None,
    json_out: JsonOpt = None,
    plot: PlotOpt = None,
    chassis: ChassisOpt = None,
) -> None:
    """Solve a steady turn: roll along every chassis, twist, tyre loads and LTR per axle."""
    from truckdyn.constants import G
    from truckdyn.io.files import write_json
    from truckdyn.steady.solve import SteadyStateError, steady_state

    if (ay is None) == (radius is None or speed is None):
        _fail("give --ay, or --radius and --speed", 2)
    if ay is None:
        if not (math.isfinite(radius) and math.isfinite(speed)) or radius == 0.0:
            _fail(
                f"--radius, --speed: expected finite numbers and a radius other than 0, "
                f"got {radius}, {speed}",
                2,
            )
        ay = speed**2 / radius / G
    ay = _accel(ay, "--ay")
    c = _vehicle(vehicle, chassis)
    compiled = _compiled(c)
    try:
        r = steady_state(c, ay * G, compiled=compiled)
    except SteadyStateError as err:
        _fail(str(err), 1)
    typer.echo(describe_steady(r))
    if json_out is not None:
        typer.echo(f"wrote {write_json(json_out, r.to_dict())}")
    if plot is not None:
        from truckdyn.steady.plots import plot_steady

        title = f"{c.name or vehicle}: steady turn at {ay:.3f} g"
        typer.echo(f"wrote {plot_steady(r, plot, title)}")


def srt(vehicle: VehicleArg, json_out: JsonOpt = None, chassis: ChassisOpt = None) -> None:
    """Static rollover threshold: each axle's lift-off, the SRT and the tilt-table angle."""
    from truckdyn.io.files import write_json
    from truckdyn.steady.rollover import rollover_threshold

    c = _vehicle(vehicle, chassis)
    r = rollover_threshold(c, compiled=_compiled(c))
    lines = [
        f"static rollover threshold {r.srt_g:.4f} g (left turn); tilt table "
        f"{r.tilt_table_deg:.2f} deg (tan = {math.tan(math.radians(r.tilt_table_deg)):.4f})",
        "lift-off of the inner wheels:",
    ]
    for unit, axle, g in r.lift_off:
        lines.append(f"  {unit:<14} {axle:<10} " + ("-" if g is None else f"{g:.4f} g"))
    typer.echo("\n".join(lines))
    if json_out is not None:
        typer.echo(f"wrote {write_json(json_out, r.to_dict())}")


def steady_compare(
    vehicle: Annotated[str, typer.Argument(help="vehicle file or shipped name")] = "flatbed",
    unit: Annotated[str, typer.Option(help="the unit whose chassis kind is switched")] = "trailer",
    ay: Annotated[float, typer.Option("--ay", help="lateral acceleration in g")] = 0.2,
    roll_steer: Annotated[
        float, typer.Option(help="axle steer per suspension roll, rad/rad")
    ] = 0.1,
    json_out: JsonOpt = None,
    plot: PlotOpt = None,
) -> None:
    """Rigid, lumped and beam chassis of one unit on the same vehicle: roll, twist, the roll
    error at each suspension and the axle-steer error it causes (docs/physics.md)."""
    from truckdyn.constants import G
    from truckdyn.describe.files import SpecError
    from truckdyn.io.files import write_json
    from truckdyn.steady.compare import compare_chassis, describe_comparison
    from truckdyn.steady.solve import SteadyStateError

    ay = _accel(ay, "--ay")
    if not math.isfinite(roll_steer):
        _fail(f"--roll-steer: expected a finite number, got {roll_steer}", 2)
    c = _vehicle(vehicle, None)
    try:
        c.unit(unit)
        d = compare_chassis(c, unit, ay * G, roll_steer=roll_steer)
    except KeyError as err:
        _fail(f"--unit: {err.args[0]}", 2)
    except SpecError as err:
        _fail(str(err), 2)
    except SteadyStateError as err:
        _fail(str(err), 1)
    typer.echo(describe_comparison(d))
    if json_out is not None:
        typer.echo(f"wrote {write_json(json_out, d)}")
    if plot is not None:
        from truckdyn.describe.vehicle import with_chassis
        from truckdyn.steady.plots import plot_roll_sweep
        from truckdyn.steady.rollover import rollover_threshold

        sweeps = {}
        for kind in d["models"]:
            variant = with_chassis(c, {unit: kind})
            sweeps[f"{unit} {kind}"] = rollover_threshold(variant, tilt_table=False).results()
        out = plot_roll_sweep(sweeps, plot, f"{c.name or vehicle}: roll against a_y")
        typer.echo(f"wrote {out}")
