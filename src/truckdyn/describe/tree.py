"""Spec files as trees: the strict base model of every file kind (an unknown key is reported
with the keys allowed there), models told apart by ``kind``, ``include:`` resolved into one
tree that remembers the file each key was written in, and validation errors turned into one
:class:`SpecError` naming file and key path per problem."""

from __future__ import annotations

import difflib
from collections.abc import Mapping
from pathlib import Path
from typing import Annotated, Any, TypeVar, Union, get_args

from pydantic import Discriminator, Tag, ValidationError, model_validator

from truckdyn.describe.files import (
    SpecError,
    StrictModel,
    describe_error,
    is_union_tag,
    key_path,
    read_yaml,
)
from truckdyn.describe.keypaths import KeyPathError, assign_all

SCHEMA_VERSION = 1


class _UnknownKey:
    """Stands in for the value of an unknown key, carrying the message that names the keys
    allowed there; pydantic still reports the key (extra="forbid") with all other errors."""

    def __init__(self, reason: str) -> None:
        self.reason = reason


class Spec(StrictModel):
    """Base of the vehicle-file models: an unknown key is reported with the keys that are
    allowed there (and a hint when it differs only by ``_deg``)."""

    @model_validator(mode="before")
    @classmethod
    def _known_keys(cls, data: Any) -> Any:
        fields = cls.model_fields
        if isinstance(data, dict) and not set(data) <= set(fields):
            return {
                k: v if k in fields else _UnknownKey(_unknown_key(str(k), fields))
                for k, v in data.items()
            }
        return data


def _unknown_key(key: str, fields: dict) -> str:
    if f"{key}_deg" in fields:
        hint = f" (this angle is given in degrees as {key}_deg)"
    elif key.endswith("_deg") and key.removesuffix("_deg") in fields:
        hint = f" (this quantity is in SI units: {key.removesuffix('_deg')})"
    elif key.endswith("_deg"):
        hint = " (degrees are accepted only under the keys ending _deg listed here)"
    else:
        close = difflib.get_close_matches(key, list(fields), n=1)
        hint = f" (did you mean {close[0]}?)" if close else ""
    return f"unknown key{hint}; keys here are: {', '.join(fields)}"


def kinds(*models: type[Spec]) -> tuple[dict[str, type[Spec]], Any]:
    """The registry ``{kind: model}`` of models told apart by their ``kind`` literal, and
    the discriminated union that validates any of them."""
    registry = {get_args(m.model_fields["kind"].annotation)[0]: m for m in models}
    choices = tuple(Annotated[m, Tag(k)] for k, m in registry.items())
    tag = Discriminator(
        _kind_of,
        custom_error_type="unknown_kind",
        custom_error_message=f"expected kind to be one of: {', '.join(registry)}",
    )
    return registry, Annotated[Union[choices], tag]  # noqa: UP007


def _kind_of(value: Any) -> Any:
    return value.get("kind") if isinstance(value, dict) else getattr(value, "kind", None)


class Sources:
    """Includes resolved into one tree, remembering in which file every key was written."""

    def __init__(self, root: Path) -> None:
        self.origins: dict[tuple, tuple[Path, tuple]] = {}
        self.sites: dict[tuple, tuple[Path, tuple]] = {}  # where each include was written
        self.targets: dict[tuple, Path] = {}  # the file included there
        self.parts: dict[Path, dict] = {}  # each included file is read once
        self.root = root

    def resolve(self, data: Any, file: Path, here: tuple, local: tuple, chain: tuple) -> Any:
        self.origins[here] = (file, local)
        if isinstance(data, list):
            return [
                self.resolve(v, file, (*here, i), (*local, i), chain) for i, v in enumerate(data)
            ]
        if not isinstance(data, dict):
            return data
        out: dict = {}
        if "include" in data:
            target = self._target(data["include"], file, (*local, "include"), chain)
            self.sites[here] = (file, local)
            self.targets[here] = target
            if target not in self.parts:
                self.parts[target] = self._part(target)
            out = self.resolve(self.parts[target], target, here, (), (*chain, target))
        for key, value in data.items():
            if key == "include":
                continue
            if key in out:  # an override of an included key: forget where the old one was
                for stale in [k for k in self.origins if k[: len(here) + 1] == (*here, key)]:
                    del self.origins[stale]
            out[key] = self.resolve(value, file, (*here, key), (*local, key), chain)
        return out

    def _target(self, value: Any, file: Path, local: tuple, chain: tuple) -> Path:
        where = f"{file}: {key_path(local)}"
        if not isinstance(value, str) or not value:
            raise SpecError(f"{where}: expected the path of a YAML file (got {value!r})")
        target = (file.parent / value).resolve()
        if not target.is_file():
            raise SpecError(f"{where}: included file {value!r} not found (looked for {target})")
        if target in chain:
            raise SpecError(f"{where}: {value!r} includes itself (through {target.name})")
        return target

    @staticmethod
    def _part(target: Path) -> dict:
        data = read_yaml(target)
        if not isinstance(data, dict):
            raise SpecError(f"{target}: expected a mapping of keys at the top level")
        version = data.pop("schema_version", None)
        if version is None:
            raise SpecError(f"{target}: schema_version: required key is missing")
        if version != SCHEMA_VERSION or isinstance(version, bool):
            raise SpecError(
                f"{target}: schema_version: unsupported schema_version {version!r} "
                f"(this truckdyn reads {SCHEMA_VERSION})"
            )
        return data

    def file_of(self, loc: tuple) -> Path:
        return self._origin(loc)[0]

    def _origin(self, loc: tuple) -> tuple[Path, tuple]:
        if loc in self.sites:
            return self.sites[loc]
        for n in range(len(loc), -1, -1):
            if loc[:n] in self.origins:
                file, local = self.origins[loc[:n]]
                return file, (*local, *loc[n:])
        return self.root, loc

    def _site(self, loc: tuple, file: Path) -> str:
        """`` (included from FILE at KEY)`` for the include nearest above ``loc``."""
        for n in range(len(loc), -1, -1):
            if self.targets.get(loc[:n]) == file and loc[:n] != loc:
                where, local = self.sites[loc[:n]]
                return f" (included from {where} at {key_path((*local, 'include'))})"
        return ""

    def error(self, problems: list[tuple[tuple, str]]) -> SpecError:
        """One line per problem; a problem in a file included at several places is named
        once, with the first place."""
        lines: dict[str, str] = {}
        for loc, reason in problems:
            file, local = self._origin(loc)
            head = f"{file}: {key_path(local)}: {reason}"
            lines.setdefault(head, head + self._site(loc, file))
        return SpecError("\n".join(lines.values()))


def _data_loc(data: Any, loc: tuple) -> tuple:
    """``loc`` without the union tags pydantic puts in it: type names, and the ``kind``
    value of a mapping where it is no key of it or the next part is (``spring.table``)."""
    out: list = []
    tagged = False  # a mapping's kind tag is skipped once
    for i, part in enumerate(loc):
        nxt = loc[i + 1] if i + 1 < len(loc) else None
        if is_union_tag(part) or (
            not tagged
            and isinstance(data, dict)
            and part == data.get("kind")
            and (part not in data or nxt in data)
        ):
            tagged = True
            continue
        tagged = False
        out.append(part)
        if isinstance(data, dict):
            data = data.get(part)
        elif isinstance(data, list) and isinstance(part, int) and 0 <= part < len(data):
            data = data[part]
        else:
            data = None
    return tuple(out)


def problems(err: ValidationError, data: Any) -> list[tuple[tuple, str]]:
    """The (key path, reason) of every validation error of ``data``."""
    out, seen = [], set()
    for e in err.errors():
        loc = _data_loc(data, e["loc"])
        given = e.get("input")
        if isinstance(given, _UnknownKey):
            reason = given.reason
        elif e["type"] == "unknown_kind" and isinstance(given, dict):
            loc = (*loc, "kind")
            got = f"got {given['kind']!r}" if "kind" in given else "kind is missing"
            reason = f"{e['msg']} ({got})"
        elif e["type"] == "unknown_kind":
            reason = f"expected a mapping with a kind key: {e['msg']} (got {given!r})"
        elif e["type"] == "value_error" and isinstance(e.get("input"), dict):
            reason = e["msg"].removeprefix("Value error, ")
        else:
            reason = describe_error(e)
        if loc not in seen:
            seen.add(loc)
            out.append((loc, reason))
    return out


S = TypeVar("S", bound=Spec)


def read_tree(
    model: type[S], path: Path, edits: Mapping[str, Any] | None = None
) -> tuple[S, Sources]:
    """Read ``path`` with its ``include:`` files and validate it as ``model``; errors name the
    file each key was written in and its key path. ``edits`` (``{key path: value}``,
    :mod:`truckdyn.describe.keypaths`) replace values of the tree before it is validated. The
    :class:`Sources` name the files of later checks' problems too."""
    data = read_yaml(path)
    if not isinstance(data, dict):
        raise SpecError(f"{path}: expected a mapping of keys at the top level")
    sources = Sources(path)
    data = sources.resolve(data, path, (), (), (path.resolve(),))
    if edits:
        try:
            data = assign_all(data, edits)
        except KeyPathError as err:
            raise KeyPathError(f"{path}: {err}") from None
    try:
        return model.model_validate(data), sources
    except ValidationError as err:
        raise sources.error(problems(err, data)) from None


def validate_tree(model: type[S], path: Path, edits: Mapping[str, Any] | None = None) -> S:
    """:func:`read_tree` without its sources."""
    return read_tree(model, path, edits)[0]
