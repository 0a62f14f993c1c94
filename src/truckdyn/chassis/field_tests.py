"""Field tests identified: EI from a bending test, GJ from a torsion test (the files' schema:
:mod:`truckdyn.describe.field_tests`; the formulas: :mod:`truckdyn.chassis.identify`)."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

from truckdyn.chassis.identify import (
    BendingLoad,
    BendingLoadCase,
    Gauge,
    IdentificationError,
    Inclinometer,
    ei_sections_from_bending,
    gj_from_torsion,
    gj_sections_from_roll,
    single_station_ei,
    torque_from_load_cells,
    twist_from_shim,
)
from truckdyn.describe.field_tests import BendingTest, TorsionTest, read_field_test
from truckdyn.describe.files import SpecError

BENDING_FORMULA = (
    "simply supported at the suspension centres, deflection relative to the line joining "
    "them: delta_i = sum_s (1/EI_s) * integral_s M m_i dx (unit-load method), least squares "
    "for 1/EI_s; one load and one station: EI = P b x (L^2 - b^2 - x^2) / (6 L delta)"
)
TORSION_FORMULA = (
    "T = dF * track, theta = shim_height / track, GJ = T L / theta over the span L between "
    "the supports; per section from the inclinometers, least squares for 1/GJ_s in "
    "phi_i = phi_A +- sum_s T L_s,i / GJ_s (GJ_s = T L_s / dtheta_s)"
)


def identify_file(path: str | Path) -> dict[str, Any]:
    """Identify the stiffness a field-test file measures: a JSON-ready dict.

    Every result has ``file``, ``test``, ``name`` and ``description``. Bending:
    ``load_cases`` (their names), ``EI_vertical`` (N m², a case-file table
    ``[[x_from, value], ...]``),
    ``sections``, ``fit``, ``single_station`` (the one-station formula per gauge inside the
    span, for load cases of one load inside the span), ``formula``. Torsion: ``torque``
    (N m), ``span`` (m), ``twist`` (rad), ``GJ`` (N m²/rad, whole span) and, with
    inclinometers, ``GJ_sections`` (table), ``sections``, ``fit``; ``formula``. Errors are
    :class:`SpecError` naming the file and the key path.
    """
    spec = read_field_test(path)
    head = {
        "file": str(path),
        "test": spec.test,
        "name": spec.name,
        "description": spec.description,
    }
    try:
        if isinstance(spec, BendingTest):
            return head | _bending(spec)
        return head | _torsion(spec)
    except IdentificationError as err:
        raise SpecError(f"{path}: {_file_key(err, spec)}") from None


def _bending(spec: BendingTest) -> dict[str, Any]:
    cases = [
        BendingLoadCase(
            [BendingLoad(float(ld.x), float(ld.fz)) for ld in case.loads],
            [Gauge(float(g.x), float(g.deflection)) for g in case.gauges],
        )
        for case in spec.load_cases
    ]
    fit = ei_sections_from_bending(cases, spec.supports, spec.chassis_length, spec.sections)
    return {
        "load_cases": [case.name for case in spec.load_cases],
        "EI_vertical": fit.table(),
        **fit.to_dict("EI"),
        "single_station": [
            {"load_case": i, "x": x, "EI": ei}
            for i, case in enumerate(cases)
            for x, ei in single_station_ei(case, spec.supports)
        ],
        "formula": BENDING_FORMULA,
    }


def _torsion(spec: TorsionTest) -> dict[str, Any]:
    xa, xb = (float(x) for x in spec.supports)
    torque = torque_from_load_cells(spec.load_cell_change, spec.track)
    twist = twist_from_shim(spec.shim_height, spec.track)
    out: dict[str, Any] = {
        "torque": torque,
        "span": xb - xa,
        "twist": twist,
        "GJ": gj_from_torsion(torque, xb - xa, twist),
        "GJ_sections": None,
        "sections": [],
        "fit": None,
    }
    if spec.inclinometers:
        # raising the left wheel rolls that end left side up (ISO +); dφ/dx = −T/GJ
        rises_rearward = (spec.shim_side == "left") == (spec.shim_at == "rear")
        beam_torque = -torque if rises_rearward else torque
        fit = gj_sections_from_roll(
            beam_torque,
            spec.supports,
            [Inclinometer(float(i.x), i.radians) for i in spec.inclinometers],
            spec.chassis_length,
            spec.sections,
        )
        out |= {"GJ_sections": fit.table(), **fit.to_dict("GJ")}
    return out | {"formula": TORSION_FORMULA}


def _file_key(err: IdentificationError, spec: BendingTest | TorsionTest) -> str:
    """The error message with the key as the file spells it (``roll_deg`` for degrees)."""
    text = str(err)
    match = re.match(r"inclinometers\[(\d+)\]\.roll\b", text)
    if match and isinstance(spec, TorsionTest):
        if spec.inclinometers[int(match.group(1))].roll_deg is not None:
            return text.replace(".roll", ".roll_deg", 1) + " (the value shown is in rad)"
    return text


def describe(result: dict[str, Any]) -> str:
    """A short plain-text summary of an :func:`identify_file` result, for the terminal."""
    lines = [f"{result['name'] or result['test']}: {result['test']} test, {result['file']}"]
    if result["description"]:
        lines.append(result["description"])
    if any(result.get("load_cases", [])):
        lines.append(
            "load cases: "
            + "; ".join(f"{i}: {name}" for i, name in enumerate(result["load_cases"]) if name)
        )
    if result["test"] == "torsion":
        lines.append(
            f"torque T = {result['torque']:.6g} N m, twist θ = {result['twist']:.6g} rad "
            f"over the span L = {result['span']:.6g} m"
        )
        lines.append(f"GJ = T L / θ = {result['GJ']:.4g} N m²/rad (whole span)")
    name, unit, key = (
        ("GJ", "N m²/rad", "GJ_sections")
        if result["test"] == "torsion"
        else ("EI", "N m²", "EI_vertical")
    )
    if result["sections"]:
        lines.append(f"{name} per section ({unit}):")
        for s in result["sections"]:
            err = s["relative_std_error"]
            lo, hi = s["identified_over"]
            lines.append(
                f"  [{s['x_from']:g}, {s['x_to']:g}] m: {s[name]:.4g}"
                + ("" if err is None else f" ± {100 * err:.2g} %")
                + f"  (seen over {lo:g}–{hi:g} m)"
            )
        fit = result["fit"]
        resid_unit = "rad" if result["test"] == "torsion" else "m"
        lines.append(
            f"fit: {fit['readings']} readings, {fit['unknowns']} unknowns, rms residual "
            f"{fit['rms_residual']:.3g} {resid_unit} (largest {fit['max_residual']:.3g} at "
            f"{fit['max_residual_at']}), condition {fit['condition']:.3g}"
        )
        if result.get("single_station"):
            lines.append(
                "one-station formula (one EI over the span): "
                + ", ".join(f"{s['x']:g} m: {s['EI']:.4g}" for s in result["single_station"])
            )
        table = ", ".join(f"[{a:g}, {v:.4g}]" for a, v in result[key])
        lines.append(f"case-file value: {'GJ' if name == 'GJ' else 'EI_vertical'}: [{table}]")
    return "\n".join(lines)
