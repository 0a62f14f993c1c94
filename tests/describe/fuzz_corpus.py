"""A seeded mutation corpus of every kind of input file, and the judge of what truckdyn makes
of each mutant (used by tests/describe/test_fuzz.py and scripts/fuzz_report.py).

Every case is one shipped file (or a seed file written here) with one mutation: a key deleted
or renamed, a value of the wrong type, NaN, inf, 0, negative, 1e30, 1e-30, a huge list, binary
garbage, UTF-16, a truncated file, a file of the wrong kind, a duplicated name, a payload
below the ground or off the deck... Each case says whether the mutant is *impossible* (it must
be refused) or *may be valid*. The judge runs a case through the command line (in process,
typer's CliRunner) and through the Python API, and classifies the outcome:

- ``clean``: refused with a message naming the file (and the field, where there is one), exit
  status 2 on the command line;
- ``valid``: accepted, and the mutation may give a valid file;
- ``silent``: accepted although the mutation is impossible;
- ``vague``: refused with a message naming neither the file nor the field;
- ``late``: refused on the command line with exit status 1 (a solve that fails) where the
  input itself is impossible (it should have been a validation error, status 2);
- ``traceback``: anything else raised (the command line's own guard would call it an
  unexpected failure);
- ``hang``: over the per-case time limit.

No case runs a simulation: a manoeuvre is taken as far as the first step of a run
(``start_run``), a vehicle through ``truckdyn vehicle check``, a chassis case through
``truckdyn chassis solve`` (a linear solve).
"""

from __future__ import annotations

import contextlib
import math
import random
import re
import shutil
import signal
import time
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import yaml

from truckdyn.tyres.params import P

KINDS = (
    "vehicle",
    "part",
    "module",
    "manoeuvre",
    "driver",
    "road",
    "tyre",
    "chassis_case",
    "field_test",
)
OUTCOMES = ("clean", "valid", "silent", "vague", "late", "traceback", "hang")
#: outcomes the test accepts
GOOD = ("clean", "valid")
#: wall-clock limit of one case, s (a case takes 0.1 s; 1 s is a slow machine's worst)
TIME_LIMIT = 10.0

DATA = Path(str(resources.files("truckdyn") / "data"))

#: keys where zero or a tiny positive value is impossible (a length, a rate or a count that a
#: vehicle cannot do without)
NOT_SMALL = set(
    (
        "track length chassis_length spring_spacing damper_spacing unsprung_mass "
        "wheel_spin_inertia ratio ratios final_drive radius outer_wheel_radius spacing "
        "shim_height load_cell_change EI_vertical EI_lateral GJ segments output_rate_hz "
        "controller_rate_hz max_angle_deg bodies laps roll_inertia vehicle_width"
    ).split()
)
#: keys where a negative value is impossible
NOT_NEGATIVE = NOT_SMALL | set(
    (
        "mass inertia rate duration initial_speed time_constant dead_time gain "
        "mass_per_length lash_deg roll_stiffness anti_roll_stiffness drag_area air_density "
        "seed bump rebound shift_time engine_inertia shaft_stiffness shaft_damping gravity "
        "roll_centre_height pitch_limit_deg neutral_axis_height twin_spacing kingpin_track "
        "track_y band steering_cutoff_hz entry_length exit_length ramp_up plateau ramp_down "
        "exit_width k_roll speed_below speed_above min_time waviness gd_n0 preview_time "
        "preview_min ackermann longitudinal lateral vertical damping"
    ).split()
)
#: keys where a value of 1e30 is meaningful (none: a stop beyond 1e30 m is refused as well)
HUGE_OK: set[str] = set()
#: tyre parameters (.tir) whose absurd values must be refused; the Magic Formula's other
#: coefficients are fitted numbers with no physical range
TIR_BOUNDED = set(
    (
        "FNOMIN UNLOADED_RADIUS WIDTH RIM_RADIUS VERTICAL_STIFFNESS VERTICAL_DAMPING VXLOW "
        "LONGVL LMUX LMUY NOMPRES INFLPRES"
    ).split()
)
#: tyre parameters that must be positive
TIR_POSITIVE = set(
    (
        "FNOMIN UNLOADED_RADIUS WIDTH VERTICAL_STIFFNESS VXLOW LONGVL NOMPRES PCX1 PCY1 LMUX LMUY"
    ).split()
)
#: lists whose items are distinct by name or by what they stand for: a duplicate is impossible
UNIQUE_LISTS = {"units", "axles", "masses", "payload", "axle_groups", "couplings"}


@dataclass
class Case:
    """One mutant: ``files`` (paths relative to the tree's root → new content) replace the
    shipped ones; ``entry`` is what the commands are given; ``target`` the file the message
    must name and ``key`` the field (or None)."""

    kind: str
    what: str
    impossible: bool
    target: str
    entry: str
    files: dict[str, bytes]
    key: str | None = None
    keys: tuple[str, ...] = ()  # other spellings of the field a message may use

    @property
    def name(self) -> str:
        return f"{self.kind}:{self.target}:{self.what}"


@dataclass
class Outcome:
    case: Case
    outcome: str
    detail: str = ""
    seconds: float = 0.0
    runs: list[str] = field(default_factory=list)


# ----------------------------------------------------------------------------- the tree


SEED_ROAD = """\
schema_version: 1
name: seed_rough
description: a random ISO 8608 road, a table and a dip, friction tables (fuzz seed)
track_y: 0.95
grade: 0.02
crossfall: -0.01
friction: {left: [[0.0, 1.0], [40.0, 1.0], [40.0, 0.3]], right: 0.9}
profiles:
  - {kind: iso8608, side: both, road_class: C, waviness: 2.0, band: [0.05, 2.0], spacing: 0.1,
     x_start: 0.0, length: 200.0, seed: 7, tracks: independent}
  - {kind: table, side: left, points: [[10.0, 0.0], [11.0, 0.02], [12.0, 0.0]]}
  - {kind: trapezium, side: right, x_start: 30.0, ramp_up: 0.2, plateau: 1.0, ramp_down: 0.2,
     height: -0.03}
"""
SEED_MANOEUVRES = {
    "seed_rough.yaml": """\
schema_version: 1
name: seed_rough
duration: 5.0
initial_speed: 15.0
road: {include: roads/seed_rough.yaml}
driver:
  steering: {kind: path_follower, path: {kind: polyline, points: [[0.0, 0.0], [50.0, 1.0],
             [100.0, 1.0]]}, lateral_offset: 0.1, preview_time: 1.2, preview_min: 4.0}
  pedals: {kind: tables, throttle: [[0.0, 0.3], [2.0, 0.0]], brake: [[0.0, 0.0], [3.0, 0.5]]}
  gear: [[0.0, 8], [2.0, 9]]
  clutch: [[0.0, 1.0]]
  steering_cutoff_hz: 15.0
stop: {min_time: 1.0, speed_below: 2.0}
output_rate_hz: 100.0
""",
    "seed_circle.yaml": """\
schema_version: 1
name: seed_circle
duration: 8.0
initial_speed: 10.0
road: {friction: 0.8}
driver:
  steering: {kind: path_follower, path: {kind: circle, radius: 40.0, direction: left,
             entry_length: 20.0, laps: 1}}
  pedals: {kind: speed_controller, speed: [[0.0, 10.0]], kp: 1.0, ki: 0.2, brake_gain: 0.1}
controller_rate_hz: 50.0
""",
}


def build_tree(root: Path) -> Path:
    """Copy the shipped vehicles, manoeuvres, tyres and chassis files under ``root`` and add
    the seed files; return ``root``."""
    for name in ("vehicles", "manoeuvres", "tyres", "chassis"):
        shutil.copytree(DATA / name, root / name, dirs_exist_ok=True)
    (root / "manoeuvres" / "roads" / "seed_rough.yaml").write_text(SEED_ROAD)
    for name, text in SEED_MANOEUVRES.items():
        (root / "manoeuvres" / name).write_text(text)
    (root / "out").mkdir(exist_ok=True)
    return root


def _parse(text: str):
    from truckdyn.describe.files import _Loader

    return yaml.load(text, Loader=_Loader)


def _dump(tree) -> bytes:
    return yaml.safe_dump(tree, sort_keys=False, allow_unicode=True, width=100).encode()


def _includes(root: Path) -> tuple[dict[str, set[str]], dict[str, set[str]]]:
    """For every YAML file of the tree (relative path): the files it includes, and the keys
    its includers override."""
    includes: dict[str, set[str]] = {}
    overridden: dict[str, set[str]] = {}
    for path in sorted(root.rglob("*.yaml")):
        rel = path.relative_to(root).as_posix()
        includes[rel] = set()

        def walk(node, here=path, rel=rel):
            if isinstance(node, dict):
                if isinstance(node.get("include"), str):
                    inc = (here.parent / node["include"]).resolve().relative_to(root.resolve())
                    includes[rel].add(inc.as_posix())
                    overridden.setdefault(inc.as_posix(), set()).update(
                        k for k in node if k != "include"
                    )
                for v in node.values():
                    walk(v, here, rel)
            elif isinstance(node, list):
                for v in node:
                    walk(v, here, rel)

        walk(_parse(path.read_text()))
    return includes, overridden


def _reaches(includes: dict[str, set[str]], start: str, target: str) -> bool:
    todo, seen = [start], set()
    while todo:
        f = todo.pop()
        if f == target:
            return True
        if f not in seen:
            seen.add(f)
            todo.extend(includes.get(f, ()))
    return False


@dataclass
class Base:
    kind: str
    target: str  # relative path of the file mutated
    entry: str  # relative path given to the commands
    prefix: tuple = ()  # mutate only key paths under this one (driver: ('driver',))
    avoid: tuple = ()  # ... and not under these


def bases(root: Path) -> list[Base]:
    """The files mutated, by kind, each with the file the commands are given."""
    includes, _ = _includes(root)
    vehicles = sorted(p.relative_to(root).as_posix() for p in (root / "vehicles").glob("*.yaml"))
    out = [Base("vehicle", v, v) for v in vehicles]
    for kind, folder in (("part", "parts"), ("module", "modules")):
        for f in sorted((root / "vehicles" / folder).glob("*.yaml")):
            rel = f.relative_to(root).as_posix()
            entry = next(v for v in vehicles if _reaches(includes, v, rel))
            out.append(Base(kind, rel, entry))
    mans = sorted(p.relative_to(root).as_posix() for p in (root / "manoeuvres").glob("*.yaml"))
    out += [Base("manoeuvre", m, m, (), ("driver", "road")) for m in mans]
    out += [Base("driver", m, m, ("driver",)) for m in mans]
    out += [Base("road", m, m, ("road",)) for m in mans if "road" in _parse((root / m).read_text())]
    for f in sorted((root / "manoeuvres" / "roads").glob("*.yaml")):
        rel = f.relative_to(root).as_posix()
        out.append(Base("road", rel, next(m for m in mans if _reaches(includes, m, rel))))
    out += [
        Base("tyre", t.relative_to(root).as_posix(), t.relative_to(root).as_posix())
        for t in sorted((root / "tyres").glob("*.tir"))
    ]
    out.append(Base("chassis_case", "chassis/flatbed.yaml", "chassis/flatbed.yaml"))
    for t in ("chassis/flatbed_bending_test.yaml", "chassis/flatbed_torsion_test.yaml"):
        out.append(Base("field_test", t, t))
    return out


# ------------------------------------------------------------------------ mutations


def _paths(node, here=()):
    yield here
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _paths(v, (*here, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _paths(v, (*here, i))


def _get(tree, path):
    for p in path:
        tree = tree[p]
    return tree


def _set(tree, path, value):
    _get(tree, path[:-1])[path[-1]] = value


def _key(path) -> str | None:
    """The last key name of a path (``('axles', 1, 'x')`` → ``x``)."""
    return next((p for p in reversed(path) if isinstance(p, str)), None)


def _where(path) -> str:
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else ("." if out else "") + str(p)
    return out or "(top)"


def _is_number(v) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool)


TEXT_MUTATIONS = (
    "binary",
    "utf16",
    "latin1",
    "truncate",
    "empty",
    "null",
    "list_top",
    "tabs",
    "duplicate_key",
    "wrong_kind",
)
TREE_MUTATIONS = (
    "delete",
    "rename",
    "nan",
    "inf",
    "huge",
    "neg_huge",
    "zero",
    "negative",
    "tiny",
    "string",
    "bool",
    "type_dict",
    "scalar_for_node",
    "huge_list",
    "empty_list",
    "int_float",
    "duplicate_item",
    "bad_include",
)


def _text_case(base: Base, root: Path, op: str, rng: random.Random, other: Path) -> Case:
    text = (root / base.target).read_text()
    raw = text.encode()
    imp = True
    if op == "binary":
        new = bytes(rng.randrange(256) for _ in range(rng.randrange(20, 400)))
        if not re.search(rb"[\x80-\xff]", new):
            new += b"\xff\xfe\x00"
    elif op == "utf16":
        new = text.encode("utf-16")
    elif op == "latin1":
        new = ("# r\xe9f\xe9rence\n" + text).encode("latin-1")
    elif op == "truncate":
        new, imp = raw[: rng.randrange(1, len(raw))], False
    elif op == "empty":
        new = b""
    elif op == "null":
        new = b"null\n"
    elif op == "list_top":
        new = b"- schema_version: 1\n- name: x\n"
    elif op == "tabs":
        new, imp = (
            re.sub(r"^(  )+", lambda m: "\t" * (len(m.group(0)) // 2), text, flags=re.M).encode(),
            False,
        )
    elif op == "duplicate_key":
        new = (text + "\nschema_version: 1\n").encode()
    else:  # wrong_kind: another kind's file in this one's place
        new = other.read_bytes()
    return Case(base.kind, op, imp, base.target, base.entry, {base.target: new})


def _tree_case(base: Base, root: Path, op: str, rng: random.Random) -> Case | None:
    tree = _parse((root / base.target).read_text())
    _, overridden = _includes_cache(root)
    skip = overridden.get(base.target, set())
    paths = [
        p
        for p in _paths(tree)
        if p
        and p[: len(base.prefix)] == base.prefix
        and len(p) > len(base.prefix)
        and not any(p[: len(a)] == (a,) for a in base.avoid)
        and p[0] not in skip
    ]
    value_paths = [p for p in paths if not isinstance(_get(tree, p), dict | list)]
    numbers = [p for p in value_paths if _is_number(_get(tree, p))]
    lists = [p for p in paths if isinstance(_get(tree, p), list) and _get(tree, p)]
    key_paths = [p for p in paths if isinstance(p[-1], str)]

    def pick(ps):
        return rng.choice(ps) if ps else None

    imp, key = True, None
    keys: tuple[str, ...] = ()
    if op == "delete":
        p = pick(paths)
        if p is None:
            return None
        container = _get(tree, p[:-1])
        del container[p[-1]]
        imp, key = False, _key(p)
    elif op == "rename":
        p = pick(key_paths)
        if p is None:
            return None
        container = _get(tree, p[:-1])
        new_key = p[-1] + rng.choice(["_x", "s", "_deg", "X"])
        container[new_key] = container.pop(p[-1])
        key, keys = new_key, (p[-1],)
    elif op in ("nan", "inf", "huge", "neg_huge", "zero", "negative", "tiny", "int_float"):
        p = pick(numbers)
        if p is None:
            return None
        v = _get(tree, p)
        key = _key(p)
        new = {
            "nan": math.nan,
            "inf": rng.choice([math.inf, -math.inf]),
            "huge": 1e30,
            "neg_huge": -1e30,
            "zero": 0.0 if isinstance(v, float) else 0,
            "negative": -abs(v) if v else -1.0,
            "tiny": 1e-30,
            "int_float": float(v) if isinstance(v, int) else v,
        }[op]
        if op == "int_float" and isinstance(v, float):
            if v != int(v):
                return None
            new = int(v)
        if op != "int_float" and new == v:
            return None  # no change (a zero made zero)
        _set(tree, p, new)
        if op in ("huge", "neg_huge"):
            imp = key not in HUGE_OK
        elif op in ("zero", "tiny"):
            imp = key in NOT_SMALL
        elif op == "negative":
            imp = key in NOT_NEGATIVE and v != 0
        elif op == "int_float":
            imp = False
            if isinstance(v, float) and key in {"seed", "segments", "bodies", "laps"}:
                return None
    elif op == "string":
        p = pick(value_paths)
        if p is None:
            return None
        v = _get(tree, p)
        key = _key(p)
        if isinstance(v, str):
            if v == "rigid":
                _set(tree, p, 1.0e9)
                imp = False
            else:
                _set(tree, p, 42)
        else:
            _set(tree, p, rng.choice(["abc", "1.0e5x", "", "yes"]))
    elif op == "bool":
        p = pick(value_paths)
        if p is None:
            return None
        v = _get(tree, p)
        key = _key(p)
        _set(tree, p, (not v) if isinstance(v, bool) else True)
        if isinstance(v, bool):
            imp = False
    elif op == "type_dict":
        p = pick(value_paths)
        if p is None:
            return None
        key = _key(p)
        _set(tree, p, {"a": 1})
    elif op == "scalar_for_node":
        p = pick([p for p in paths if isinstance(_get(tree, p), dict | list)])
        if p is None:
            return None
        key = _key(p)
        was_list = isinstance(_get(tree, p), list)
        _set(tree, p, rng.choice([5.0, "x"]))
        imp = not was_list  # a number may stand for a table (a property, a friction)
    elif op == "huge_list":
        p = pick(lists)
        if p is None:
            return None
        v = _get(tree, p)
        _set(tree, p, v * (5000 // len(v) + 1))
        imp, key = False, _key(p)
    elif op == "empty_list":
        p = pick(lists)
        if p is None:
            return None
        _set(tree, p, [])
        imp, key = False, _key(p)
    elif op == "duplicate_item":
        p = pick(
            [
                p
                for p in lists
                if isinstance(p[-1], str)
                and p[-1] in UNIQUE_LISTS
                and isinstance(_get(tree, p)[0], dict)
            ]
        )
        if p is None:
            return None
        v = _get(tree, p)
        v.append(dict(v[0]))
        key = _key(p)
        keys = ("name", "twice", "x", "towed", "strictly")
    else:  # bad_include
        p = pick([p for p in paths if p[-1] == "include"])
        if p is None:
            return None
        key = "include"
        choice = rng.choice(["missing.yaml", "self"])
        _set(tree, p, Path(base.target).name if choice == "self" else choice)
        if choice == "self" and len(p) > 1:
            # the including mapping then includes the file it is in: a cycle
            pass
    return Case(
        base.kind,
        f"{op} {_where(p)}",
        imp,
        base.target,
        base.entry,
        {base.target: _dump(tree)},
        key,
        keys,
    )


_INCLUDES: dict[str, tuple] = {}


def _includes_cache(root: Path):
    k = str(root)
    if k not in _INCLUDES:
        _INCLUDES[k] = _includes(root)
    return _INCLUDES[k]


# .tir mutations: line by line

_KEYVAL = re.compile(r"^(\s*)([A-Za-z_][A-Za-z0-9_]*)(\s*=\s*)([^$!]*?)(\s*(?:[$!].*)?)$")
TIR_MUTATIONS = (
    "nan",
    "huge",
    "zero",
    "negative",
    "tiny",
    "garbage",
    "delete_line",
    "rename",
    "duplicate_line",
    "drop_section",
    "truncate",
    "binary",
    "utf16",
    "yaml_as_tir",
    "table_falls",
)


def _tir_case(base: Base, root: Path, op: str, rng: random.Random) -> Case | None:
    text = (root / base.target).read_text()
    lines = text.split("\n")
    numeric = [
        i
        for i, line in enumerate(lines)
        if (m := _KEYVAL.match(line)) and re.fullmatch(r"[-+0-9.eEdD]+", m.group(4).strip())
    ]
    imp, key = True, None
    if op in ("truncate", "binary", "utf16", "yaml_as_tir"):
        c = _text_case(
            base,
            root,
            {"yaml_as_tir": "wrong_kind"}.get(op, op),
            rng,
            root / "vehicles" / "modules" / "steer_axle.yaml",
        )
        c.kind = "tyre"
        return c
    if op == "table_falls":
        sec = [
            i
            for i, line in enumerate(lines)
            if line.strip().upper() in ("[DEFLECTION_LOAD_CURVE]", "[BOTTOMING_CURVE]")
        ]
        if not sec:
            return None
        end = next(
            (i for i in range(sec[0] + 1, len(lines)) if lines[i].strip().startswith("[")),
            len(lines),
        )
        rows = [
            i
            for i in range(sec[0] + 1, end)
            if re.fullmatch(r"\s*[-+0-9.eE]+\s+[-+0-9.eE]+\s*", lines[i])
        ]
        if len(rows) < 2:
            return None
        a, b = lines[rows[-1]].split()
        lines[rows[-1]] = f"{a} {float(b) * 0.1 - 1.0:g}"
        key = lines[sec[0]].strip()[1:-1]
    elif op == "drop_section":
        heads = [i for i, line in enumerate(lines) if line.strip().startswith("[")]
        i = rng.choice(heads)
        key = lines[i].strip()[1:-1]
        lines[i] = "$ " + lines[i]
        imp = False
    else:
        if not numeric:
            return None
        i = rng.choice(numeric)
        m = _KEYVAL.match(lines[i])
        key = m.group(2).upper()
        v = float(m.group(4).replace("d", "e").replace("D", "e"))
        new = {
            "nan": "NaN",
            "huge": "1e30",
            "zero": "0",
            "negative": f"{-abs(v) if v else -1.0:g}",
            "tiny": "1e-30",
            "garbage": "abc#",
        }.get(op)
        if op == "delete_line":
            lines[i] = "$ deleted " + lines[i]
            imp = False
        elif op == "rename":
            lines[i] = m.group(1) + key + "_X" + m.group(3) + m.group(4) + m.group(5)
            imp = False
        elif op == "duplicate_line":
            lines.insert(i + 1, lines[i])
        else:
            lines[i] = m.group(1) + m.group(2) + m.group(3) + new + m.group(5)
            if op in ("nan", "garbage"):
                imp = key in P.__members__  # a key truckdyn does not use is not read
            elif op == "huge":
                imp = key in TIR_BOUNDED
            elif op in ("zero", "tiny"):
                if v == 0 and op == "zero":
                    return None
                imp = key in TIR_POSITIVE
            elif op == "negative":
                imp = (key in TIR_POSITIVE or key in TIR_BOUNDED) and v != 0
    return Case(
        "tyre",
        f"{op} {key}",
        imp,
        base.target,
        base.entry,
        {base.target: "\n".join(lines).encode()},
        key,
    )


# semantic mutations: things no vehicle, road or test can be


def _semantic(root: Path) -> list[Case]:
    def edit(rel, old, new, kind, what, key, entry=None, imp=True, keys=()):
        text = (root / rel).read_text()
        assert old in text, (rel, old)
        return Case(
            kind, what, imp, rel, entry or rel, {rel: text.replace(old, new, 1).encode()}, key, keys
        )

    cur = "vehicles/parts/semitrailer_curtainsider.yaml"
    v4 = "vehicles/tractor_semitrailer_4x2.yaml"
    trac = "vehicles/parts/tractor_4x2.yaml"
    steer = "vehicles/modules/steer_axle.yaml"
    cargo = "{name: cargo, mass: 25800.0, cg: [6.80, 0.0, 2.39], box: [13.6, 2.48, 2.19]}"
    dlc = "manoeuvres/double_lane_change_60kmh.yaml"
    case = "chassis/flatbed.yaml"
    tir = "tyres/CityBus_Pac02Tire.tir"
    out = [
        edit(cur, cargo, cargo.replace("2.39]", "-1.0]"), "part", "payload below ground", "cg", v4),
        edit(
            cur, cargo, cargo.replace("[13.6,", "[100.0,"), "part", "payload 100 m long", "box", v4
        ),
        edit(
            cur,
            cargo,
            cargo.replace("0.0, 2.39]", "20.0, 2.39]"),
            "part",
            "payload 20 m off",
            "cg",
            v4,
        ),
        edit(
            cur,
            cargo,
            cargo.replace("[6.80,", "[60.0,"),
            "part",
            "payload behind the deck",
            "box",
            v4,
        ),
        edit(cur, cargo, cargo + "\n  - " + cargo, "part", "duplicate payload", "name", v4),
        edit(
            trac,
            "inertia: [1230.0, 8684.0, 9614.0]",
            "inertia: [1230.0, 8684.0, 99614.0]",
            "part",
            "inertia triangle",
            "inertia",
            v4,
        ),
        edit(
            trac,
            "inertia: [1230.0, 8684.0, 9614.0]",
            "inertia: [-1230.0, 8684.0, 9614.0]",
            "part",
            "inertia negative",
            "inertia",
            v4,
        ),
        edit(
            trac,
            "neutral_axis_height: 0.95",
            "neutral_axis_height: -10.0",
            "part",
            "neutral axis below ground",
            "neutral_axis_height",
            v4,
        ),
        edit(
            trac,
            "{name: drive, x: 5.24,",
            "{name: drive, x: 25.24,",
            "part",
            "axle behind the chassis",
            "x",
            v4,
        ),
        edit(
            trac,
            "{name: steer, x: 1.44,",
            "{name: steer, x: -3.0,",
            "part",
            "axle ahead of the chassis",
            "x",
            v4,
        ),
        edit(steer, "track: 2.05", "track: 50.0", "module", "track 50 m", "track", v4),
        edit(steer, "z: 0.513", "z: 5.0", "module", "wheel centre far above the tyre", "z", v4),
        edit(steer, "z: 0.513", "z: 0.2", "module", "wheel centre below the rim", "z", v4),
        edit(steer, "rate: 3.0e5}", "rate: 1.0e-9}", "module", "spring 1e-9", "rate", v4),
        edit(
            steer,
            "dead_time: 0.10",
            "dead_time: 1.0e30",
            "module",
            "dead time 1e30",
            "dead_time",
            v4,
        ),
        edit(
            steer,
            "spring_spacing: 0.85",
            "spring_spacing: 5.0",
            "module",
            "springs wider than the track",
            "spring_spacing",
            v4,
        ),
        edit(
            steer, "CityBus_Pac02Tire.tir", "no_such_tyre.tir", "module", "missing tyre", "file", v4
        ),
        edit(v4, "lash_deg: 0.5", "lash_deg: 10000.0", "vehicle", "lash 10000 deg", "lash_deg"),
        edit(
            v4,
            "schema_version: 1",
            "schema_version: true",
            "vehicle",
            "schema true",
            "schema_version",
        ),
        edit(v4, "schema_version: 1", "schema_version: 2", "vehicle", "schema 2", "schema_version"),
        edit(
            v4,
            "x_towing: 4.50",
            "x_towing: 40.50",
            "vehicle",
            "fifth wheel off the tractor",
            "x_towing",
        ),
        edit(v4, "height: 1.15 ", "height: 11.5 ", "vehicle", "fifth wheel 11 m up", "height"),
        edit(v4, "towed: trailer", "towed: tractor", "vehicle", "tractor towing itself", "towed"),
        edit(dlc, "duration: 10.0", "duration: 1.0e5", "manoeuvre", "duration 1e5 s", "duration"),
        edit(
            dlc,
            "output_rate_hz: 250.0",
            "output_rate_hz: 1.0e9",
            "manoeuvre",
            "rate 1e9",
            "output_rate_hz",
        ),
        edit(
            dlc,
            "initial_speed:",
            "initial_speed: -5.0 #",
            "manoeuvre",
            "negative speed",
            "initial_speed",
        ),
        edit(
            "manoeuvres/acceleration_first_gear.yaml",
            "gear: [[0.0, 1]]",
            "gear: [[0.0, 13]]",
            "driver",
            "gear 13",
            "gear",
        ),
        edit(
            "manoeuvres/pbs_low_speed_turn.yaml",
            "outer_wheel_radius: 12.5",
            "outer_wheel_radius: 1.0",
            "driver",
            "PBS radius 1 m",
            "outer_wheel_radius",
        ),
        edit(
            "manoeuvres/seed_circle.yaml",
            "radius: 40.0",
            "radius: 0.5",
            "driver",
            "circle radius 0.5 m",
            "radius",
        ),
        edit(
            "manoeuvres/roads/seed_rough.yaml",
            "length: 200.0",
            "length: 1.0e9",
            "road",
            "iso8608 1e9 m",
            "length",
            "manoeuvres/seed_rough.yaml",
        ),
        edit(
            "manoeuvres/roads/seed_rough.yaml",
            "spacing: 0.1",
            "spacing: 1.0e-7",
            "road",
            "iso8608 every 1e-7 m",
            "spacing",
            "manoeuvres/seed_rough.yaml",
        ),
        edit(
            "manoeuvres/roads/seed_rough.yaml",
            "right: 0.9}",
            "right: -0.9}",
            "road",
            "negative friction",
            "right",
            "manoeuvres/seed_rough.yaml",
        ),
        edit(
            "manoeuvres/roads/seed_rough.yaml",
            "grade: 0.02",
            "grade: 5.0",
            "road",
            "grade 500 %",
            "grade",
            "manoeuvres/seed_rough.yaml",
        ),
        edit(case, "gravity: 9.81", "gravity: -9.81", "chassis_case", "gravity -9.81", "gravity"),
        edit(tir, "VXLOW", "VXLOW = -1.0 $", "tyre", "VXLOW < 0", "VXLOW"),
        edit(tir, "RIM_RADIUS", "RIM_RADIUS = 0.9 $", "tyre", "rim above R0", "RIM_RADIUS"),
        edit(tir, "PEY1", "PEY1 = 2.0 $", "tyre", "PEY1 > 1", "PEY1"),
    ]
    # a garbage tyre file beside a module that names it
    garbage = b"[MODEL]\nFITTYP = 6\n\x00\xff garbage\n"
    text = (root / steer).read_text().replace("CityBus_Pac02Tire.tir", "local.tir")
    out.append(
        Case(
            "module",
            "garbage .tir beside the module",
            True,
            "vehicles/modules/local.tir",
            v4,
            {"vehicles/modules/local.tir": garbage, steer: text.encode()},
        )
    )
    return out


def corpus(root: Path, per_kind: int, seed: int = 16) -> list[Case]:
    """``per_kind`` mutants of each kind (their files spread over the kind's bases), plus the
    semantic cases; the same ``seed`` gives the same corpus."""
    rng = random.Random(seed)
    by_kind: dict[str, list[Base]] = {}
    for b in bases(root):
        by_kind.setdefault(b.kind, []).append(b)
    others = {
        "vehicle": root / "chassis/flatbed.yaml",
        "part": root / "vehicles/modules/steer_axle.yaml",
        "module": root / "tyres/CityBus_Pac02Tire.tir",
        "manoeuvre": root / "vehicles/tractor_semitrailer_4x2.yaml",
        "driver": root / "chassis/flatbed_bending_test.yaml",
        "road": root / "manoeuvres/double_lane_change_60kmh.yaml",
        "chassis_case": root / "chassis/flatbed_torsion_test.yaml",
        "field_test": root / "chassis/flatbed.yaml",
    }
    cases = []
    for kind in KINDS:
        made = 0
        tries = 0
        while made < per_kind and tries < per_kind * 20:
            tries += 1
            base = by_kind[kind][tries % len(by_kind[kind])]
            if kind == "tyre":
                c = _tir_case(base, root, TIR_MUTATIONS[tries % len(TIR_MUTATIONS)], rng)
            else:
                ops = TREE_MUTATIONS + TEXT_MUTATIONS
                op = ops[tries % len(ops)] if tries < len(ops) else rng.choice(ops)
                if op in TEXT_MUTATIONS and base.prefix:  # a part of a file of another kind
                    op = rng.choice(TREE_MUTATIONS)
                c = (
                    _text_case(base, root, op, rng, others[kind])
                    if op in TEXT_MUTATIONS
                    else _tree_case(base, root, op, rng)
                )
            if c is not None:
                cases.append(c)
                made += 1
    return cases + _semantic(root)


# ------------------------------------------------------------------------------ judge


class _TimeLimitError(Exception):
    pass


class _StartedError(Exception):
    """Raised by the stand-in for ``simulate``: the run started, nothing was stepped."""


@contextlib.contextmanager
def _time_limit(seconds: float):
    def alarm(signum, frame):
        raise _TimeLimitError

    old = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


class Judge:
    """Runs cases in the tree at ``root`` (made by :func:`build_tree`)."""

    def __init__(self, root: Path):
        from typer.testing import CliRunner

        from truckdyn.describe.vehicle import shipped_vehicle
        from truckdyn.run.simulation import prepare

        self.root = root
        self.runner = CliRunner()
        self.vm = prepare(shipped_vehicle("tractor_semitrailer_4x2"), "rigid")
        self._warm_up()

    def _warm_up(self) -> None:
        """Run each command once on shipped files, outside the time limit: Numba compiles
        its kernels (minutes, from a fresh clone) on first use, and an alarm in the middle of
        a compilation would leave nothing cached."""
        from truckdyn.cli import app
        from truckdyn.describe.manoeuvre import load_manoeuvre
        from truckdyn.run.simulation import start_run

        for args in (
            ["tyre", "check", str(self.root / "tyres" / "CityBus_Pac02Tire.tir")],
            ["tyre", "check", str(self.root / "tyres" / "335_65R22_5_G275MSA_60psi.tir")],
            ["chassis", "solve", str(self.root / "chassis" / "flatbed.yaml")],
            ["vehicle", "check", str(self.root / "vehicles" / "b_double.yaml")],
        ):
            self.runner.invoke(app, args)
        for man in sorted((self.root / "manoeuvres").glob("*.yaml")):
            start_run(self.vm, load_manoeuvre(man))

    # each returns ("accepted" | "refused" | "failed" | "error", message)
    def _cli(self, args: list[str]) -> tuple[str, str]:
        import truckdyn.run.simulation as simulation
        from truckdyn.cli import app

        vm = self.vm

        def fake_simulate(_vm, man, dt=None, **_):
            simulation.start_run(vm, man, dt)
            raise _StartedError

        saved = simulation.prepare, simulation.simulate
        simulation.prepare = lambda *a, **k: vm
        simulation.simulate = fake_simulate
        try:
            r = self.runner.invoke(app, args)
        finally:
            simulation.prepare, simulation.simulate = saved
        text = r.output
        if isinstance(r.exception, _TimeLimitError):
            raise r.exception
        if isinstance(r.exception, _StartedError) or r.exit_code == 0:
            return "accepted", text
        if r.exception is not None and not isinstance(r.exception, SystemExit):
            return "error", f"{type(r.exception).__name__}: {r.exception}"
        return ("refused" if r.exit_code == 2 else "failed"), text

    def _api(self, case: Case) -> tuple[str, str]:
        from truckdyn.describe.files import SpecError

        entry = self.root / case.entry
        try:
            if case.kind in ("vehicle", "part", "module"):
                from truckdyn.describe.vehicle import load_vehicle

                c = load_vehicle(entry)
                try:
                    from truckdyn.assemble.modules import check_tyres
                except ImportError:  # an older truckdyn, judged by scripts/fuzz_report.py
                    return "accepted", ""
                check_tyres(c)
            elif case.kind in ("manoeuvre", "driver", "road"):
                from truckdyn.describe.manoeuvre import load_manoeuvre
                from truckdyn.run.simulation import start_run

                if case.target != case.entry:
                    from truckdyn.describe.road import load_road
                    from truckdyn.road.build import build_road

                    build_road(load_road(self.root / case.target))
                start_run(self.vm, load_manoeuvre(entry))
            elif case.kind == "tyre":
                from truckdyn.tyres import load_tir

                load_tir(entry)
            elif case.kind == "chassis_case":
                from truckdyn.chassis.case import load_case

                load_case(entry)
            else:
                from truckdyn.describe.field_tests import read_field_test

                read_field_test(entry)
        except SpecError as err:
            return "refused", str(err)
        except _TimeLimitError:
            raise
        except Exception as err:
            return "error", f"{type(err).__name__}: {err}"
        return "accepted", ""

    def _args(self, case: Case) -> list[str]:
        entry = str(self.root / case.entry)
        if case.kind in ("vehicle", "part", "module"):
            return ["vehicle", "check", entry]
        if case.kind in ("manoeuvre", "driver", "road"):
            out = str(self.root / "out" / "r.parquet")
            return ["run", "tractor_semitrailer_4x2", entry, "-o", out]
        if case.kind == "tyre":
            return ["tyre", "check", entry]
        if case.kind == "chassis_case":
            return ["chassis", "solve", entry]
        return ["chassis", "identify", entry]

    def _names(self, case: Case, message: str) -> bool:
        """Whether ``message`` names the case's file and, for an impossible mutation, its
        field (a mutation that may be valid can be refused by a check of the whole file, which
        names the file and the physical reason: axles lifting off, a singular fit)."""
        if Path(case.target).name not in message:
            return False
        if case.key is None or not case.impossible:
            return True
        return any(k in message or k.rstrip("s") in message for k in (case.key, *case.keys))

    def judge(self, case: Case) -> Outcome:
        """Write the case's files, run it, put the shipped files back; the outcome."""
        saved = {}
        for rel, content in case.files.items():
            p = self.root / rel
            saved[rel] = p.read_bytes() if p.exists() else None
            p.write_bytes(content)
        start = time.perf_counter()
        runs = []
        try:
            with _time_limit(TIME_LIMIT):
                runs = [self._cli(self._args(case)), self._api(case)]
        except _TimeLimitError:
            return Outcome(case, "hang", f"over {TIME_LIMIT} s", TIME_LIMIT)
        finally:
            for rel, content in saved.items():
                p = self.root / rel
                if content is None:
                    p.unlink()
                else:
                    p.write_bytes(content)
        seconds = time.perf_counter() - start
        return Outcome(
            case, _classify(case, runs, self._names), _detail(runs), seconds, [r[0] for r in runs]
        )


def _detail(runs) -> str:
    return " | ".join(f"{s}: {m.strip()[:300]}" for s, m in runs if s != "accepted")


def _classify(case: Case, runs, names) -> str:
    ranks = {o: i for i, o in enumerate(OUTCOMES)}
    results = []
    for status, message in runs:
        if status == "error":
            results.append("traceback")
        elif status == "accepted":
            results.append("silent" if case.impossible else "valid")
        elif status == "failed":
            results.append(
                "late" if case.impossible else ("clean" if names(case, message) else "vague")
            )
        else:
            results.append("clean" if names(case, message) else "vague")
    return max(results, key=lambda o: ranks[o])


def tally(outcomes: list[Outcome]) -> dict[str, dict[str, int]]:
    """Counts of each outcome per kind of file."""
    table = {k: dict.fromkeys(OUTCOMES, 0) for k in KINDS}
    for o in outcomes:
        table[o.case.kind][o.outcome] += 1
    return table


def table_text(table: dict[str, dict[str, int]]) -> str:
    """The tally as a Markdown table with a total row."""
    head = "| kind | cases | " + " | ".join(OUTCOMES) + " |"
    lines = [head, "|" + "---|" * (len(OUTCOMES) + 2)]
    total = dict.fromkeys(OUTCOMES, 0)
    for kind, counts in table.items():
        lines.append(
            f"| {kind} | {sum(counts.values())} | "
            + " | ".join(str(counts[o]) for o in OUTCOMES)
            + " |"
        )
        for o in OUTCOMES:
            total[o] += counts[o]
    lines.append(
        f"| **total** | {sum(total.values())} | "
        + " | ".join(str(total[o]) for o in OUTCOMES)
        + " |"
    )
    return "\n".join(lines)
