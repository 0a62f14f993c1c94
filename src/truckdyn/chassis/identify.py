"""Chassis stiffness from field tests (docs/physics.md): EI from a bending test, GJ from a
torsion test, whole chassis or per section.

Stations ``x`` (m) run from the chassis front end rearward, as in chassis case files.
Signs are ISO 8855 (x forward, y left, z up): a test load ``fz`` (N) is negative downward,
a deflection (m) is the z displacement, negative where the chassis sags; a roll angle
(rad) is positive by the right-hand rule about forward x (left side up). EI in N m²,
GJ in N m²/rad. Every error is an :class:`IdentificationError` whose message starts with
the key path of the offending value (``load_cases[0].gauges[2].deflection``); the keys are
those of the field-test files (:mod:`truckdyn.describe.field_tests`) and of the arguments here.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.linalg import block_diag
from scipy.optimize import lsq_linear

SINGULAR_CONDITION = 1e10  # condition of the column-scaled fit beyond which it is singular


class IdentificationError(ValueError):
    """Field-test data that cannot give a stiffness; the message names the key and why."""


# ----------------------------------------------------------------------------- inputs


@dataclass(frozen=True)
class BendingLoad:
    """A test load: vertical force ``fz`` (N, ISO: negative downward) at station ``x`` (m)."""

    x: float
    fz: float


@dataclass(frozen=True)
class Gauge:
    """A dial gauge at station ``x`` (m) reading the chassis' z displacement
    ``deflection`` (m, ISO: negative downward) under the test load, zeroed before it."""

    x: float
    deflection: float


@dataclass(frozen=True)
class BendingLoadCase:
    """One loading of a bending test: its loads and the gauge readings they caused."""

    loads: Sequence[BendingLoad]
    gauges: Sequence[Gauge]


@dataclass(frozen=True)
class Inclinometer:
    """An inclinometer at station ``x`` (m) reading the chassis roll angle ``roll`` (rad,
    ISO: positive left side up), zeroed before the shim went in."""

    x: float
    roll: float


# ---------------------------------------------------------------------------- results


@dataclass(frozen=True)
class SectionFit:
    """Stiffness per section from a least-squares fit of the section compliances.

    Section s runs from ``x_from[s]`` to ``x_to[s]`` (m); ``stiffness[s]`` is its EI (N m²)
    or GJ (N m²/rad), identified from the part ``identified_over[s]`` (m) where the test
    loads it. ``relative_std_error[s]`` is the fit's standard error of the stiffness over
    the stiffness, with the readings' accuracy estimated from the residuals (NaN when there
    are no more readings than unknowns; rough with few spare ones). Residuals (reading
    minus model, m or rad) are per reading, named by ``reading_keys``; ``unknowns`` counts
    the fitted compliances and offsets; ``condition`` is the condition number of the
    column-scaled (for bending, whitened) least-squares matrix: 1 for independent sections,
    large when the readings can hardly tell them apart.
    """

    x_from: np.ndarray
    x_to: np.ndarray
    stiffness: np.ndarray
    identified_over: list[tuple[float, float]]
    relative_std_error: np.ndarray
    residuals: np.ndarray
    reading_keys: list[str]
    unknowns: int
    condition: float

    @property
    def rms_residual(self) -> float:
        return float(np.sqrt(np.mean(self.residuals**2)))

    def table(self) -> list[list[float]]:
        """The stiffness as a chassis-case table ``[[x_from, value], ...]``."""
        return [[float(a), float(v)] for a, v in zip(self.x_from, self.stiffness, strict=True)]

    def to_dict(self, name: str) -> dict:
        """JSON form; ``name`` is the stiffness key (``EI`` or ``GJ``)."""
        worst = int(np.argmax(np.abs(self.residuals)))
        return {
            "sections": [
                {
                    "x_from": float(a),
                    "x_to": float(b),
                    name: float(v),
                    "identified_over": [float(lo), float(hi)],
                    "relative_std_error": None if math.isnan(e) else float(e),
                }
                for a, b, v, (lo, hi), e in zip(
                    self.x_from,
                    self.x_to,
                    self.stiffness,
                    self.identified_over,
                    self.relative_std_error,
                    strict=True,
                )
            ],
            "fit": {
                "readings": len(self.residuals),
                "unknowns": self.unknowns,
                "rms_residual": self.rms_residual,
                "max_residual": float(abs(self.residuals[worst])),
                "max_residual_at": self.reading_keys[worst],
                "condition": float(self.condition),
            },
        }


# ----------------------------------------------------------------------- validation


def _finite(value: float, key: str) -> float:
    value = float(value)
    if not math.isfinite(value):
        raise IdentificationError(f"{key}: must be a finite number, got {value}")
    return value


def _positive(value: float, key: str, unit: str) -> float:
    value = _finite(value, key)
    if value <= 0.0:
        raise IdentificationError(f"{key}: must be positive, got {value:g} {unit}")
    return value


def _on_chassis(x: float, key: str, chassis_length: float) -> float:
    x = _finite(x, key)
    if not 0.0 <= x <= chassis_length:
        raise IdentificationError(
            f"{key}: {x:g} m is outside the chassis [0, {chassis_length:g}] m"
        )
    return x


def _span(supports: Sequence[float], chassis_length: float | None) -> tuple[float, float]:
    if len(supports) != 2:
        raise IdentificationError(
            f"supports: expected the two suspension centres [front, rear], got {len(supports)}"
        )
    if chassis_length is None:
        xa, xb = (_finite(x, f"supports[{i}]") for i, x in enumerate(supports))
    else:
        xa, xb = (_on_chassis(x, f"supports[{i}]", chassis_length) for i, x in enumerate(supports))
    if xb <= xa:
        raise IdentificationError(
            f"supports[1]: the rear support ({xb:g} m) must lie behind the front one "
            f"({xa:g} m): the span must have a positive length"
        )
    return xa, xb


def _sections(sections: Sequence[float], chassis_length: float) -> np.ndarray:
    starts = np.array([_finite(x, f"sections[{i}]") for i, x in enumerate(sections)])
    if starts.size == 0 or starts[0] != 0.0:
        raise IdentificationError(
            "sections: list the x_from of each section (m), starting at 0 (the front end)"
        )
    for i in range(1, starts.size):
        if not starts[i - 1] < starts[i] < chassis_length:
            raise IdentificationError(
                f"sections[{i}]: {starts[i]:g} m must lie behind sections[{i - 1}] "
                f"({starts[i - 1]:g} m) and ahead of the rear end ({chassis_length:g} m)"
            )
    return starts


# -------------------------------------------------------------------- bending: one station


def ei_from_bending(
    fz: float, load_x: float, station: float, deflection: float, supports: Sequence[float]
) -> float:
    """EI (N m²) from one gauge reading of a simply supported bending test.

    The chassis rests on its suspension centres ``supports`` = [x_A, x_B] (m, span
    L = x_B − x_A); one load ``fz`` (N, ISO: negative downward) at ``load_x`` (m, inside the
    span) deflects it by ``deflection`` (m, ISO z relative to the line joining the
    suspension centres: negative when sagging) at ``station`` (m, inside the span).
    EI = P b x (L² − b² − x²) / (6 L δ), x the station's distance from the support on its
    own side of the load and b the load's distance from the other support; a station on
    either side of the load works (the far side is the mirror image). P = fz and δ keep
    their ISO signs, so a downward load must come with a sagging reading.
    """
    xa, xb = _span(supports, None)
    L = xb - xa
    P = _finite(fz, "fz")
    if P == 0.0:
        raise IdentificationError("fz: the test load is zero")
    a = _finite(load_x, "load_x") - xa
    s = _finite(station, "station") - xa
    for key, value, rel in (("load_x", load_x, a), ("station", station, s)):
        if not 0.0 < rel < L:
            raise IdentificationError(
                f"{key}: {value:g} m is not inside the span [{xa:g}, {xb:g}] m"
            )
    delta = _finite(deflection, "deflection")
    if delta == 0.0 or (delta > 0.0) != (P > 0.0):
        raise IdentificationError(
            f"deflection: {delta:g} m has the wrong sign for the load fz = {P:g} N (ISO z up: "
            "a downward load, fz < 0, makes the chassis sag, deflection < 0)"
        )
    x, b = (s, L - a) if s <= a else (L - s, a)
    return P * b * x * (L**2 - b**2 - x**2) / (6.0 * L * delta)


def single_station_ei(
    load_case: BendingLoadCase, supports: Sequence[float]
) -> list[tuple[float, float]]:
    """(station, EI) by :func:`ei_from_bending` for each gauge inside the span, when the
    load case is one load inside the span (else an empty list); the deflections are taken
    relative to the support line as in :func:`ei_sections_from_bending`. Each value
    assumes one EI over the whole span."""
    xa, xb = _span(supports, None)
    if len(load_case.loads) != 1 or not xa < load_case.loads[0].x < xb:
        return []
    (load,) = load_case.loads
    stations, rel, _, _ = _relative_to_support_line(load_case, (xa, xb), "load_case")
    return [
        (float(x), ei_from_bending(load.fz, load.x, x, d, (xa, xb)))
        for x, d in zip(stations, rel, strict=True)
        if xa < x < xb
    ]


# ------------------------------------------------------------------ bending: per section


def _relative_to_support_line(
    case: BendingLoadCase, span: tuple[float, float], key: str
) -> tuple[np.ndarray, np.ndarray, list[int], np.ndarray]:
    """Stations, deflections relative to the line through the support readings (a support
    without a gauge is taken as not moving), the gauges' indices (supports excluded) and
    the covariance of the relative deflections over that of one gauge: every one of them
    carries the error of the support gauges too, I + a aᵀ + b bᵀ with a, b the line's
    weights of the front and rear support readings."""
    xa, xb = span
    tol = 1e-9 * max(abs(xa), abs(xb), xb - xa)
    base = [0.0, 0.0]
    gauged = [False, False]
    seen: dict[float, int] = {}
    kept = []
    for j, g in enumerate(case.gauges):
        x = float(g.x)
        if x in seen:
            raise IdentificationError(
                f"{key}.gauges[{j}].x: a second gauge at {x:g} m (gauges[{seen[x]}] is there)"
            )
        seen[x] = j
        at = [k for k, xs in enumerate(span) if abs(x - xs) <= tol]
        if at:
            base[at[0]] = float(g.deflection)
            gauged[at[0]] = True
        else:
            kept.append(j)
    x = np.array([case.gauges[j].x for j in kept], dtype=float)
    d = np.array([case.gauges[j].deflection for j in kept], dtype=float)
    t = (x - xa) / (xb - xa)
    line = base[0] * (1.0 - t) + base[1] * t
    weights = np.stack((gauged[0] * (1.0 - t), gauged[1] * t))
    return x, d - line, kept, np.eye(x.size) + weights.T @ weights


def _sagging_moment(
    force_x: np.ndarray, force_z: np.ndarray, span: tuple[float, float], xi: np.ndarray
) -> np.ndarray:
    """Bending moment (N m, positive sagging: EI w'' = M) at ``xi`` of forces ``force_z``
    (N, +z) at ``force_x`` on a beam simply supported at ``span``."""
    xa, xb = span
    rb = -np.sum(force_z * (force_x - xa)) / (xb - xa)
    ra = -np.sum(force_z) - rb
    px = np.concatenate((force_x, [xa, xb]))
    pf = np.concatenate((force_z, [ra, rb]))
    return (np.maximum(xi[..., None] - px, 0.0) * pf).sum(axis=-1)


def _fit_compliances(
    A: np.ndarray,
    y: np.ndarray,
    n_free: int,
    section_names: list[str],
    reading_keys: list[str],
    stiffness_name: str,
    readings_key: str,
    covariance: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, float, np.ndarray]:
    """Least squares ``A u ≈ y`` for u = (free offsets…, compliances…) with positive
    compliances, generalised by the readings' relative ``covariance`` if given (else
    independent readings of one accuracy). Returns the compliances, their relative
    standard errors (NaN without spare readings), the condition number of the
    column-scaled (whitened) matrix and the residuals y − A u."""
    n, p = A.shape
    S = p - n_free
    if n < p:
        raise IdentificationError(
            f"{readings_key}: {n} usable reading(s) for {S} section(s)"
            + (f" and {n_free} offset(s)" if n_free else "")
            + f": need at least {p}; add readings or merge sections"
        )
    if covariance is not None:
        chol = np.linalg.cholesky(covariance)
        A_w, y_w = np.linalg.solve(chol, A), np.linalg.solve(chol, y)
    else:
        chol, A_w, y_w = None, A, y
    scale = np.linalg.norm(A_w, axis=0)
    for s in range(S):
        if scale[n_free + s] <= 1e-12 * scale.max():
            raise IdentificationError(
                f"{section_names[s]}: no reading depends on this section's {stiffness_name} "
                "(the test does not load it where the instruments see it): load it, add "
                "instruments there or merge it with a neighbour"
            )
    As = A_w / scale
    sv = np.linalg.svd(As, compute_uv=False)
    condition = float(sv[0] / sv[-1]) if sv[-1] > 0.0 else math.inf
    if condition > SINGULAR_CONDITION:
        raise IdentificationError(
            f"{readings_key}: the fit is singular (condition {condition:.3g}): the readings "
            "cannot tell the sections apart; add instruments or load cases, or merge sections"
        )
    lower = np.concatenate((np.full(n_free, -np.inf), np.zeros(S)))
    sol = lsq_linear(As, y_w, bounds=(lower, np.inf), method="bvls", tol=1e-14)
    u = sol.x / scale
    comp = u[n_free:]
    for s in range(S):
        if comp[s] <= 0.0:
            raise IdentificationError(
                f"{section_names[s]}: the best fit needs an infinite {stiffness_name} here: "
                "the readings contradict a chassis of positive stiffness; check their signs "
                "(ISO z and roll, see the file's documentation) and stations"
            )
    residuals = y - A @ u
    whitened = residuals if chol is None else np.linalg.solve(chol, residuals)
    dof = n - p
    rel_err = np.full(S, np.nan)
    if dof > 0:
        sigma2 = float(whitened @ whitened) / dof
        cov_scaled = np.linalg.inv(As.T @ As)
        std = np.sqrt(np.diag(cov_scaled) * sigma2) / scale
        rel_err = std[n_free:] / comp
    return comp, rel_err, condition, residuals


def _identified_over(
    x_from: np.ndarray, x_to: np.ndarray, extents: list[tuple[float, float]]
) -> list[tuple[float, float]]:
    out = []
    for a, b in zip(x_from, x_to, strict=True):
        parts = [(max(a, lo), min(b, hi)) for lo, hi in extents if min(b, hi) > max(a, lo)]
        out.append((min(p[0] for p in parts), max(p[1] for p in parts)) if parts else (a, a))
    return out


def ei_sections_from_bending(
    load_cases: Sequence[BendingLoadCase],
    supports: Sequence[float],
    chassis_length: float,
    sections: Sequence[float] = (0.0,),
) -> SectionFit:
    """Vertical EI (N m²) per section from gauge readings of one or more load cases.

    The chassis rests on its two suspension centres ``supports`` (m); ``sections`` (m) are
    the x_from of each section of constant EI, starting at 0, the last one running to
    ``chassis_length``. Readings are taken relative to the line through the gauges at the
    two suspension centres (a support without a gauge is taken as not moving); gauges may
    be anywhere on the chassis, overhangs included. The deflection relative to that line is
    linear in the compliances 1/EI_s (unit-load method):
    δ_i = Σ_s (1/EI_s) ∫_s M(ξ) m_i(ξ) dξ, M the moment of the test loads and m_i that of a
    unit upward force at gauge i, each simply supported at the suspension centres. Both are
    piecewise linear between loads, supports, gauges and section ends, so Simpson's rule per
    piece is exact. The compliances are fitted by bounded least squares (positive),
    generalised for the error of the support gauges that all readings of a load case share
    (every gauge taken as equally accurate).
    """
    length = _positive(chassis_length, "chassis_length", "m")
    span = _span(supports, length)
    starts = _sections(sections, length)
    ends = np.append(starts[1:], length)
    S = starts.size
    if not load_cases:
        raise IdentificationError("load_cases: at least one load case is needed")

    cases = []
    for c, case in enumerate(load_cases):
        key = f"load_cases[{c}]"
        if not case.loads:
            raise IdentificationError(f"{key}.loads: at least one load is needed")
        fx = np.array(
            [_on_chassis(ld.x, f"{key}.loads[{j}].x", length) for j, ld in enumerate(case.loads)]
        )
        fzs = np.array([_finite(ld.fz, f"{key}.loads[{j}].fz") for j, ld in enumerate(case.loads)])
        for j, f in enumerate(fzs):
            if f == 0.0:
                raise IdentificationError(f"{key}.loads[{j}].fz: the load is zero")
        for j, g in enumerate(case.gauges):
            _on_chassis(g.x, f"{key}.gauges[{j}].x", length)
            _finite(g.deflection, f"{key}.gauges[{j}].deflection")
        cases.append((key, fx, fzs, *_relative_to_support_line(case, span, key)))

    points = [0.0, length, *span, *starts]
    for _, fx, _, x, _, _, _ in cases:
        points.extend(fx)
        points.extend(x)
    pts = np.unique(points)
    p, q = pts[:-1], pts[1:]
    nodes = np.stack((p, 0.5 * (p + q), q))  # (3, pieces)
    weights = np.array([1.0, 4.0, 1.0])[:, None] * (q - p) / 6.0
    section_of = np.searchsorted(starts, nodes[1], side="right") - 1
    onehot = (section_of[:, None] == np.arange(S)).astype(float)  # (pieces, S)

    rows, y, keys, extents = [], [], [], []
    for key, fx, fzs, x, rel, kept, _ in cases:
        M = _sagging_moment(fx, fzs, span, nodes)  # (3, pieces)
        lo_c, hi_c = min(fx.min(), span[0]), max(fx.max(), span[1])
        for xi, d, j in zip(x, rel, kept, strict=True):
            m = _sagging_moment(np.array([xi]), np.array([1.0]), span, nodes)
            row = (weights * M * m).sum(axis=0) @ onehot
            gkey = f"{key}.gauges[{j}]"
            signs = np.sign(row[np.abs(row) > 1e-12 * np.abs(row).max(initial=0.0)])
            if signs.size and np.all(signs == signs[0]) and d * signs[0] < 0.0:
                up = signs[0] > 0
                raise IdentificationError(
                    f"{gkey}.deflection: {d:g} m relative to the support line, but these "
                    f"loads move the chassis {'up' if up else 'down'} there for any "
                    "positive EI (ISO: fz and deflection positive up, a sagging chassis "
                    "reads negative); check the sign"
                )
            rows.append(row)
            y.append(d)
            keys.append(gkey)
            extents.append((max(lo_c, min(xi, span[0])), min(hi_c, max(xi, span[1]))))
    A = np.array(rows).reshape(len(rows), S)
    names = [f"sections[{s}] ([{starts[s]:g}, {ends[s]:g}] m)" for s in range(S)]
    covariance = block_diag(*(case[-1] for case in cases))
    comp, rel_err, condition, residuals = _fit_compliances(
        A, np.array(y), 0, names, keys, "EI", "load_cases", covariance
    )
    return SectionFit(
        starts,
        ends,
        1.0 / comp,
        _identified_over(starts, ends, extents),
        rel_err,
        residuals,
        keys,
        S,
        condition,
    )


# ----------------------------------------------------------------------------- torsion


def torque_from_load_cells(load_cell_change: float, track: float) -> float:
    """Torque (N m) T = ΔF · track twisting the chassis: ``load_cell_change`` ΔF (N) is the
    rise of the vertical force under the shimmed wheel (the other wheel of the pair loses as
    much), ``track`` (m) the lateral spacing of the two wheels."""
    dF = _finite(load_cell_change, "load_cell_change")
    if dF <= 0.0:
        raise IdentificationError(
            f"load_cell_change: {dF:g} N; the force under the shimmed wheel must rise "
            "(give the rise, positive, in N)"
        )
    return dF * _positive(track, "track", "m")


def twist_from_shim(shim_height: float, track: float) -> float:
    """Twist (rad) between the two supports, θ = h / track (small angle): ``shim_height``
    h (m) under one wheel, ``track`` (m) the lateral spacing of the wheels. Valid when the
    supports do not yield in roll (blocked suspension); inclinometers remove that need."""
    h = _positive(shim_height, "shim_height", "m")
    s = _positive(track, "track", "m")
    if h >= s:
        raise IdentificationError(f"shim_height: {h:g} m is not small against the track {s:g} m")
    return h / s


def gj_from_torsion(torque: float, span: float, twist: float) -> float:
    """GJ (N m²/rad) = T L / θ of the length ``span`` L (m) twisted by ``twist`` θ (rad)
    under ``torque`` T (N m); T and θ of the same sign (or both magnitudes)."""
    L = _positive(span, "span", "m")
    T = _finite(torque, "torque")
    theta = _finite(twist, "twist")
    if T == 0.0 or theta == 0.0 or (T > 0.0) != (theta > 0.0):
        raise IdentificationError(
            f"twist: {theta:g} rad under torque {T:g} N m: they must be non-zero and of one sign"
        )
    return T * L / theta


def gj_sections_from_roll(
    torque: float,
    supports: Sequence[float],
    inclinometers: Sequence[Inclinometer],
    chassis_length: float,
    sections: Sequence[float] = (0.0,),
) -> SectionFit:
    """GJ (N m²/rad) per section from roll angles along a chassis twisted between its two
    ``supports`` (m) by ``torque`` (N m, in the sense of :class:`~truckdyn.chassis.beam.
    Deformation`: the moment about forward x of everything ahead of a station, so the roll
    changes along the span as dφ/dx = −T/GJ; no torque outside the span).

    The roll at each inclinometer is φ_A − T Σ_s (1/GJ_s) L_s,i with φ_A the roll at the
    front support (an unknown: it absorbs any roll of the supports) and L_s,i the length of
    section s between the front support and the inclinometer (within the span). Bounded
    least squares in φ_A and the compliances; with one inclinometer at each section end it
    is GJ_s = T L_s / Δθ_s exactly.
    """
    length = _positive(chassis_length, "chassis_length", "m")
    xa, xb = _span(supports, length)
    starts = _sections(sections, length)
    ends = np.append(starts[1:], length)
    S = starts.size
    T = _finite(torque, "torque")
    if T == 0.0:
        raise IdentificationError("torque: is zero")
    xs, phis, keys = [], [], []
    for i, inc in enumerate(inclinometers):
        key = f"inclinometers[{i}]"
        x = _on_chassis(inc.x, f"{key}.x", length)
        if x in xs:
            raise IdentificationError(f"{key}.x: a second inclinometer at {x:g} m")
        xs.append(x)
        phis.append(_finite(inc.roll, f"{key}.roll"))
        keys.append(key)
    x = np.clip(np.array(xs), xa, xb)
    phi = np.array(phis)
    if x.size >= 2:
        first, last = int(np.argmin(x)), int(np.argmax(x))
        rise = (phi[last] - phi[first]) * -T
        if x[last] > x[first] and rise < 0.0:
            raise IdentificationError(
                f"{keys[last]}.roll: the roll changes by {phi[last] - phi[first]:g} rad from "
                f"{xs[first]:g} m to {xs[last]:g} m, against the torque (which makes it "
                f"{'rise' if T < 0 else 'fall'} rearward; ISO roll is positive left side up)"
            )
    # length of each section between the front support and each inclinometer
    covered = np.clip(np.minimum(x[:, None], ends) - np.maximum(xa, starts), 0.0, None)
    A = np.hstack((np.ones((x.size, 1)), -T * covered))
    names = [f"sections[{s}] ([{starts[s]:g}, {ends[s]:g}] m)" for s in range(S)]
    comp, rel_err, condition, residuals = _fit_compliances(
        A, phi, 1, names, keys, "GJ", "inclinometers"
    )
    extents = [(float(x.min()), float(x.max()))]
    return SectionFit(
        starts,
        ends,
        1.0 / comp,
        _identified_over(starts, ends, extents),
        rel_err,
        residuals,
        keys,
        S + 1,
        condition,
    )
