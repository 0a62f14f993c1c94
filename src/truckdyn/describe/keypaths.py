"""Key paths into a spec file's tree: ``units[trailer].payload[0].cg[2]``.

A key path is dot-separated keys of mappings; a list item is picked in brackets, by its
index (``[0]``) or by the value of its ``name`` key (``[trailer]``). Paths act on the plain
tree a file reads as (includes resolved, before validation), so a value set through one is
validated like one written in the file. Studies vary parameters through them; so will any
command that fits parameters to measurements.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import Any

from truckdyn.describe.files import SpecError

_KEY = r"[A-Za-z_][A-Za-z0-9_]*"
_SEGMENT = re.compile(rf"({_KEY})((?:\[(?:[0-9]+|{_KEY})\])*)")
_SELECTOR = re.compile(rf"\[([0-9]+|{_KEY})\]")

Step = str | int | tuple[str]
"""A step of a parsed path: a mapping key (str), a list index (int), or a list item by its
name (a 1-tuple holding the name)."""


class KeyPathError(SpecError):
    """A key path that is not well formed or leads nowhere in the tree: the message names the
    path and the step that fails."""


def parse(path: str) -> tuple[Step, ...]:
    """The steps of ``path``; a :class:`KeyPathError` if it is not well formed."""
    if not isinstance(path, str) or not path:
        raise KeyPathError(f"expected a key path such as units[trailer].chassis.GJ, got {path!r}")
    steps: list[Step] = []
    for segment in path.split("."):
        m = _SEGMENT.fullmatch(segment)
        if m is None:
            raise KeyPathError(
                f"key path {path!r}: {segment!r} is not a key optionally followed by "
                "[index] or [name] (keys: letters, digits, _)"
            )
        steps.append(m.group(1))
        for sel in _SELECTOR.findall(m.group(2)):
            steps.append(int(sel) if sel.isdigit() else (sel,))
    return tuple(steps)


def _text(steps: tuple[Step, ...]) -> str:
    out = ""
    for s in steps:
        if isinstance(s, int):
            out += f"[{s}]"
        elif isinstance(s, tuple):
            out += f"[{s[0]}]"
        else:
            out += ("." if out else "") + s
    return out


def _child(node: Any, step: Step, path: str, done: tuple[Step, ...], last: bool) -> Any:
    """The item ``step`` picks in ``node`` (as a key or index of ``node``); a KeyPathError
    naming what is there instead."""
    where = _text(done) or "the top level"
    if isinstance(step, str):
        if not isinstance(node, Mapping):
            raise KeyPathError(
                f"key path {path!r}: {where} is not a mapping, so it has no key {step!r}"
            )
        if step not in node and not last:
            keys = ", ".join(map(str, node)) or "none"
            raise KeyPathError(
                f"key path {path!r}: no key {step!r} in {where}; keys there are: {keys}"
            )
        return step
    if not isinstance(node, list):
        raise KeyPathError(f"key path {path!r}: {where} is not a list, so it has no item {step!r}")
    if isinstance(step, int):
        if step >= len(node):
            raise KeyPathError(
                f"key path {path!r}: {where} has {len(node)} items, no item [{step}]"
            )
        return step
    names = [i.get("name") for i in node if isinstance(i, Mapping)]
    if step[0] not in names:
        listed = ", ".join(str(n) for n in names if n is not None) or "none"
        raise KeyPathError(
            f"key path {path!r}: no item named {step[0]!r} in {where}; names there are: {listed}"
        )
    return names.index(step[0])


def get(tree: Any, path: str) -> Any:
    """The value at ``path`` in ``tree``; a :class:`KeyPathError` if there is none."""
    steps = parse(path)
    node = tree
    for i, step in enumerate(steps):
        key = _child(node, step, path, steps[:i], last=False)
        node = node[key]
    return node


def assign(tree: Any, path: str, value: Any) -> Any:
    """A copy of ``tree`` with ``value`` at ``path`` (the containers along the path copied,
    the rest shared). The last key of a mapping may be new (the file's schema then says if
    it is allowed there); every other step must exist."""
    steps = parse(path)

    def put(node: Any, i: int) -> Any:
        key = _child(node, steps[i], path, steps[:i], last=i == len(steps) - 1)
        out = dict(node) if isinstance(node, Mapping) else list(node)
        out[key] = value if i == len(steps) - 1 else put(node[key], i + 1)
        return out

    return put(tree, 0)


def assign_all(tree: Any, values: Mapping[str, Any]) -> Any:
    """``tree`` with every ``{path: value}`` of ``values`` assigned, in order."""
    for path, value in values.items():
        tree = assign(tree, path, value)
    return tree
