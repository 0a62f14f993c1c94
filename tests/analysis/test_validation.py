"""``truckdyn validate``: its closed forms hold, and the report is written on a short setting."""

from __future__ import annotations

import pytest

from truckdyn.analysis.validation import Check, closed_form_checks, report


@pytest.fixture(scope="module")
def checks():
    return closed_form_checks()


def test_every_closed_form_is_within_its_tolerance(checks):
    assert {c.name.split(" (")[0] for c in checks} >= {
        "static rollover threshold of a rigid vehicle",
        "steady circle, yaw rate",
        "steady circle, lateral acceleration",
        "low-speed offtracking, 25 m circle",
    }
    failed = [
        f"{c.name}: {100 * c.error:+.3f} % > {100 * c.tolerance:g} %"
        for c in checks
        if not c.passed
    ]
    assert not failed


def test_a_check_outside_its_tolerance_fails():
    assert not Check("x", "f", 1.0, 1.02, 0.01, "").passed
    assert Check("x", "f", -2.0, -2.01, 0.01, "").passed


def test_the_report_is_written_with_its_tables_and_figures(tmp_path):
    page, checks = report(
        tmp_path, kinds=("rigid", "lumped"), manoeuvres=("acceleration_first_gear",)
    )
    text = page.read_text(encoding="utf-8")
    assert "## Closed forms" in text and text.count("| pass |") == len(checks)
    assert "drive torque" in text and "Flatbed semi-trailer" in text and "goes first" in text
    assert (tmp_path / "validation" / "acceleration_first_gear.png").stat().st_size > 10_000
