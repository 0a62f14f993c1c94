"""Reading spec files: YAML with YAML 1.2 numbers, strict pydantic validation, clear errors.

Every error is a :class:`SpecError` whose message names the file, the key path
(``supports[1].kz``) and what is wrong, never a traceback from deep inside.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ConfigDict, ValidationError

M = TypeVar("M", bound=BaseModel)


class SpecError(ValueError):
    """A spec file that cannot be used: the message says file, key path and reason."""


class StrictModel(BaseModel):
    """Base of every spec: unknown keys are errors, numbers must be finite, no coercion
    of strings into numbers."""

    model_config = ConfigDict(extra="forbid", strict=True, allow_inf_nan=False, frozen=True)


class _Loader(yaml.SafeLoader):
    """SafeLoader that reads ``2.0e7`` as a number (YAML 1.2) and rejects duplicate keys."""


_FLOAT_12 = re.compile(
    r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
    |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
    |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
    |[-+]?\.(?:inf|Inf|INF)
    |\.(?:nan|NaN|NAN))$""",
    re.X,
)
_Loader.yaml_implicit_resolvers = {
    k: [(tag, rx) for tag, rx in v if tag != "tag:yaml.org,2002:float"]
    for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_Loader.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT_12, list("-+0123456789."))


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


def read_yaml(path: str | Path) -> Any:
    """The parsed content of a YAML file; a :class:`SpecError` if it cannot be read."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as err:
        raise SpecError(f"{path}: cannot read: {err.strerror or err}") from None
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


def _describe(error: dict) -> str:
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
            where = key_path(tuple(p for p in e["loc"] if not _is_union_tag(p)))
            if where in seen:
                continue
            seen.add(where)
            lines.append(f"{where}: {_describe(e)}")
        body = lines[0] if len(lines) == 1 else "\n  " + "\n  ".join(lines)
        raise SpecError(f"{path}: {body}") from None


def _is_union_tag(part: object) -> bool:
    return isinstance(part, str) and (
        any(ch in part for ch in "[](),'") or part in {"float", "int", "str", "bool"}
        or part.startswith("function-")
    )


def load(model: type[M], path: str | Path) -> M:
    """Read and validate a spec file."""
    return validate(model, read_yaml(path), path)
