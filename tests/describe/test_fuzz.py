"""The fuzz corpus (fuzz_corpus.py): mutated files of every kind through the command line and
the Python API. Every mutant is refused with exit status 2 and a message naming the file (and
the field, for an impossible one), or accepted as a valid file; never a traceback, a hang, or
an impossible file accepted. `python scripts/fuzz_report.py` prints the outcome table."""

from pathlib import Path

import fuzz_corpus as fc
import pytest

#: mutants per kind in `make test` (9 kinds: 324, plus the semantic cases)
PER_KIND = 36


@pytest.fixture(scope="module")
def tree(tmp_path_factory) -> Path:
    return fc.build_tree(tmp_path_factory.mktemp("fuzz"))


@pytest.fixture(scope="module")
def judge(tree) -> fc.Judge:
    return fc.Judge(tree)


def _bad(judge: fc.Judge, cases: list[fc.Case]) -> list[str]:
    outcomes = [judge.judge(c) for c in cases]
    return [
        f"{o.outcome}: {o.case.name} (impossible {o.case.impossible}): {o.detail[:300]}"
        for o in outcomes
        if o.outcome not in fc.GOOD
    ]


@pytest.fixture(scope="module")
def corpus(tree) -> list[fc.Case]:
    return fc.corpus(tree, PER_KIND)


def test_the_corpus_has_every_kind_and_both_marks(corpus):
    assert len(corpus) >= 300
    for kind in fc.KINDS:
        marks = {c.impossible for c in corpus if c.kind == kind}
        assert marks == {True, False}, kind


def test_the_corpus_is_deterministic(tree, corpus):
    again = fc.corpus(tree, 4)
    assert [(c.name, c.files) for c in again] == [(c.name, c.files) for c in fc.corpus(tree, 4)]
    assert [c.name for c in again][:4] == [c.name for c in corpus][:4]


@pytest.mark.parametrize("kind", fc.KINDS)
def test_mutants_are_refused_clearly_or_valid(judge, corpus, kind):
    bad = _bad(judge, [c for c in corpus if c.kind == kind])
    assert not bad, "\n".join(bad)


def test_the_judge_sees_silence_vagueness_and_tracebacks(judge, tree):
    """The judge can fail: an unchanged file marked impossible is silent, a refusal that does
    not name the field is vague, an exception escaping is a traceback."""
    rel = "vehicles/modules/steer_axle.yaml"
    same = (tree / rel).read_bytes()
    entry = "vehicles/tractor_semitrailer_4x2.yaml"
    silent = fc.Case("module", "unchanged", True, rel, entry, {rel: same}, "track")
    assert judge.judge(silent).outcome == "silent"
    refused = same.replace(b"track: 2.05", b"track: 50.0")
    vague = fc.Case("module", "track", True, rel, entry, {rel: refused}, "no_such_key")
    assert judge.judge(vague).outcome == "vague"
    assert (
        judge.judge(fc.Case("module", "track", True, rel, entry, {rel: refused}, "track")).outcome
        == "clean"
    )
    assert fc._classify(silent, [("error", "KeyError: 'x'")], judge._names) == "traceback"


@pytest.mark.slow
@pytest.mark.parametrize("seed", [1, 2])
def test_a_larger_corpus(tree, judge, seed):
    """150 mutants of each kind per seed (1350 and the semantic cases, some 2 min each)."""
    bad = _bad(judge, fc.corpus(tree, 150, seed))
    assert not bad, "\n".join(bad)
