"""Lazy package exports (PEP 562): a package names what it exports and where each lives, and
the module is imported on first use, so that importing a package (or the command line, for
``--help``) does not load Numba, SciPy or the compiled kernels it does not need."""

from __future__ import annotations

from importlib import import_module


def lazy_exports(package: str, exports: dict[str, str]):
    """(``__getattr__``, ``__dir__``) for ``package`` whose attribute ``name`` is
    ``exports[name]``, written ``"module"`` (same name) or ``"module:attribute"``."""
    namespace = import_module(package).__dict__

    def attribute(name: str):
        if name not in exports:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        module, _, attr = exports[name].partition(":")
        value = getattr(import_module(module), attr or name)
        namespace[name] = value
        return value

    def names() -> list[str]:
        return sorted(set(namespace) | set(exports))

    return attribute, names
