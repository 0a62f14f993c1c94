"""Identification of chassis stiffness from field tests (docs/physics.md, field tests).

Round trips: field tests are synthesised with truckdyn's own beam solver (BeamChassis,
piecewise EI/GJ, rigid supports at the suspension centres, loads and stations between
nodes) and the identification must give the stiffness back. It never sees the solver: it
works from the unit-load integrals, so agreement checks both.

Noise bounds. The fits are linear in the readings: the compliances u = 1/EI_s are u = G d
for raw gauge readings d, so reading errors |ε_j| ≤ e move them by Gε, and
|Δu_s| ≤ e Σ_j |G_sj| for any such noise — a worst case, not a statistic, so it holds for
every seed and for the rounding of the shipped files alike. G is built here from the
solver alone: A (readings relative to the support line per unit change of each 1/EI_s;
exact by linearity) and the estimator identify states, generalised least squares with the
support gauges' error shared by every relative reading. Torsion is the same with
ordinary least squares, and the torque's rounding on top (a relative error η of T scales
every compliance by 1/(1 + η)).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy.linalg import block_diag

from truckdyn.chassis.beam import BeamChassis
from truckdyn.chassis.field_tests import describe, identify_file
from truckdyn.chassis.identify import (
    BendingLoad,
    BendingLoadCase,
    Gauge,
    IdentificationError,
    Inclinometer,
    ei_from_bending,
    ei_sections_from_bending,
    gj_from_torsion,
    gj_sections_from_roll,
    single_station_ei,
    torque_from_load_cells,
    twist_from_shim,
)
from truckdyn.chassis.values import PointLoad, Support
from truckdyn.describe.chassis_case import ChassisCase
from truckdyn.describe.field_tests import BendingTest, TorsionTest
from truckdyn.describe.files import SpecError, load

DATA = Path(__file__).resolve().parents[2] / "src" / "truckdyn" / "data" / "chassis"
BENDING_FILE = DATA / "flatbed_bending_test.yaml"
TORSION_FILE = DATA / "flatbed_torsion_test.yaml"
GAUGE_STEP = 1e-5  # m, a dial gauge's 0.01 mm
INCLINOMETER_STEP = math.radians(0.01)  # rad
LOAD_CELL_STEP = 1.0  # N


# ------------------------------------------------------------------ synthetic tests


def rig_chassis(length, EI, GJ, supports, base_roll=(0.0, 0.0), segments=7):
    """The chassis on rigid supports at the suspension centres (few segments: stations
    and loads fall between nodes)."""
    sup = [
        Support.of(x, "rigid", "rigid", "rigid", base_roll=r)
        for x, r in zip(supports, base_roll, strict=True)
    ]
    return BeamChassis.from_properties(length, segments, EI, 1.5e8, GJ, sup)


def synthesise_bending(length, EI, supports, loads_per_case, stations):
    """Gauge readings (m) per load case, by truckdyn's solver."""
    chassis = rig_chassis(length, EI, 1.0e6, supports)
    return [
        chassis.solve(
            [PointLoad(x, fz=fz) for x, fz in loads], stations=stations
        ).vertical_deflection
        for loads in loads_per_case
    ]


def bending_cases(loads_per_case, stations, readings):
    return [
        BendingLoadCase(
            [BendingLoad(x, fz) for x, fz in loads],
            [Gauge(x, d) for x, d in zip(stations, r, strict=True)],
        )
        for loads, r in zip(loads_per_case, readings, strict=True)
    ]


def bending_sensitivity(length, EI, sections, supports, loads_per_case, stations):
    """A[i, s] = d(reading i)/d(1/EI_s), from the solver (exact: readings are linear in
    the compliances on two rigid supports). Rows at the supports are left out."""
    EI = np.asarray(EI, float)
    base = np.concatenate(
        synthesise_bending(length, table(sections, EI), supports, loads_per_case, stations)
    )
    cols = []
    for s in range(len(sections)):
        stiffer = EI.copy()
        stiffer[s] *= 2.0  # compliance falls by 1/(2 EI_s)
        moved = np.concatenate(
            synthesise_bending(length, table(sections, stiffer), supports, loads_per_case, stations)
        )
        cols.append((base - moved) / (0.5 / EI[s]))
    at_support = np.isin(np.tile(stations, len(loads_per_case)), supports)
    return np.array(cols).T[~at_support]


def synthesise_torsion(length, GJ, supports, shim_at, shim_side, shim_height, track, stations):
    """(load-cell rise under the shimmed wheel in N, roll angles in rad, the solver's
    torque in the span in N m): the shimmed support's base rolls by ±h/track, and the
    shimmed pair's moment on the chassis is ΔF · track."""
    roll = shim_height / track * (1.0 if shim_side == "left" else -1.0)
    k = 0 if shim_at == "front" else 1
    base = (roll, 0.0) if k == 0 else (0.0, roll)
    d = rig_chassis(length, 1.0e8, GJ, supports, base).solve(
        [], stations=[*stations, 0.5 * sum(supports)]
    )
    mx = d.support_reactions[k].mx  # moment of the shimmed pair on the chassis
    return abs(mx) / track, d.twist[:-1], d.torque[-1]


def torsion_sensitivity(length, GJ, sections, supports, torque, stations):
    """A[:, s] = d(roll)/d(1/GJ_s) at a fixed torque in the span, from the solver: the
    chassis held in roll at the front support only, the torque applied at the rear one."""
    GJ = np.asarray(GJ, float)
    sup = [
        Support.of(supports[0], "rigid", "rigid", "rigid"),
        Support.of(supports[1], "rigid", "rigid"),
    ]

    def rolls(gj):
        c = BeamChassis.from_properties(length, 7, 1.0e8, 1.5e8, table(sections, gj), sup)
        return c.solve([PointLoad(supports[1], mx=-torque)], stations=stations).twist

    cols = []
    for s in range(len(sections)):
        stiffer = GJ.copy()
        stiffer[s] *= 2.0
        cols.append((rolls(GJ) - rolls(stiffer)) / (0.5 / GJ[s]))
    return np.hstack((np.ones((len(stations), 1)), np.array(cols).T))


def table(sections, values):
    return [[float(a), float(v)] for a, v in zip(sections, values, strict=True)]


def compliance_bound(G, error, n_free=0):
    """Worst-case |Δ(1/stiffness)| per section for reading errors |ε_j| ≤ error, for the
    linear estimator u = G d (offsets first)."""
    return error * np.abs(G).sum(axis=1)[n_free:]


def bending_estimator(A, stations, supports, n_cases):
    """G: raw gauge readings (all stations, case after case) to compliances. Relative
    readings are Q d; their covariance is ∝ Q Qᵀ = R Rᵀ; G = (R⁻¹A)⁺ R⁻¹ Q."""
    x = np.asarray(stations, float)
    off = ~np.isin(x, supports)
    t = (x[off] - supports[0]) / (supports[1] - supports[0])
    Q1 = np.zeros((off.sum(), x.size))
    Q1[:, np.flatnonzero(off)] = np.eye(off.sum())
    Q1[:, list(x).index(supports[0])] = -(1.0 - t)
    Q1[:, list(x).index(supports[1])] = -t
    Q = block_diag(*[Q1] * n_cases)
    R = np.linalg.cholesky(Q @ Q.T)
    return np.linalg.pinv(np.linalg.solve(R, A)) @ np.linalg.solve(R, Q)


def rounded(values, step):
    return np.round(np.asarray(values) / step) * step


# --------------------------------------------------------------- bending: round trips

LENGTH = 12.0
SUPPORTS = (1.3, 9.1)
SECTIONS = [0.0, 2.45, 5.2, 7.0]
EI_TRUE = [2.6e7, 8.1e7, 5.3e7, 1.12e8]
LOADS = [[(4.05, -5.0e4)], [(0.4, -3.0e4)], [(6.3, -2.0e4), (10.9, -1.0e4)]]
STATIONS = [0.0, 0.85, 1.3, 2.9, 4.05, 6.1, 7.77, 9.1, 11.3, 12.0]


def test_bending_round_trip_exact():
    readings = synthesise_bending(LENGTH, table(SECTIONS, EI_TRUE), SUPPORTS, LOADS, STATIONS)
    fit = ei_sections_from_bending(
        bending_cases(LOADS, STATIONS, readings), SUPPORTS, LENGTH, SECTIONS
    )
    assert np.max(np.abs(fit.stiffness / EI_TRUE - 1.0)) <= 1e-9
    assert [a for a, _ in fit.table()] == SECTIONS
    assert fit.rms_residual <= 1e-9 * np.max(np.abs(np.concatenate(readings)))
    assert fit.condition < 1e3
    assert fit.identified_over == [(0.4, 2.45), (2.45, 5.2), (5.2, 7.0), (7.0, 10.9)]


def test_bending_round_trip_with_moving_supports():
    """Gauges over the suspension centres: readings relative to their line."""
    readings = synthesise_bending(LENGTH, table(SECTIONS, EI_TRUE), SUPPORTS, LOADS, STATIONS)
    x = np.array(STATIONS)
    tilted = [r + (-2.0e-3 - 1.0e-3 * c) + 4.0e-4 * (x - 3.0) for c, r in enumerate(readings)]
    fit = ei_sections_from_bending(
        bending_cases(LOADS, STATIONS, tilted), SUPPORTS, LENGTH, SECTIONS
    )
    assert np.max(np.abs(fit.stiffness / EI_TRUE - 1.0)) <= 1e-9


def test_bending_round_trip_noisy_within_the_worst_case_bound():
    rng = np.random.default_rng(20261213)
    e = 0.5 * GAUGE_STEP  # m: uniform noise of half a gauge digit
    readings = synthesise_bending(LENGTH, table(SECTIONS, EI_TRUE), SUPPORTS, LOADS, STATIONS)
    A = bending_sensitivity(LENGTH, EI_TRUE, SECTIONS, SUPPORTS, LOADS, STATIONS)
    bound = compliance_bound(bending_estimator(A, STATIONS, SUPPORTS, len(LOADS)), e)
    # the bound says something: below 5 % of each compliance
    assert np.all(bound * np.array(EI_TRUE) < 0.05)
    worst = 0.0
    for _ in range(20):
        noisy = [r + rng.uniform(-e, e, r.size) for r in readings]
        fit = ei_sections_from_bending(
            bending_cases(LOADS, STATIONS, noisy), SUPPORTS, LENGTH, SECTIONS
        )
        error = np.abs(1.0 / fit.stiffness - 1.0 / np.array(EI_TRUE))
        assert np.all(error <= bound * (1 + 1e-9))
        worst = max(worst, float(np.max(error / bound)))
        assert np.all(np.isfinite(fit.relative_std_error))
    # the noise does move the answer (the check is not vacuous)
    assert worst > 0.05


def test_bending_standard_error_matches_the_scatter():
    """Gaussian noise of σ = 0.01 mm on every gauge, those over the suspension centres
    too: over 400 seeded repeats the scatter of the identified EI matches the fit's own
    standard error (its mean over the repeats) to ±20 %; the sampling error of a
    400-sample standard deviation is ±3.5 % (1σ), so a right estimate passes with a wide
    margin, while ignoring the shared support-gauge error was off by 48 % here."""
    rng = np.random.default_rng(11)
    readings = synthesise_bending(LENGTH, table(SECTIONS, EI_TRUE), SUPPORTS, LOADS, STATIONS)
    rel, reported = [], []
    for _ in range(400):
        noisy = [r + rng.normal(0.0, GAUGE_STEP, r.size) for r in readings]
        fit = ei_sections_from_bending(
            bending_cases(LOADS, STATIONS, noisy), SUPPORTS, LENGTH, SECTIONS
        )
        rel.append(fit.stiffness / EI_TRUE - 1.0)
        reported.append(fit.relative_std_error)
    ratio = np.std(rel, axis=0) / np.mean(reported, axis=0)
    assert np.all((ratio > 0.8) & (ratio < 1.2)), ratio


def test_sensitivity_from_solver_matches_identify_model():
    """The unit-load matrix of identify equals the solver's sensitivities: fit exact
    readings made from A u, with u arbitrary, and get u back."""
    A = bending_sensitivity(LENGTH, EI_TRUE, SECTIONS, SUPPORTS, LOADS, STATIONS)
    u = np.array([1 / 3.0e7, 1 / 6.0e7, 1 / 9.0e7, 1 / 4.0e7])
    y = A @ u
    n = len(STATIONS) - 2
    readings = []
    for c in range(len(LOADS)):
        r = list(y[c * n : (c + 1) * n])
        readings.append([0.0 if x in SUPPORTS else r.pop(0) for x in STATIONS])
    fit = ei_sections_from_bending(
        bending_cases(LOADS, STATIONS, readings), SUPPORTS, LENGTH, SECTIONS
    )
    assert np.max(np.abs(fit.stiffness * u - 1.0)) <= 1e-9


# ---------------------------------------------------------------- bending: closed form


def test_closed_form_against_textbook_numbers():
    # Simply supported, span 8 m, EI = 1e8 N m², P = 50 kN (downward, fz < 0).
    # Mid-span load: δ = P L³ / (48 EI) = 50e3 · 512 / 4.8e9 = 5.3333… mm.
    assert ei_from_bending(-5.0e4, 4.0, 4.0, -5.12e-3 / 0.96, (0.0, 8.0)) == pytest.approx(
        1e8, rel=1e-12
    )
    # Load at a = 2 m: δ under it = P a² b² / (3 EI L) = 50e3 · 4 · 36 / 2.4e9 = 3.000 mm.
    assert ei_from_bending(-5.0e4, 2.0, 2.0, -3.0e-3, (0.0, 8.0)) == pytest.approx(1e8)
    # The same beam on supports at 1.5 and 9.5 m of a longer chassis.
    assert ei_from_bending(-5.0e4, 3.5, 3.5, -3.0e-3, (1.5, 9.5)) == pytest.approx(1e8)


@pytest.mark.parametrize("station", [1.7, 3.05, 4.3, 5.0, 6.123, 9.1])
def test_closed_form_either_side_of_the_load(station):
    EI, span, a = 7.5e7, (1.6, 9.23), 5.0
    d = synthesise_bending(13.6, EI, span, [[(a, -5.0e4)]], [station])[0][0]
    assert ei_from_bending(-5.0e4, a, station, d, span) == pytest.approx(EI, rel=1e-9)


def test_single_station_ei_per_gauge():
    stations = [0.0, 1.6, 3.0, 6.0, 9.23, 12.0]
    readings = synthesise_bending(13.6, 6.0e7, (1.6, 9.23), [[(5.0, -4e4)]], stations)
    (case,) = bending_cases([[(5.0, -4e4)]], stations, readings)
    values = single_station_ei(case, (1.6, 9.23))
    assert [x for x, _ in values] == [3.0, 6.0]  # inside the span only
    assert [v for _, v in values] == pytest.approx([6.0e7, 6.0e7], rel=1e-9)
    two_loads = BendingLoadCase([BendingLoad(3.0, -1.0), BendingLoad(5.0, -1.0)], case.gauges)
    assert single_station_ei(two_loads, (1.6, 9.23)) == []


# ------------------------------------------------------------------------- torsion


T_SECTIONS = [0.0, 3.0, 6.5]
GJ_TRUE = [6.0e5, 1.4e6, 9.0e5]
T_STATIONS = [0.5, 1.6, 2.2, 4.4, 6.5, 8.1, 9.23, 13.0]


@pytest.mark.parametrize("shim_at", ["front", "rear"])
@pytest.mark.parametrize("shim_side", ["left", "right"])
def test_torsion_round_trip_exact(shim_at, shim_side):
    dF, rolls, beam_torque = synthesise_torsion(
        13.6, table(T_SECTIONS, GJ_TRUE), (1.6, 9.23), shim_at, shim_side, 0.08, 2.065, T_STATIONS
    )
    # the sign rule of field_test: a left shim at the rear makes the roll rise rearward
    rises = (shim_side == "left") == (shim_at == "rear")
    T = torque_from_load_cells(dF, 2.065)
    assert beam_torque == pytest.approx(-T if rises else T, rel=1e-12)
    fit = gj_sections_from_roll(
        beam_torque,
        (1.6, 9.23),
        [Inclinometer(x, r) for x, r in zip(T_STATIONS, rolls, strict=True)],
        13.6,
        T_SECTIONS,
    )
    assert np.max(np.abs(fit.stiffness / GJ_TRUE - 1.0)) <= 1e-9
    assert fit.identified_over == [(1.6, 3.0), (3.0, 6.5), (6.5, 9.23)]


@pytest.mark.parametrize("shim_at", ["front", "rear"])
@pytest.mark.parametrize("shim_side", ["left", "right"])
def test_torsion_file_round_trip_every_shim_position(tmp_path, shim_at, shim_side):
    dF, rolls, _ = synthesise_torsion(
        13.6, table(T_SECTIONS, GJ_TRUE), (1.6, 9.23), shim_at, shim_side, 0.08, 2.065, T_STATIONS
    )
    data = {
        "schema_version": 1,
        "test": "torsion",
        "chassis_length": 13.6,
        "supports": [1.6, 9.23],
        "track": 2.065,
        "shim_at": shim_at,
        "shim_side": shim_side,
        "shim_height": 0.08,
        "load_cell_change": float(dF),
        "inclinometers": [
            {"x": x, "roll_deg": math.degrees(r)} for x, r in zip(T_STATIONS, rolls, strict=True)
        ],
        "sections": T_SECTIONS,
    }
    result = identify_file(write(tmp_path, data))
    found = np.array([v for _, v in result["GJ_sections"]])
    assert np.max(np.abs(found / GJ_TRUE - 1.0)) <= 1e-9


def test_whole_chassis_gj_from_shim_and_load_cells():
    dF, _, _ = synthesise_torsion(13.6, 1.0e6, (1.6, 9.23), "rear", "left", 0.08, 2.065, [5.0])
    GJ = gj_from_torsion(
        torque_from_load_cells(dF, 2.065), 9.23 - 1.6, twist_from_shim(0.08, 2.065)
    )
    assert GJ == pytest.approx(1.0e6, rel=1e-9)
    # textbook: ΔF = 3 kN on a 2 m track, 0.1 m shim, 7.5 m span: T = 6 kN m,
    # θ = 0.05 rad, GJ = 6000 · 7.5 / 0.05 = 900 000 N m²/rad
    assert gj_from_torsion(
        torque_from_load_cells(3000.0, 2.0), 7.5, twist_from_shim(0.1, 2.0)
    ) == pytest.approx(9.0e5, rel=1e-12)


def test_torsion_round_trip_noisy_within_the_worst_case_bound():
    rng = np.random.default_rng(7)
    e = 0.5 * INCLINOMETER_STEP
    _, rolls, T = synthesise_torsion(
        13.6, table(T_SECTIONS, GJ_TRUE), (1.6, 9.23), "rear", "left", 0.08, 2.065, T_STATIONS
    )
    A = torsion_sensitivity(13.6, GJ_TRUE, T_SECTIONS, (1.6, 9.23), T, T_STATIONS)
    bound = compliance_bound(np.linalg.pinv(A), e, n_free=1)
    assert np.all(bound * np.array(GJ_TRUE) < 0.06)
    worst = 0.0
    for _ in range(20):
        noisy = rolls + rng.uniform(-e, e, rolls.size)
        fit = gj_sections_from_roll(
            T,
            (1.6, 9.23),
            [Inclinometer(x, r) for x, r in zip(T_STATIONS, noisy, strict=True)],
            13.6,
            T_SECTIONS,
        )
        error = np.abs(1.0 / fit.stiffness - 1.0 / np.array(GJ_TRUE))
        assert np.all(error <= bound * (1 + 1e-9))
        worst = max(worst, float(np.max(error / bound)))
    assert worst > 0.05


# ------------------------------------------------------------- the shipped flatbed tests


def flatbed_properties():
    c = load(ChassisCase, DATA / "flatbed.yaml").chassis
    return float(c.length), c.EI_vertical, c.GJ


def test_shipped_bending_test_regenerates_from_flatbed():
    length, EI, _ = flatbed_properties()
    spec = load(BendingTest, BENDING_FILE)
    assert spec.chassis_length == length
    for case in spec.load_cases:
        stations = [g.x for g in case.gauges]
        (synth,) = synthesise_bending(
            length, EI, spec.supports, [[(ld.x, ld.fz) for ld in case.loads]], stations
        )
        written = np.array([g.deflection for g in case.gauges])
        assert np.max(np.abs(written - rounded(synth, GAUGE_STEP))) < 1e-3 * GAUGE_STEP


def test_shipped_bending_test_identifies_flatbed_within_rounding():
    length, EI, _ = flatbed_properties()
    spec = load(BendingTest, BENDING_FILE)
    result = identify_file(BENDING_FILE)
    sections = [float(a) for a, _ in EI]
    true = np.array([float(v) for _, v in EI])
    assert [a for a, _ in result["EI_vertical"]] == sections
    loads = [[(ld.x, ld.fz) for ld in case.loads] for case in spec.load_cases]
    stations = [g.x for g in spec.load_cases[0].gauges]
    assert all([g.x for g in case.gauges] == stations for case in spec.load_cases)
    A = bending_sensitivity(length, true, sections, spec.supports, loads, stations)
    G = bending_estimator(A, stations, spec.supports, len(loads))
    bound = compliance_bound(G, 0.5 * GAUGE_STEP)
    found = np.array([v for _, v in result["EI_vertical"]])
    assert np.all(np.abs(1 / found - 1 / true) <= bound * (1 + 1e-9))
    assert np.all(bound * true < 0.05)  # and that is close: within 5 %
    json.dumps(result)  # JSON-ready
    assert result["fit"]["rms_residual"] < GAUGE_STEP


def test_shipped_torsion_test_regenerates_from_flatbed():
    length, _, GJ = flatbed_properties()
    spec = load(TorsionTest, TORSION_FILE)
    stations = [i.x for i in spec.inclinometers]
    dF, rolls, _ = synthesise_torsion(
        length,
        GJ,
        spec.supports,
        spec.shim_at,
        spec.shim_side,
        spec.shim_height,
        spec.track,
        stations,
    )
    assert spec.load_cell_change == rounded(dF, LOAD_CELL_STEP)
    written = np.array([i.radians for i in spec.inclinometers])
    assert np.max(np.abs(written - rounded(rolls, INCLINOMETER_STEP))) < 1e-6 * INCLINOMETER_STEP


def test_shipped_torsion_test_identifies_flatbed_within_rounding():
    length, _, GJ = flatbed_properties()
    spec = load(TorsionTest, TORSION_FILE)
    result = identify_file(TORSION_FILE)
    # load-cell rounding alone: T within ±0.5 N · track
    eta = 0.5 / spec.load_cell_change
    assert abs(result["GJ"] / GJ - 1) <= eta * (1 + 1e-9)
    stations = [i.x for i in spec.inclinometers]
    sections = [float(a) for a, _ in result["GJ_sections"]]
    _, _, T = synthesise_torsion(
        length,
        GJ,
        spec.supports,
        spec.shim_at,
        spec.shim_side,
        spec.shim_height,
        spec.track,
        stations,
    )
    A = torsion_sensitivity(length, [GJ] * len(sections), sections, spec.supports, T, stations)
    bound = compliance_bound(np.linalg.pinv(A), 0.5 * INCLINOMETER_STEP, n_free=1)
    found = np.array([v for _, v in result["GJ_sections"]])
    # found compliance · (1 + η) is the compliance from exact T: within the angle bound
    lo = (1 / GJ - bound) / (1 + eta)
    hi = (1 / GJ + bound) / (1 - eta)
    assert np.all((1 / found >= lo) & (1 / found <= hi))
    assert np.all(bound * GJ < 0.05)
    json.dumps(result)


def test_describe_prints_the_answer():
    text = describe(identify_file(BENDING_FILE))
    assert "EI per section (N m²)" in text and "case-file value: EI_vertical: [[0, " in text
    text = describe(identify_file(TORSION_FILE))
    assert "GJ = T L / θ = 1e+06 N m²/rad (whole span)" in text
    assert "case-file value: GJ: [[0, " in text


# ------------------------------------------------------------------------ bad input


def write(tmp_path, data, name="test.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path


def bending_data():
    return yaml.safe_load(BENDING_FILE.read_text(encoding="utf-8"))


def torsion_data():
    return yaml.safe_load(TORSION_FILE.read_text(encoding="utf-8"))


def edit(data, path, value):
    *head, last = path
    node = data
    for k in head:
        node = node[k]
    if value is KeyError:
        del node[last]
    else:
        node[last] = value
    return data


@pytest.mark.parametrize(
    ("make", "key", "value", "match"),
    [
        (
            bending_data,
            ["load_cases", 0, "gauges", 1, "dz"],
            0.001,
            r"load_cases\[0\]\.gauges\[1\]\.dz: unknown key",
        ),
        (
            bending_data,
            ["load_cases", 0, "gauges", 0, "x"],
            14.0,
            r"load_cases\[0\]\.gauges\[0\]\.x: 14 m is outside the chassis \[0, 13\.6\] m",
        ),
        (bending_data, ["chassis_length"], -13.6, r"chassis_length: .*greater than 0"),
        (bending_data, ["chassis_length"], 0, r"chassis_length: .*greater than 0"),
        (bending_data, ["supports"], [9.23, 1.6], r"supports\[1\]: the rear support"),
        (bending_data, ["supports"], [1.6, 1.6], r"supports\[1\]: the rear support"),
        (bending_data, ["supports"], [1.6], r"supports: .*at least 2"),
        (bending_data, ["sections"], [0.5, 2.0], r"sections: .*starting at 0"),
        (bending_data, ["sections"], [0.0, 2.0, 2.0], r"sections\[2\]: 2 m must lie behind"),
        (
            bending_data,
            ["sections"],
            [0.0, 2.0, 11.0],
            r"sections\[2\] \(\[11, 13\.6\] m\): no reading depends on this section's EI",
        ),
        (
            bending_data,
            ["load_cases", 0, "loads", 0, "fz"],
            float("nan"),
            r"load_cases\[0\]\.loads\[0\]\.fz: .*finite",
        ),
        (
            bending_data,
            ["load_cases", 0, "loads", 0, "fz"],
            0.0,
            r"load_cases\[0\]\.loads\[0\]\.fz: the load is zero",
        ),
        (bending_data, ["load_cases", 0, "loads"], [], r"load_cases\[0\]\.loads: .*at least 1"),
        (bending_data, ["test"], "shear", r"test: unknown test 'shear'"),
        (bending_data, ["test"], KeyError, r"test: required key is missing"),
        (bending_data, ["schema_version"], 2, r"schema_version: unsupported schema_version 2"),
        (
            torsion_data,
            ["load_cell_change"],
            -3401.0,
            r"load_cell_change: -3401 N; the force under the shimmed wheel must rise",
        ),
        (torsion_data, ["shim_height"], 0.0, r"shim_height: .*greater than 0"),
        (torsion_data, ["shim_side"], "middle", r"shim_side: .*'left' or 'right'"),
        (
            torsion_data,
            ["inclinometers", 0, "roll"],
            0.0,
            r"inclinometers\[0\]: .*give the angle once",
        ),
        (
            torsion_data,
            ["sections"],
            [0.0, 10.0],
            r"sections\[1\] \(\[10, 13\.6\] m\): no reading depends on this section's GJ",
        ),
        (torsion_data, ["track"], "2.065", r"track: .*valid number"),
    ],
)
def test_bad_file_names_file_and_key(tmp_path, make, key, value, match):
    path = write(tmp_path, edit(make(), key, value))
    with pytest.raises(SpecError, match=r"test\.yaml: " + match):
        identify_file(path)


def test_wrong_sign_deflection_names_the_gauge(tmp_path):
    data = bending_data()
    gauges = data["load_cases"][0]["gauges"]
    j = next(i for i, g in enumerate(gauges) if g["deflection"] < -1e-3)
    gauges[j]["deflection"] *= -1.0
    with pytest.raises(
        SpecError,
        match=rf"test\.yaml: load_cases\[0\]\.gauges\[{j}\]"
        r"\.deflection: .* move the chassis down there",
    ):
        identify_file(write(tmp_path, data))


def test_wrong_sign_roll_names_the_inclinometer(tmp_path):
    data = torsion_data()
    for inc in data["inclinometers"]:
        inc["roll_deg"] = -inc["roll_deg"]
    with pytest.raises(
        SpecError,
        match=r"test\.yaml: inclinometers\[\d+\]\.roll_deg: "
        r"the roll changes .* against the torque",
    ):
        identify_file(write(tmp_path, data))


def test_too_few_readings_and_singular_fit(tmp_path):
    data = bending_data()
    data["load_cases"] = [data["load_cases"][0]]
    data["load_cases"][0]["gauges"] = [g for g in data["load_cases"][0]["gauges"] if g["x"] == 5.5]
    with pytest.raises(SpecError, match=r"load_cases: 1 usable reading\(s\) for 2 section"):
        identify_file(write(tmp_path, data))
    data = bending_data()
    data["load_cases"] = [data["load_cases"][0]] * 2
    data["load_cases"][0]["gauges"] = [g for g in data["load_cases"][0]["gauges"] if g["x"] == 5.5]
    with pytest.raises(SpecError, match=r"load_cases: the fit is singular"):
        identify_file(write(tmp_path, data))


def test_unreadable_and_not_a_mapping(tmp_path):
    with pytest.raises(SpecError, match=r"missing\.yaml: cannot read"):
        identify_file(tmp_path / "missing.yaml")
    path = tmp_path / "list.yaml"
    path.write_text("- 1\n- 2\n", encoding="utf-8")
    with pytest.raises(SpecError, match=r"list\.yaml: expected a mapping"):
        identify_file(path)


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (
            lambda: ei_from_bending(-1e4, 4.0, 4.0, 3e-3, (0.0, 8.0)),
            r"deflection: 0\.003 m has the wrong sign for the load fz = -10000 N",
        ),
        (
            lambda: ei_from_bending(-1e4, 4.0, 9.0, -3e-3, (0.0, 8.0)),
            r"station: 9 m is not inside the span \[0, 8\] m",
        ),
        (lambda: ei_from_bending(-1e4, 0.0, 4.0, -3e-3, (0.0, 8.0)), r"load_x: 0 m is not"),
        (lambda: ei_from_bending(-1e4, 4.0, 4.0, -3e-3, (8.0, 8.0)), r"supports\[1\]"),
        (lambda: ei_from_bending(0.0, 4.0, 4.0, -3e-3, (0.0, 8.0)), r"fz: the test load is zero"),
        (lambda: twist_from_shim(0.0, 2.0), r"shim_height: must be positive"),
        (lambda: twist_from_shim(0.1, -2.0), r"track: must be positive"),
        (lambda: torque_from_load_cells(100.0, 0.0), r"track: must be positive"),
        (lambda: gj_from_torsion(100.0, 0.0, 0.1), r"span: must be positive"),
        (lambda: gj_from_torsion(-100.0, 7.0, 0.1), r"twist: .* of one sign"),
        (
            lambda: gj_sections_from_roll(-1e3, (1.6, 9.2), [Inclinometer(3.0, 0.01)], 13.6),
            r"inclinometers: 1 usable reading\(s\) for 1 section\(s\) and 1 offset",
        ),
        (
            lambda: gj_sections_from_roll(
                -1e3, (1.6, 9.2), [Inclinometer(0.5, 0.0), Inclinometer(1.0, 0.0)], 13.6
            ),
            r"sections\[0\] .*no reading depends",
        ),
        (lambda: ei_sections_from_bending([], (1.6, 9.2), 13.6), r"load_cases: at least one"),
    ],
)
def test_bad_arguments(call, match):
    with pytest.raises(IdentificationError, match=match):
        call()
