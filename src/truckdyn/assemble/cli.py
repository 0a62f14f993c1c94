"""``truckdyn vehicle check FILE`` and ``truckdyn schema``: vehicle files from the command line.

Bad input prints one line per problem, each naming the file, the key and what is wrong, and
exits with 2. ``truckdyn schema`` writes JSON Schemas that editors use to check a file as it
is typed: put ``# yaml-language-server: $schema=schemas/vehicle.schema.json`` at its top.
The describe and compile modules are imported when a command runs, so that ``truckdyn --help``
stays quick.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

if TYPE_CHECKING:
    from pydantic import BaseModel

    from truckdyn.assemble.statics import StaticLoads
    from truckdyn.describe.vehicle import Combination

vehicle_app = typer.Typer(
    help=(
        "Vehicle files (YAML, schema_version 1): a combination of units, modules and "
        "couplings. `truckdyn vehicle check FILE` validates one without running it."
    ),
    no_args_is_help=True,
)


def _fail(message: str) -> None:
    for line in message.splitlines():
        typer.echo(f"error: {line}", err=True)
    raise typer.Exit(2)


def describe(c: Combination, loads: StaticLoads) -> str:
    """The summary ``vehicle check`` prints: units, masses, axles, static axle loads."""
    from truckdyn.assemble.statics import mass_properties
    from truckdyn.constants import G

    lines = [
        f"vehicle: {c.name or c.source} ({c.source})",
        "units (CG: station from the chassis front, height above ground):",
    ]
    for u in c.units:
        p = mass_properties(u)
        lines.append(
            f"  {u.name:<14} {u.kind:<13} chassis {u.chassis.kind:<7}{p.mass:10.1f} kg"
            f"  CG x {p.cg[0]:6.3f} z {p.cg[2]:5.3f} m  axles: {len(u.axles)}"
        )
    lines.append(
        f"total mass {loads.weight / G:.1f} kg; axles: {len(loads.axles)}; "
        f"couplings: {len(c.couplings)}"
    )
    lines.append("static axle loads (flat road, rigid bodies, equal shares within groups):")
    head = f"  {'unit':<14} {'axle':<10} {'left [N]':>11} {'right [N]':>11} {'axle [kg]':>10}"
    lines.append(head)
    for a in loads.axles:
        lines.append(
            f"  {a.unit:<14} {a.axle:<10} {a.fz_left:11.1f} {a.fz_right:11.1f} {a.kg:10.1f}"
        )
    for cp, fz in zip(c.couplings, loads.couplings, strict=True):
        lines.append(
            f"coupling {cp.kind} {cp.towing} -> {cp.towed}: vertical load "
            f"{fz:.1f} N ({fz / G:.1f} kg)"
        )
    total = sum(a.fz_left + a.fz_right for a in loads.axles)
    lines.append(f"tyre loads sum to {total:.1f} N = weight {loads.weight:.1f} N")
    return "\n".join(lines)


@vehicle_app.command("check")
def check(
    file: Annotated[
        str, typer.Argument(help="vehicle file (YAML), or the name of a shipped vehicle")
    ],
) -> None:
    """Validate a vehicle file and print its units, masses and static axle loads."""
    from truckdyn.assemble.statics import static_axle_loads
    from truckdyn.describe.files import SpecError
    from truckdyn.describe.vehicle import load_vehicle

    try:
        combination = load_vehicle(file)
        loads = static_axle_loads(combination)
    except SpecError as err:
        _fail(str(err))
    typer.echo(describe(combination, loads))


def info_text(info: dict) -> str:
    """What ``vehicle info`` prints of :func:`truckdyn.assemble.vehicle_info`'s result."""
    from truckdyn.constants import G

    lines = [
        f"degrees of freedom: {info['dof']}",
        f"total mass: {info['total_mass']:.1f} kg",
        "units:",
    ]
    lines += [
        f"  {u['name']:<14} {u['mass']:9.1f} kg  chassis {u['chassis']}" for u in info["units"]
    ]
    lines.append("static axle loads at the equilibrium (kN left / right, kg):")
    lines += [
        f"  {a['unit']:<14} {a['axle']:<8} {a['fz_left'] / 1e3:8.2f} "
        f"{a['fz_right'] / 1e3:8.2f}  {(a['fz_left'] + a['fz_right']) / G:9.1f}"
        for a in info["static_axle_loads"]
    ]
    lines.append("natural frequencies at rest (Hz, damping ratio, dominant bodies):")
    lines += [
        f"  {m['frequency_hz']:8.3f}  {m['damping_ratio']:6.3f}  {m['label']}"
        for m in info["modes"]
    ]
    return "\n".join(lines)


@vehicle_app.command("info")
def info(
    file: Annotated[
        str, typer.Argument(help="vehicle file (YAML), or the name of a shipped vehicle")
    ],
    json_out: Annotated[
        Path | None, typer.Option("--json", help="write the figures as JSON to this file")
    ] = None,
) -> None:
    """Assemble a vehicle, find its static equilibrium and print DOF, masses, static axle
    loads and natural frequencies (modes with a frequency above 0.01 Hz, lowest first)."""
    from truckdyn.assemble import build_vehicle, vehicle_info
    from truckdyn.describe.files import SpecError
    from truckdyn.describe.vehicle import find_vehicle
    from truckdyn.io.files import write_json

    try:
        figures = vehicle_info(build_vehicle(find_vehicle(file)))
    except SpecError as err:
        _fail(str(err))
    except RuntimeError as err:
        typer.echo(f"error: {err}", err=True)
        raise typer.Exit(1) from None
    typer.echo(info_text(figures))
    if json_out is not None:
        write_json(json_out, figures)
        typer.echo(f"wrote {json_out}")


def editor_schema(model: type[BaseModel], part: bool = False) -> dict[str, Any]:
    """JSON Schema of ``model`` for editors: every mapping may instead be an ``include``
    (then its other keys are optional). A part file carries ``schema_version`` and may
    leave out any top-level key, which the including file then gives (an axle's x)."""
    from truckdyn.describe.tree import SCHEMA_VERSION

    schema = model.model_json_schema()
    for node in [schema, *schema.get("$defs", {}).values()]:
        if node.get("type") != "object" or "properties" not in node:
            continue
        node["properties"]["include"] = {
            "type": "string",
            "description": "path of a YAML file whose keys this mapping takes",
        }
        if "required" in node:
            node["anyOf"] = [{"required": ["include"]}, {"required": node.pop("required")}]
    if part:
        schema.pop("anyOf", None)
        schema["properties"]["schema_version"] = {"const": SCHEMA_VERSION}
        schema["required"] = ["schema_version"]
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    return schema


def write_schemas(out: Path) -> list[Path]:
    """Write the JSON Schemas of vehicle files, of the part files they include (unit, axle,
    cabin, drive-line), of chassis case files and of study files."""
    from truckdyn.describe.chassis_case import ChassisCase
    from truckdyn.describe.study import Study
    from truckdyn.describe.vehicle import Axle, Cabin, Combination, Driveline, Unit

    out.mkdir(parents=True, exist_ok=True)
    parts = {"unit": Unit, "axle": Axle, "cabin": Cabin, "driveline": Driveline}
    schemas = {"vehicle": editor_schema(Combination)}
    schemas |= {f"vehicle-{stem}": editor_schema(m, part=True) for stem, m in parts.items()}
    case = ChassisCase.model_json_schema()
    case["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schemas["chassis-case"] = case
    schemas["study"] = editor_schema(Study)
    written = []
    for stem, schema in schemas.items():
        path = out / f"{stem}.schema.json"
        path.write_text(json.dumps(schema, indent=2) + "\n", encoding="utf-8")
        written.append(path)
    return written


def schema(
    out: Annotated[Path, typer.Option(help="folder for the schema files")] = Path("schemas"),
) -> None:
    """Write the JSON Schemas of vehicle files (and their parts), chassis case files and study
    files."""
    for path in write_schemas(out):
        typer.echo(f"wrote {path}")
