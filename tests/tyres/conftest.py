"""Shared fixtures of the tyre tests: where the MFeval oracle data live (``tests/data/tyres``)."""

from __future__ import annotations

from pathlib import Path

import pytest

ORACLE_TYRES = Path(__file__).resolve().parents[1] / "data" / "tyres"


@pytest.fixture(scope="session")
def oracle_tyres() -> Path:
    """The tyre oracle folder in the repository (README there gives sources and licences)."""
    return ORACLE_TYRES
