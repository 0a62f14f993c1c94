"""Reader of TNO/ADAMS tyre property files (``.tir``) into validated SI parameter sets.

The format ("Tiem Orbit" / MDI property file, docs/tyres.md): ``[SECTION]`` headers,
``KEY = value`` lines, ``$`` comments (anywhere outside quotes), ``!`` header comments,
quoted strings, and tables (``[SHAPE]``, ``[BOTTOMING_CURVE]``, ``[DEFLECTION_LOAD_CURVE]``)
whose rows are numbers, optionally under a ``{col col}`` header. CRLF and mixed line ends are
accepted. The ``[UNITS]`` section converts the dimensional parameters (lengths, loads,
stiffnesses, speeds, pressures, angle ranges, table columns) to SI; Magic Formula coefficients
are dimensionless and are taken as written.

Every error is a :class:`TyreFileError` naming the file, the line and the key.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from truckdyn.describe.files import SpecError, read_text

from .params import DEFAULTS, PARAM_NAMES, REQUIRED, P


class TyreFileError(SpecError):
    """A ``.tir`` file that cannot be used: the message says file, line, key and reason."""


# ---------------------------------------------------------------- units
_LENGTH = {
    "meter": 1.0,
    "metre": 1.0,
    "m": 1.0,
    "millimeter": 1e-3,
    "millimetre": 1e-3,
    "mm": 1e-3,
    "centimeter": 1e-2,
    "cm": 1e-2,
    "kilometer": 1e3,
    "km": 1e3,
    "inch": 0.0254,
    "in": 0.0254,
    "foot": 0.3048,
    "ft": 0.3048,
}
_FORCE = {
    "newton": 1.0,
    "n": 1.0,
    "kilonewton": 1e3,
    "kn": 1e3,
    "pound_force": 4.4482216152605,
    "lbf": 4.4482216152605,
    "kg_force": 9.80665,
    "kgf": 9.80665,
}
_ANGLE = {
    "radian": 1.0,
    "radians": 1.0,
    "rad": 1.0,
    "degree": math.pi / 180,
    "degrees": math.pi / 180,
    "deg": math.pi / 180,
}
_MASS = {
    "kg": 1.0,
    "kilogram": 1.0,
    "gram": 1e-3,
    "g": 1e-3,
    "tonne": 1e3,
    "pound_mass": 0.45359237,
    "lbm": 0.45359237,
}
_TIME = {
    "second": 1.0,
    "sec": 1.0,
    "s": 1.0,
    "millisecond": 1e-3,
    "ms": 1e-3,
    "minute": 60.0,
    "min": 60.0,
    "hour": 3600.0,
    "h": 3600.0,
}
_PRESSURE = {
    "pascal": 1.0,
    "pa": 1.0,
    "kpa": 1e3,
    "kilopascal": 1e3,
    "mpa": 1e6,
    "bar": 1e5,
    "psi": 6894.757293168,
    "n/mm**2": 1e6,
}
_UNIT_TABLES = {
    "LENGTH": _LENGTH,
    "FORCE": _FORCE,
    "ANGLE": _ANGLE,
    "MASS": _MASS,
    "TIME": _TIME,
    "PRESSURE": _PRESSURE,
}

# dimension of each dimensional parameter as exponents of (length, force, angle, mass, time,
# pressure); keys not listed are dimensionless
_L, _F, _A, _M, _T, _PR = (
    (1, 0, 0, 0, 0, 0),
    (0, 1, 0, 0, 0, 0),
    (0, 0, 1, 0, 0, 0),
    (0, 0, 0, 1, 0, 0),
    (0, 0, 0, 0, 1, 0),
    (0, 0, 0, 0, 0, 1),
)
_STIFF = (-1, 1, 0, 0, 0, 0)
_DAMP = (-1, 1, 0, 0, 1, 0)
_SPEED = (1, 0, 0, 0, -1, 0)
_INERTIA = (2, 0, 0, 1, 0, 0)
_DIMENSIONS: dict[str, tuple[int, ...]] = {
    **dict.fromkeys(
        (
            "UNLOADED_RADIUS",
            "WIDTH",
            "RIM_RADIUS",
            "RIM_WIDTH",
            "BOTTOMING_RADIUS",
            "BOTTOM_OFFST",
            "MC_CONTOUR_A",
            "MC_CONTOUR_B",
            "ROAD_INCREMENT",
            "ELLIPS_MAX_STEP",
        ),
        _L,
    ),
    **dict.fromkeys(("FNOMIN", "FZMIN", "FZMAX"), _F),
    **dict.fromkeys(
        ("VERTICAL_STIFFNESS", "BOTTOM_STIFF", "LONGITUDINAL_STIFFNESS", "LATERAL_STIFFNESS"),
        _STIFF,
    ),
    **dict.fromkeys(("VERTICAL_DAMPING",), _DAMP),
    **dict.fromkeys(("LONGVL", "VXLOW"), _SPEED),
    **dict.fromkeys(("INFLPRES", "NOMPRES", "PRESMIN", "PRESMAX", "IP", "IP_NOM"), _PR),
    **dict.fromkeys(("ALPMIN", "ALPMAX", "CAMMIN", "CAMMAX"), _A),
    **dict.fromkeys(("MASS", "BELT_MASS"), _M),
    **dict.fromkeys(("IXX", "IYY", "BELT_IXX", "BELT_IYY"), _INERTIA),
    "YAW_STIFFNESS": (1, 1, -1, 0, 0, 0),
    "GRAVITY": (1, 0, 0, 0, -2, 0),
}
# table sections: column dimensions (penetration → length, load → force)
_TABLES = {"SHAPE": ((), ()), "BOTTOMING_CURVE": (_L, _F), "DEFLECTION_LOAD_CURVE": (_L, _F)}

# sections whose keys are metadata, not model parameters
_META_SECTIONS = {"MDI_HEADER", "UNITS", "MODEL", "GOODYEAR"}

_NUMBER = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eEdD][-+]?\d+)?$")
_KEYVAL = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)\s*=\s*(.*)$")


@dataclass(frozen=True)
class TirEntry:
    """One ``KEY = value`` of a file: the value as written (number or string) and its line."""

    value: float | str
    line: int


@dataclass(frozen=True)
class TirFile:
    """The raw content of a ``.tir`` file: sections of entries and tables, before units."""

    path: str
    sections: dict[str, dict[str, TirEntry]]
    tables: dict[str, tuple[np.ndarray, int]] = field(default_factory=dict)
    section_lines: dict[str, int] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)


def _strip_comment(text: str) -> str:
    """``text`` up to the first ``$`` outside single quotes."""
    inside = False
    for i, ch in enumerate(text):
        if ch == "'":
            inside = not inside
        elif ch == "$" and not inside:
            return text[:i]
    return text


def _parse_value(raw: str, where: str) -> float | str:
    raw = raw.strip()
    if not raw:
        raise TyreFileError(f"{where}: missing value after '='")
    if raw[0] == "'":
        if len(raw) < 2 or raw[-1] != "'" or "'" in raw[1:-1]:
            raise TyreFileError(f"{where}: unterminated or malformed quoted string {raw!r}")
        return raw[1:-1]
    if _NUMBER.match(raw):
        value = float(raw.replace("d", "e").replace("D", "e"))
        if not math.isfinite(value):
            raise TyreFileError(f"{where}: value {raw!r} is not finite")
        return value
    if re.fullmatch(r"[A-Za-z_][A-Za-z0-9_.]*", raw):
        return raw  # unquoted word, e.g. FILE_FORMAT = ASCII
    raise TyreFileError(
        f"{where}: cannot read value {raw!r} (expected a number or a quoted string)"
    )


def read_tir(path: str | Path, text: str | None = None) -> TirFile:
    """Parse ``path`` (or ``text``, reported as coming from ``path``) into raw sections."""
    path = str(path)
    if text is None:
        text = read_text(path, TyreFileError)
    if not re.search(r"^\s*\[", text, re.M) and re.search(r"^[A-Za-z_]\w*\s*:", text, re.M):
        raise TyreFileError(
            f"{path}: a YAML file, not a tyre property file (.tir: [SECTION] "
            "headers over KEY = value lines)"
        )
    sections: dict[str, dict[str, TirEntry]] = {}
    tables: dict[str, tuple[list[list[float]], int]] = {}
    notes: list[str] = []
    section_lines: dict[str, int] = {}
    current: str | None = None
    for n, line in enumerate(re.split(r"\r\n|\r|\n", text), start=1):
        stripped = line.strip()
        if not stripped or stripped[0] in "!$":
            continue
        body = _strip_comment(stripped).strip()
        if not body:
            continue
        if body[0] == "[":
            m = re.fullmatch(r"\[([A-Za-z0-9_]+)\]", body)
            if not m:
                raise TyreFileError(f"{path}:{n}: malformed section header {body!r}")
            current = m.group(1).upper()
            if current in tables:
                # seen in a shipped FEDA file: the first table is kept, the repeat noted
                notes.append(
                    f"line {n}: [{current}] given again (first on line {tables[current][1]}); "
                    "the first is used"
                )
                current = "(repeated table)"
                tables[current] = ([], n)
                continue
            if current in sections:
                raise TyreFileError(f"{path}:{n}: section [{current}] appears twice")
            if current in _TABLES:
                tables[current] = ([], n)
            else:
                sections[current] = {}
            section_lines[current] = n
            continue
        where = f"{path}:{n}"
        if current is None:
            raise TyreFileError(f"{where}: {body.split('=')[0].strip()!r} before any [SECTION]")
        if current in tables:
            if body[0] == "{":
                if not body.endswith("}"):
                    raise TyreFileError(f"{where}: [{current}]: malformed table header {body!r}")
                continue
            cells = body.split()
            if not all(_NUMBER.match(c) for c in cells):
                raise TyreFileError(f"{where}: [{current}]: table row {body!r} is not numbers")
            row = [float(c.replace("d", "e").replace("D", "e")) for c in cells]
            rows = tables[current][0]
            if current == "(repeated table)":
                continue
            if rows and len(row) != len(rows[0]):
                raise TyreFileError(
                    f"{where}: [{current}]: expected {len(rows[0])} columns, got {len(row)}"
                )
            rows.append(row)
            continue
        if body[0] == "{":
            continue  # a table header inside an unknown table section; its rows are skipped
        m = _KEYVAL.match(body)
        if not m:
            if all(_NUMBER.match(c) for c in body.split()):
                continue  # row of an unknown table section
            raise TyreFileError(f"{where}: [{current}]: expected KEY = value, got {body!r}")
        key = m.group(1).upper()
        where = f"{where}: [{current}] {key}"
        if key in sections[current]:
            first = sections[current][key].line
            raise TyreFileError(f"{where}: key given twice (first on line {first})")
        sections[current][key] = TirEntry(_parse_value(m.group(2), where), n)
    out_tables = {}
    tables.pop("(repeated table)", None)
    for name, (rows, n) in tables.items():
        if not rows:
            raise TyreFileError(f"{path}:{n}: [{name}]: table has no rows")
        out_tables[name] = (np.array(rows, dtype=float), n)
    return TirFile(path, sections, out_tables, section_lines, notes)


# ---------------------------------------------------------------- validated tyre
VERSIONS = {5: 52, 6: 52, 21: 52, 61: 61, 62: 62}


@dataclass(frozen=True, eq=False)
class MagicFormulaTyre:
    """A Magic Formula tyre read from a ``.tir`` file, in SI units and ISO-W axes.

    ``params`` is the flat coefficient vector the kernels use (index with
    :data:`truckdyn.tyres.params.P`); ``version`` is 52 (MF 5.2 / PAC2002 / MF-Tyre 5.0),
    61 or 62. ``tyreside`` is the side the file was measured on ('LEFT', 'RIGHT',
    'UNKNOWN' — taken as 'LEFT' — or 'SYMMETRIC'; see
    :func:`truckdyn.tyres.model.measured_side`); ``fe_method`` is the file's choice of the
    friction-ellipse combination.
    """

    path: str
    version: int
    fittyp: int | None
    params: np.ndarray
    tyreside: str
    fe_method: bool
    use_mode: int | None
    property_file_format: str | None
    tables: dict[str, np.ndarray]
    given: frozenset[str]
    unused: tuple[str, ...]
    notes: tuple[str, ...] = ()
    kind: int = 0  # truckdyn.tyres.kernel.KIND_MF

    def __getitem__(self, name: str) -> float:
        """The SI value of parameter ``name`` (its default when the file does not give it)."""
        try:
            return float(self.params[P[name]])
        except KeyError:
            raise KeyError(f"unknown tyre parameter {name!r}") from None

    @property
    def name(self) -> str:
        return Path(self.path).stem


def _units(raw: TirFile) -> dict[str, float]:
    out = {}
    given = raw.sections.get("UNITS", {})
    for name, table in _UNIT_TABLES.items():
        entry = given.get(name)
        if entry is None:
            out[name] = 1.0
            continue
        where = f"{raw.path}:{entry.line}: [UNITS] {name}"
        if not isinstance(entry.value, str):
            raise TyreFileError(f"{where}: expected a unit name in quotes, got {entry.value!r}")
        key = entry.value.strip().lower()
        if key not in table:
            raise TyreFileError(
                f"{where}: unknown unit {entry.value!r} (known: {', '.join(sorted(table))})"
            )
        out[name] = table[key]
    return out


def _factor(units: dict[str, float], dims: tuple[int, ...]) -> float:
    f = 1.0
    for name, e in zip(_UNIT_TABLES, dims, strict=True):
        f *= units[name] ** e
    return f


def load_tir(path: str | Path, text: str | None = None) -> MagicFormulaTyre:
    """Read and validate a ``.tir`` file into a :class:`MagicFormulaTyre` (SI, ISO-W)."""
    raw = read_tir(path, text)
    units = _units(raw)
    model = raw.sections.get("MODEL", {})

    def meta(key: str, kind: type) -> tuple[object, str]:
        entry = model.get(key)
        if entry is None:
            return None, ""
        where = f"{raw.path}:{entry.line}: [MODEL] {key}"
        if kind is str and not isinstance(entry.value, str):
            raise TyreFileError(f"{where}: expected a quoted string, got {entry.value!r}")
        if kind is int:
            if isinstance(entry.value, str) or entry.value != int(entry.value):
                raise TyreFileError(f"{where}: expected an integer, got {entry.value!r}")
            return int(entry.value), where
        return entry.value, where

    fittyp, where_fit = meta("FITTYP", int)
    fmt, _ = meta("PROPERTY_FILE_FORMAT", str)
    if fittyp is None:
        if fmt is None or fmt.upper() not in ("PAC2002", "MF_05", "MF_52", "PAC2002_52"):
            line = raw.section_lines.get("MODEL")
            raise TyreFileError(
                f"{raw.path}{f':{line}' if line else ''}: [MODEL] FITTYP: missing (required unless "
                "PROPERTY_FILE_FORMAT is 'PAC2002' or 'MF_05')"
            )
        version = 52
    elif fittyp not in VERSIONS:
        raise TyreFileError(
            f"{where_fit}: unsupported FITTYP {fittyp} (supported: 5, 6, 21, 61, 62)"
        )
    else:
        version = VERSIONS[fittyp]
    side, where_side = meta("TYRESIDE", str)
    side = (side or "UNKNOWN").upper()
    if side not in ("LEFT", "RIGHT", "UNKNOWN", "SYMMETRIC"):
        raise TyreFileError(
            f"{where_side}: expected 'LEFT', 'RIGHT', 'UNKNOWN' or 'SYMMETRIC', got {side!r}"
        )
    fe, where_fe = meta("FE_METHOD", str)
    fe = (fe or "NO").upper()
    if fe not in ("YES", "NO"):
        raise TyreFileError(f"{where_fe}: expected 'YES' or 'NO', got {fe!r}")
    use_mode, _ = meta("USE_MODE", int)

    params = np.array([DEFAULTS[n] for n in PARAM_NAMES], dtype=float)
    given: set[str] = set()
    unused: list[str] = []
    seen: dict[str, str] = {}
    for section, entries in raw.sections.items():
        if section in _META_SECTIONS and section != "MODEL":
            continue
        for key, entry in entries.items():
            name = key
            if section == "TIRE_CONDITIONS" and key in ("IP", "IP_NOM"):
                name = "INFLPRES" if key == "IP" else "NOMPRES"  # Chrono's PAC2002 spelling
            if section == "MODEL" and name not in ("LONGVL", "VXLOW"):
                continue
            where = f"{raw.path}:{entry.line}: [{section}] {key}"
            if name in seen and name != "MASS":
                raise TyreFileError(f"{where}: also given in [{seen[name]}]")
            seen[name] = section
            if name not in P.__members__ or name.startswith("SIMPLE_"):
                unused.append(key)
                continue
            if isinstance(entry.value, str):
                raise TyreFileError(f"{where}: expected a number, got {entry.value!r}")
            params[P[name]] = entry.value * _factor(units, _DIMENSIONS.get(key, (0,) * 6))
            given.add(name)
    for name, section in REQUIRED.items():
        if name not in given:
            line = raw.section_lines.get(section)
            where = f"{raw.path}:{line}: [{section}]" if line else f"{raw.path}: [{section}]"
            raise TyreFileError(f"{where} {name}: required parameter is missing")
    for name, where_key, positive in (
        ("FNOMIN", "[VERTICAL]", True),
        ("UNLOADED_RADIUS", "[DIMENSION]", True),
        ("VERTICAL_STIFFNESS", "[VERTICAL]", True),
        ("LONGVL", "[MODEL]", True),
    ):
        if positive and not params[P[name]] > 0:
            line = _line_of(raw, name)
            raise TyreFileError(
                f"{raw.path}:{line}: {where_key} {name}: must be positive, got {params[P[name]]}"
            )
    if version != 52 and "NOMPRES" in given and not params[P.NOMPRES] > 0:
        raise TyreFileError(f"{raw.path}:{_line_of(raw, 'NOMPRES')}: NOMPRES: must be positive")
    if version != 52 and "INFLPRES" not in given:
        params[P.INFLPRES] = params[P.NOMPRES]
    for lo, hi in (
        ("FZMIN", "FZMAX"),
        ("KPUMIN", "KPUMAX"),
        ("ALPMIN", "ALPMAX"),
        ("CAMMIN", "CAMMAX"),
        ("PRESMIN", "PRESMAX"),
    ):
        if lo in given and hi in given and not params[P[lo]] <= params[P[hi]]:
            raise TyreFileError(
                f"{raw.path}:{_line_of(raw, lo)}: {lo}: must not exceed {hi} "
                f"({params[P[lo]]} > {params[P[hi]]})"
            )
    _plausible(raw, params, given)
    tables = {}
    for name, (values, line) in raw.tables.items():
        dims = _TABLES[name]
        if dims[0]:
            if values.shape[1] != 2:
                raise TyreFileError(
                    f"{raw.path}:{line}: [{name}]: expected 2 columns (pen fz), got "
                    f"{values.shape[1]}"
                )
            values = values * np.array([_factor(units, d) for d in dims])
            if np.any(np.diff(values[:, 0]) <= 0):
                raise TyreFileError(
                    f"{raw.path}:{line}: [{name}]: penetrations must increase row by row"
                )
            if np.any(np.diff(values[:, 1]) < 0):
                raise TyreFileError(
                    f"{raw.path}:{line}: [{name}]: the load must not fall as the deflection grows"
                )
        tables[name] = values
    return MagicFormulaTyre(
        path=raw.path,
        version=version,
        fittyp=fittyp,
        params=params,
        tyreside=side,
        fe_method=fe == "YES",
        use_mode=use_mode,
        property_file_format=fmt,
        tables=tables,
        given=frozenset(given),
        unused=tuple(unused),
        notes=tuple(raw.notes),
    )


#: plausible ranges of tyre parameters (SI), any heavy-vehicle tyre inside (docs/file-formats.md,
#: Plausibility): (low, high, low included, high included)
TYRE_BOUNDS = {
    "VXLOW": (1.0e-3, 100.0, True, True),
    "LONGVL": (0.1, 100.0, True, True),
    "WIDTH": (0.05, 2.0, True, True),
    "VERTICAL_STIFFNESS": (1.0e4, 1.0e13, True, True),
    "VERTICAL_DAMPING": (0.0, 1.0e6, True, True),
    "FNOMIN": (100.0, 1.0e6, True, True),
    "UNLOADED_RADIUS": (0.1, 2.0, True, True),
    "RIM_RADIUS": (0.0, 2.0, True, True),
    "NOMPRES": (1.0e4, 2.0e6, True, True),
    "INFLPRES": (1.0e4, 2.0e6, True, True),
    "LMUX": (0.0, 10.0, False, True),
    "LMUY": (0.0, 10.0, False, True),
    "PEY1": (-math.inf, 1.0, True, True),
}


def _plausible(raw: TirFile, params: np.ndarray, given: set[str]) -> None:
    """A :class:`TyreFileError` naming the key if a parameter is one no tyre has."""

    def fail(name: str, reason: str) -> None:
        section = next((s for s, e in raw.sections.items() if name in e), "?")
        raise TyreFileError(f"{raw.path}:{_line_of(raw, name)}: [{section}] {name}: {reason}")

    for name, (lo, hi, lo_in, hi_in) in TYRE_BOUNDS.items():
        if name not in given:
            continue  # the default (a WIDTH of 0 where the file gives none: unused)
        v = params[P[name]]
        if not ((v >= lo if lo_in else v > lo) and (v <= hi if hi_in else v < hi)):
            rng = f"{'[' if lo_in else '('}{lo:g}, {hi:g}{']' if hi_in else ')'}"
            fail(
                name,
                f"{v:g} is outside the plausible range {rng} (SI; docs/file-formats.md, "
                "Plausibility)",
            )
    for name in ("PCX1", "PCY1"):
        if name in given and params[P[name]] == 0.0:
            fail(
                name,
                "must not be zero (the Magic Formula's shape factor C: zero gives no "
                "force at any slip)",
            )
    if "RIM_RADIUS" in given and not params[P.RIM_RADIUS] < params[P.UNLOADED_RADIUS]:
        fail(
            "RIM_RADIUS",
            f"{params[P.RIM_RADIUS]:g} m is not below UNLOADED_RADIUS "
            f"{params[P.UNLOADED_RADIUS]:g} m",
        )


def _line_of(raw: TirFile, name: str) -> int | str:
    for entries in raw.sections.values():
        if name in entries:
            return entries[name].line
    return "?"
