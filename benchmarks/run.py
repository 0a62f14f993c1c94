"""Run every benchmark module ``benchmarks/bench_*.py`` and print one JSON object of figures.

Each module defines ``run() -> dict[str, float]``; keys must be unique across modules.
Set OPENBLAS_NUM_THREADS=1 (``make bench`` does) so small dense solves are not stalled.
"""

from __future__ import annotations

import importlib.util
import json
import os
import sys
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")


def main(only: list[str]) -> None:
    figures: dict[str, float] = {}
    for path in sorted(Path(__file__).parent.glob("bench_*.py")):
        if only and path.stem.removeprefix("bench_") not in only:
            continue
        spec = importlib.util.spec_from_file_location(path.stem, path)
        module = importlib.util.module_from_spec(spec)
        assert spec.loader is not None
        spec.loader.exec_module(module)
        for key, value in module.run().items():
            if key in figures:
                raise KeyError(f"benchmark key {key!r} defined twice ({path.name})")
            figures[key] = value
    print(json.dumps(figures, indent=2))


if __name__ == "__main__":
    main(sys.argv[1:])
