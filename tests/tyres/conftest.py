"""Shared fixtures of the tyre tests: where the MFeval oracle data live."""

from __future__ import annotations

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SHARED_TYRES = REPO.parent / "shared" / "data" / "tyres"


@pytest.fixture(scope="session")
def shared_tyres() -> Path:
    """``../shared/data/tyres`` beside the repository; a clear failure when it is missing."""
    if not (SHARED_TYRES / "oracle" / "manifest.json").is_file():
        pytest.fail(
            f"tyre oracle data not found at {SHARED_TYRES} (expected the shared/ folder beside "
            "the repository, with data/tyres/oracle/manifest.json)"
        )
    return SHARED_TYRES
