"""Print the fuzz corpus' outcomes per kind of input file (tests/describe/fuzz_corpus.py).

    python scripts/fuzz_report.py [--per-kind N] [--seed S] [--show OUTCOME ...]

``--per-kind`` mutants of each kind (default 40, the size `make test` runs) plus the
semantic cases; ``--show`` lists the cases with those outcomes and what came out.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "describe"))

import fuzz_corpus as fc


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--per-kind", type=int, default=40)
    parser.add_argument("--seed", type=int, default=16)
    parser.add_argument("--show", nargs="*", default=[], choices=fc.OUTCOMES)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        root = fc.build_tree(Path(tmp))
        judge = fc.Judge(root)
        outcomes = [judge.judge(c) for c in fc.corpus(root, args.per_kind, args.seed)]
    print(fc.table_text(fc.tally(outcomes)))
    for o in outcomes:
        if o.outcome in args.show:
            print(
                f"\n{o.outcome}: {o.case.name} (impossible: {o.case.impossible}, "
                f"key {o.case.key}; {o.seconds:.2f} s)\n  {o.detail[:600]}"
            )


if __name__ == "__main__":
    main()
