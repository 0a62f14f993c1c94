"""Reading spec files: YAML with YAML 1.2 numbers, strict pydantic validation, clear errors.

Every error is a :class:`SpecError` whose message names the file, the key path
(``supports[1].kz``) and what is wrong, never a traceback from deep inside.
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Annotated, Any, Literal, TypeVar

import yaml
from pydantic import BaseModel, BeforeValidator, ConfigDict, ValidationError

M = TypeVar("M", bound=BaseModel)

Number = float | int


def finite_number(value: object) -> float | None:
    """``value`` as a float if it is a finite number (not a bool), else None."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        return None
    return float(value) if math.isfinite(value) else None


def pairs_table(value: object, what: str) -> list[list[float]]:
    """A non-empty ``[[a, b], ...]`` table of finite numbers, or a ValueError saying ``what``
    was expected."""
    if not isinstance(value, list) or not value:
        raise ValueError(f"expected {what}")
    rows = []
    for row in value:
        pair = [finite_number(v) for v in row] if isinstance(row, list) else []
        if len(pair) != 2 or None in pair:
            raise ValueError(f"expected {what}; the row {row!r} is not two finite numbers")
        rows.append(pair)
    return rows


def _property(value: object) -> float | list[list[float]]:
    v = finite_number(value)
    if v is not None:
        return v
    return pairs_table(value, "a finite number or a table [[x_from, value], ...]")


#: a property along a chassis: a number, or a piecewise-constant table [[x_from, value], ...]
Property = Annotated[float | list[list[float]], BeforeValidator(_property)]


def _no_bool(value: object) -> object:
    if isinstance(value, bool):
        raise ValueError(f"unsupported schema_version {value!r} (this truckdyn reads 1)")
    return value


#: ``schema_version: 1``: the integer 1 (``true`` equals 1 in Python, and is refused)
SchemaVersion = Annotated[Literal[1], BeforeValidator(_no_bool)]


class SpecError(ValueError):
    """A spec file that cannot be used: the message says file, key path and reason."""


class SolveError(RuntimeError):
    """A valid input whose solve fails for a physical reason (no static equilibrium, a run
    that cannot start): the message names the file and the reason. The command line prints
    it in one line and exits with 1."""


class StrictModel(BaseModel):
    """Base of every spec: unknown keys are errors, numbers must be finite, no coercion
    of strings into numbers."""

    model_config = ConfigDict(extra="forbid", strict=True, allow_inf_nan=False, frozen=True)


class _Loader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):
    """Safe loader (LibYAML's parser where installed) that reads ``2.0e7`` as a number and
    only true/false as booleans (YAML 1.2, not 1.1's yes/no/on/off), and rejects duplicate
    keys."""


_FLOAT_12 = re.compile(
    r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
    |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
    |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
    |[-+]?\.(?:inf|Inf|INF)
    |\.(?:nan|NaN|NAN))$""",
    re.X,
)
_BOOL_12 = re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$")
_Loader.yaml_implicit_resolvers = {
    k: [
        (tag, rx)
        for tag, rx in v
        if tag not in ("tag:yaml.org,2002:float", "tag:yaml.org,2002:bool")
    ]
    for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_Loader.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT_12, list("-+0123456789."))
_Loader.add_implicit_resolver("tag:yaml.org,2002:bool", _BOOL_12, list("tTfF"))


def _construct_mapping(loader: _Loader, node: yaml.MappingNode, deep: bool = False) -> dict:
    mapping = {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=deep)
        if key in mapping:
            raise yaml.constructor.ConstructorError(
                None, None, f"duplicate key {key!r}", key_node.start_mark
            )
        mapping[key] = loader.construct_object(value_node, deep=deep)
    return mapping


_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def read_text(path: str | Path, error: type[SpecError] = SpecError) -> str:
    """The content of a UTF-8 text file; an ``error`` naming the file if it cannot be read or
    is not UTF-8 text (a binary file, UTF-16, a NUL byte)."""
    try:
        data = Path(path).read_bytes()
    except OSError as err:
        raise error(f"{path}: cannot read: {err.strerror or err}") from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        text = None
    if text is None or "\x00" in text:
        raise error(f"{path}: not a UTF-8 text file")
    return text


def looks_like_tir(text: str) -> bool:
    """Whether ``text`` is a TNO/ADAMS tyre property file: a line ``[MDI_HEADER]``,
    ``[UNITS]``, ``[MODEL]``, ``[DIMENSION]`` or ``[VERTICAL]``, or ``FILE_TYPE = 'tir'``."""
    return bool(
        re.search(
            r"^\s*\[(?:MDI_HEADER|UNITS|MODEL|DIMENSION|VERTICAL)\]\s*$"
            r"|^\s*FILE_TYPE\s*=\s*'?tir",
            text,
            re.M | re.I,
        )
    )


def read_yaml(path: str | Path) -> Any:
    """The parsed content of a YAML file; a :class:`SpecError` if it cannot be read, is not
    UTF-8 text, or is a tyre property file."""
    path = Path(path)
    text = read_text(path)
    if path.suffix.lower() == ".tir" or looks_like_tir(text):
        raise SpecError(
            f"{path}: a tyre property file (.tir), not a YAML file; a .tir is "
            "named from an axle's tyre: {file: NAME.tir}"
        )
    try:
        return yaml.load(text, Loader=_Loader)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
        problem = getattr(err, "problem", None) or str(err)
        raise SpecError(f"{path}{where}: not valid YAML: {problem}") from None


def key_path(loc: tuple) -> str:
    """``('supports', 1, 'kz')`` → ``supports[1].kz``."""
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out or "(top level)"


def describe_error(error: dict) -> str:
    """One pydantic error in words (unknown key, missing key, the reason and the value)."""
    kind = error["type"]
    if kind == "extra_forbidden":
        return "unknown key"
    if kind == "missing":
        return "required key is missing"
    if kind == "literal_error" and error["loc"] and error["loc"][-1] == "schema_version":
        return f"unsupported schema_version {error['input']!r} (this truckdyn reads 1)"
    msg = error["msg"].removeprefix("Value error, ")
    return f"{msg} (got {error['input']!r})" if "input" in error else msg


def validate(model: type[M], data: Any, path: str | Path) -> M:
    """``data`` validated as ``model``; errors name ``path`` and every failing key path."""
    if not isinstance(data, dict):
        raise SpecError(f"{path}: expected a mapping of keys at the top level")
    try:
        return model.model_validate(data)
    except ValidationError as err:
        lines = []
        seen = set()
        for e in err.errors():
            # a union reports once per alternative, under the alternative's type name
            where = key_path(tuple(p for p in e["loc"] if not is_union_tag(p)))
            if where in seen:
                continue
            seen.add(where)
            lines.append(f"{where}: {describe_error(e)}")
        body = lines[0] if len(lines) == 1 else "\n  " + "\n  ".join(lines)
        raise SpecError(f"{path}: {body}") from None


def is_union_tag(part: object) -> bool:
    """Whether a part of a pydantic error location names a union alternative, not a key."""
    return isinstance(part, str) and (
        any(ch in part for ch in "[](),'")
        or part in {"float", "int", "str", "bool"}
        or part.startswith("function-")
    )


def load(model: type[M], path: str | Path) -> M:
    """Read and validate a spec file."""
    return validate(model, read_yaml(path), path)
