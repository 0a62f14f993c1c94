"""Vehicle parameters fitted to measured time histories (docs/fit.md).

The parameters are key paths into the vehicle file (:mod:`truckdyn.describe.keypaths`, as a
study varies them), each with bounds. For a trial vector every case (a manoeuvre and its
measurement) is simulated, simulated and measured channels are brought onto the measured time
base and filtered alike by :func:`truckdyn.analysis.compare.compare` (zero-phase Butterworth),
and the residual of channel c at sample k is (s − m) / σ_c, σ_c the channel's noise rms (given,
or estimated from the record's second differences: √(mean (Δ²m)²/6), exact for white noise
on a signal smooth at the sampling rate). ``scipy.optimize.least_squares`` (trust-region
reflective, bounds, the robust ``soft_l1`` loss at 1 σ) minimises their sum of squares over
the parameters relative to their initial values; the Jacobian is by forward differences.

Uncertainty, from the Jacobian J at the optimum (relative parameters): C = (JᵀJ)⁻¹. The
residuals are filtered noise, correlated from sample to sample; because they are weighted by
the noise rms of the raw record and the simulated sensitivities lie below the cutoff (so the
filter leaves them unchanged), (JᵀJ)⁻¹ is their covariance without the residual-variance
factor a white-residual fit would use. It holds while the model can reproduce the record up
to the noise; model error is not in it. Unidentifiable: a parameter with |r| > 0.95 to
another (:data:`MAX_CORRELATION`), or one taking part (|component| > 0.3) in a singular
direction of J whose relative standard error exceeds 10 % (:data:`MAX_DIRECTION_STD`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from truckdyn.analysis.compare import Measurement, compare, read_measurement
from truckdyn.analysis.filters import DEFAULT_CUTOFF_HZ, filtfilt_gain, sampling_rate
from truckdyn.describe import keypaths
from truckdyn.describe.files import SpecError, read_yaml
from truckdyn.describe.manoeuvre import Manoeuvre, load_manoeuvre
from truckdyn.describe.tree import Sources
from truckdyn.describe.vehicle import find_vehicle, load_vehicle
from truckdyn.io.result import Result
from truckdyn.run.simulation import prepare, simulate

MAX_CORRELATION = 0.95  # |r| above which two parameters are not told apart
MAX_DIRECTION_STD = 0.10  # relative std error of a direction of J beyond which it is unseen
DIRECTION_SHARE = 0.3  # |component| in such a direction that flags a parameter
MAX_MISFIT = 2.0  # residual rms / the filtered noise's beyond which the model misses the record
DIFF_STEP = 1e-3  # relative forward-difference step of the Jacobian
UNIT_RATIO = 10.0  # measured/simulated peak ratio beyond which a column's unit is suspect


class FitError(ValueError):
    """A fit that cannot be set up: the message names the file, column or parameter."""


@dataclass(frozen=True)
class Parameter:
    """A vehicle-file value to fit: its key path and bounds (the file's units)."""

    path: str
    low: float
    high: float

    @classmethod
    def parse(cls, text: str) -> Parameter:
        """``PATH=LOW..HIGH`` (``units[trailer].chassis.GJ=3e5..2e6``)."""
        path, _, bounds = text.partition("=")
        low, _, high = bounds.partition("..")
        path = path.strip()
        try:
            low, high = float(low), float(high)
        except ValueError:
            raise FitError(
                f"--param: expected PATH=LOW..HIGH (units[trailer].chassis.GJ=3e5..2e6), "
                f"got {text!r}"
            ) from None
        keypaths.parse(path)
        if not (math.isfinite(low) and math.isfinite(high) and low < high):
            raise FitError(f"--param {path}: expected finite LOW < HIGH, got {low:g}..{high:g}")
        return cls(path, low, high)


@dataclass(frozen=True)
class Case:
    """A manoeuvre (path, shipped name or validated) and the measurement of it."""

    manoeuvre: str | Path | Manoeuvre
    measurement: str | Path | Measurement


@dataclass
class FitResult:
    """The fitted values and their uncertainty (module docstring)."""

    parameters: list[Parameter]
    initial: np.ndarray
    value: np.ndarray
    std_error: np.ndarray  # NaN where undetermined
    correlation: np.ndarray
    cost_initial: float
    cost_final: float
    simulations: int
    unidentifiable: list[str]
    rms_initial: dict[str, float]  # residual rms per "case:channel", channel units
    rms_final: dict[str, float]
    status: str
    misfit: float  # residual rms at the optimum / the rms filtered white noise would leave
    comparisons: dict = field(default_factory=dict)  # {"initial"/"final": [Comparison]}

    def to_dict(self) -> dict:
        """The ``--json`` report (NaN as null)."""

        def clean(v: float) -> float | None:
            return float(v) if math.isfinite(v) else None

        return {
            "parameters": [
                {"path": p.path, "initial": float(i), "value": float(v), "std_error": clean(s)}
                for p, i, v, s in zip(
                    self.parameters, self.initial, self.value, self.std_error, strict=True
                )
            ],
            "cost_initial": self.cost_initial,
            "cost_final": self.cost_final,
            "simulations": self.simulations,
            "unidentifiable": list(self.unidentifiable),
            "correlation": [[clean(c) for c in row] for row in self.correlation],
        }

    def table(self) -> str:
        """Values, standard errors and residual rms before and after, as text."""
        w = max(len(p.path) for p in self.parameters)
        lines = [f"{'parameter':<{w}} {'initial':>11} {'fitted':>11} {'std error':>10}"]
        for p, i, v, s in zip(
            self.parameters, self.initial, self.value, self.std_error, strict=True
        ):
            flag = "  unidentifiable" if p.path in self.unidentifiable else ""
            lines.append(f"{p.path:<{w}} {i:11.5g} {v:11.5g} {s:10.3g}{flag}")
        w = max(len(n) for n in self.rms_initial)
        lines.append(f"{'residual rms':<{w}} {'initial':>11} {'fitted':>11}")
        for n, before in self.rms_initial.items():
            lines.append(f"{n:<{w}} {before:11.4g} {self.rms_final[n]:11.4g}")
        lines.append(
            f"misfit {self.misfit:.3g} (residual rms over what the noise alone leaves; above "
            f"{MAX_MISFIT:g} the model misses the record and the standard errors omit it)"
        )
        lines.append(
            f"cost {self.cost_initial:.6g} -> {self.cost_final:.6g}, "
            f"{self.simulations} simulations ({self.status})"
        )
        return "\n".join(lines)


def noise_rms(measurement: Measurement, channel: str) -> float:
    """Noise rms of a measured column from its second differences (module docstring)."""
    return float(np.sqrt(np.mean(np.diff(measurement.signals[channel], 2) ** 2) / 6.0))


def _measurement(m: str | Path | Measurement) -> Measurement:
    return m if isinstance(m, Measurement) else read_measurement(m)


def _check_columns(meas: Measurement, channels: Sequence[str], result: Result) -> None:
    """Columns present, known to the result, in its units, of a plausible size."""
    missing = [c for c in channels if c not in meas.signals]
    if missing:
        have = ", ".join(meas.signals) or "none"
        raise FitError(f"{meas.path}: column(s) missing: {', '.join(missing)} (columns: {have})")
    for c in channels:
        if c not in result:
            raise FitError(f"{meas.path}: column {c}: not a result channel (truckdyn channels)")
        given = meas.units[c]
        if given is not None and given != result.unit(c):
            raise FitError(
                f"{meas.path}: column {c} is in [{given}] but the channel is in [{result.unit(c)}]"
            )
        span = (result.time >= meas.time[0]) & (result.time <= meas.time[-1])
        peak_m = float(np.max(np.abs(meas.signals[c])))
        peak_s = float(np.max(np.abs(result[c][span]), initial=0.0))
        if peak_s > 0 and not 1 / UNIT_RATIO <= peak_m / peak_s <= UNIT_RATIO:
            raise FitError(
                f"{meas.path}: column {c}: peak {peak_m:.4g} against {peak_s:.4g} "
                f"[{result.unit(c)}] simulated: a factor {peak_m / peak_s:.3g}, units that "
                f"cannot be right (the column must be in {result.unit(c)})"
            )


def fit(
    vehicle: str | Path,
    cases: Sequence[Case],
    params: Sequence[Parameter],
    channels: Sequence[str],
    weights: Mapping[str, float] | None = None,
    *,
    cutoff_hz: float | None = DEFAULT_CUTOFF_HZ,
    chassis: str | None = None,
    dt: float | None = None,
    max_simulations: int = 200,
) -> FitResult:
    """Fit ``params`` of ``vehicle`` so that its simulations of ``cases`` match their
    measured ``channels`` (module docstring). ``weights`` ``{channel: noise rms}`` in the
    channel's unit (default: estimated per case). Raises :class:`FitError` or
    :class:`~truckdyn.describe.files.SpecError` for bad input."""
    if not channels:
        raise FitError("no channels to fit (--channel NAME)")
    mans = [
        c.manoeuvre if isinstance(c.manoeuvre, Manoeuvre) else load_manoeuvre(c.manoeuvre)
        for c in cases
    ]
    meas = [_measurement(c.measurement) for c in cases]
    sigma: list[dict[str, float]] = []
    for m in meas:
        s = {}
        for c in channels:
            if c not in m.signals:
                raise FitError(
                    f"{m.path}: column(s) missing: {c} (columns: {', '.join(m.signals)})"
                )
            s[c] = float(weights[c]) if weights and c in weights else noise_rms(m, c)
            if not s[c] > 0:
                raise FitError(
                    f"{m.path}: column {c}: noise rms {s[c]:g} must be positive (--weights)"
                )
        sigma.append(s)
    first = [True]

    def evaluate(combination) -> tuple[np.ndarray, list]:
        vm = prepare(combination, chassis)
        parts, comps = [], []
        for man, m, s in zip(mans, meas, sigma, strict=True):
            result = simulate(vm, man, dt=dt)
            if first[0]:
                _check_columns(m, channels, result)
            if result.info.status != "success":
                parts.append(np.full(len(m.time) * len(channels), 1e3))
                comps.append(None)
                continue
            comp = compare(result, m, channels=channels, cutoff_hz=cutoff_hz)
            comps.append(comp)
            parts += [(comp.simulated[c] - comp.measured[c]) / s[c] for c in channels]
        first[0] = False
        return np.concatenate(parts), comps

    out = solve(vehicle, params, evaluate, max_simulations)
    out.rms_initial = _rms(out.comparisons["initial"], cases)
    out.rms_final = _rms(out.comparisons["final"], cases)
    out.misfit = out.misfit / _filtered_noise(meas[0].time, cutoff_hz)
    return out


def solve(
    vehicle: str | Path, params: Sequence[Parameter], evaluate, max_evaluations: int
) -> FitResult:
    """The least-squares fit of ``params`` (module docstring): ``evaluate(combination)`` gives
    the residuals of a trial vehicle in noise units and what to keep of the trial (kept for
    the start and the optimum under ``comparisons``). ``misfit`` is left as the residuals' rms
    at the optimum; ``rms_initial``/``rms_final`` empty."""
    from scipy.optimize import least_squares

    if not params:
        raise FitError("no parameters to fit (--param PATH=LOW..HIGH)")
    tree = _plain_tree(vehicle)
    initial = np.array([_number(tree, p) for p in params])
    for p, x in zip(params, initial, strict=True):
        if not p.low <= x <= p.high:
            raise FitError(
                f"--param {p.path}: the file's value {x:g} is outside {p.low:g}..{p.high:g}"
            )
    scale = np.where(initial != 0.0, np.abs(initial), 1.0)
    path = find_vehicle(vehicle)
    cache: dict[bytes, tuple[np.ndarray, object]] = {}

    def run(u: np.ndarray) -> tuple[np.ndarray, object]:
        key = np.asarray(u, dtype=float).tobytes()
        if key not in cache:
            edits = {p.path: float(x) for p, x in zip(params, u * scale, strict=True)}
            cache[key] = evaluate(load_vehicle(path, edits))
        return cache[key]

    u0 = initial / scale
    r0, kept0 = run(u0)
    sol = least_squares(
        lambda u: run(u)[0],
        u0,
        bounds=(
            np.array([p.low for p in params]) / scale,
            np.array([p.high for p in params]) / scale,
        ),
        loss="soft_l1",
        f_scale=1.0,
        diff_step=DIFF_STEP,
        x_scale=1.0,
        max_nfev=max_evaluations,
    )
    std_rel, corr, unseen = _uncertainty(sol.jac)
    r1, kept1 = run(sol.x)
    return FitResult(
        list(params),
        initial,
        sol.x * scale,
        std_rel * scale,
        corr,
        float(_soft_l1_cost(r0)),
        float(sol.cost),
        len(cache),
        [params[i].path for i in unseen],
        {},
        {},
        sol.message,
        float(np.sqrt(np.mean(r1**2))),
        {"initial": kept0, "final": kept1},
    )


def _filtered_noise(time: np.ndarray, cutoff_hz: float | None) -> float:
    """rms of unit white noise after the zero-phase low-pass: √(mean |H_ff|² over 0..fs/2)."""
    if cutoff_hz is None:
        return 1.0
    fs = sampling_rate(time)
    f = np.linspace(0.0, 0.5 * fs, 4001)[:-1]
    return float(np.sqrt(np.mean(filtfilt_gain(f, cutoff_hz, fs) ** 2)))


def _soft_l1_cost(r: np.ndarray) -> float:
    """The cost least_squares minimises (soft_l1 at f_scale 1): Σ (√(1 + r²) − 1)."""
    return float(np.sum(np.sqrt(1.0 + r**2) - 1.0))


def _uncertainty(jac: np.ndarray) -> tuple[np.ndarray, np.ndarray, list[int]]:
    """Relative standard errors, correlation and the unidentifiable parameters' indices
    from the Jacobian in relative parameters (module docstring)."""
    _, sv, vt = np.linalg.svd(np.asarray(jac, dtype=float), full_matrices=False)
    n = vt.shape[0]
    with np.errstate(divide="ignore"):
        inv = np.where(sv > sv[0] * 1e-12, 1.0 / sv, np.inf)
    finite = np.isfinite(inv)
    cov = (vt[finite].T * inv[finite] ** 2) @ vt[finite]
    std = np.sqrt(np.diag(cov))
    std[np.any(np.abs(vt[~finite]) > 1e-9, axis=0)] = math.nan
    with np.errstate(invalid="ignore", divide="ignore"):
        corr = cov / np.outer(std, std)
    np.fill_diagonal(corr, 1.0)
    unseen = set()
    for k in range(n):
        if not inv[k] <= MAX_DIRECTION_STD:
            unseen |= {i for i in range(n) if abs(vt[k, i]) > DIRECTION_SHARE}
    for i in range(n):
        for j in range(i + 1, n):
            if abs(corr[i, j]) > MAX_CORRELATION:
                unseen |= {i, j}
    return std, corr, sorted(unseen)


def _rms(comps: list, cases: Sequence[Case]) -> dict[str, float]:
    out = {}
    for k, comp in enumerate(comps):
        tag = f"{k}:" if len(cases) > 1 else ""
        if comp is None:
            continue
        for c, m in comp.metrics.items():
            out[f"{tag}{c}"] = m.rms_error
    return out


def _plain_tree(vehicle: str | Path) -> dict:
    """The vehicle file's tree with its includes resolved (what key paths act on)."""
    path = find_vehicle(vehicle)
    data = read_yaml(path)
    if not isinstance(data, dict):
        raise SpecError(f"{path}: expected a mapping of keys at the top level")
    return Sources(path).resolve(data, path, (), (), (path.resolve(),))


def _number(tree: dict, p: Parameter) -> float:
    try:
        value = keypaths.get(tree, p.path)
    except keypaths.KeyPathError as err:
        raise FitError(f"--param: {err}") from None
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise FitError(f"--param {p.path}: the file's value {value!r} is not a number")
    return float(value)


def fitted_tree(vehicle: str | Path, result: FitResult) -> dict:
    """The vehicle's tree (includes resolved) with the fitted values and every tyre file as
    a path that resolves from anywhere (a shipped tyre by its name)."""
    tree = keypaths.assign_all(
        _plain_tree(vehicle),
        {p.path: float(v) for p, v in zip(result.parameters, result.value, strict=True)},
    )
    combination = load_vehicle(find_vehicle(vehicle))
    from truckdyn.describe.vehicle import shipped_tyres

    for i, u in enumerate(combination.units):
        for j, a in enumerate(u.axles):
            where = a.tyre.path
            name = where.name if where.parent == shipped_tyres().resolve() else str(where)
            tree = keypaths.assign(tree, f"units[{i}].axles[{j}].tyre.file", name)
    return tree


def write_fitted(vehicle: str | Path, result: FitResult, out: str | Path, source: str) -> Path:
    """The fitted vehicle file at ``out`` (atomically): the tree of :func:`fitted_tree` under
    a comment naming the original file, the measurements and each fitted value."""
    import yaml

    from truckdyn.io.files import write_atomic

    lines = [
        f"# Fitted by truckdyn fit from {find_vehicle(vehicle)} to {source}",
        "# (includes resolved; the original file's comments say where the other values come from).",
        "# Fitted values (derived: least squares on the measurements, std error from J):",
    ]
    for p, i, v, s in zip(
        result.parameters, result.initial, result.value, result.std_error, strict=True
    ):
        flag = ", UNIDENTIFIABLE" if p.path in result.unidentifiable else ""
        lines.append(f"#   {p.path}: {v:.6g} (was {i:.6g}; std error {s:.3g}{flag})")
    text = "\n".join(lines) + "\n" + yaml.safe_dump(fitted_tree(vehicle, result), sort_keys=False)
    return write_atomic(out, lambda tmp: tmp.write_text(text, encoding="utf-8"))
