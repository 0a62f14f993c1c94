"""Python facade over the compiled tyre kernels: steady-state evaluation of one tyre or of all
tyres of a vehicle in one compiled call.

Inputs are SI and ISO-W (docs/tyres.md): ``fz`` [N], ``kappa`` [-] (κ > 0 driving, −1
locked), ``alpha`` [rad] (tan α = Vcy/|Vcx|), ``gamma`` [rad], ``vx`` [m/s] (longitudinal speed
of the contact point, default the file's LONGVL), ``pressure`` [Pa] (default INFLPRES; MF 6.x
only), ``mu`` [-] road friction scale (1 = the road the file was measured on).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from importlib import resources
from pathlib import Path
from typing import Literal, Protocol

import numpy as np

from . import kernel, vertical
from .mf import ELLIPSE, LIMITS, MIRROR, N_OUT, OUT_NAMES
from .params import DEFAULTS, KIND_FIALA, KIND_LINEAR, PARAM_NAMES, P
from .tir import MagicFormulaTyre, TyreFileError, load_tir
from .vertical import N_VERT, VERT_NAMES

Combined = Literal["file", "pacejka", "ellipse"]
Side = Literal["left", "right"] | None


class TyreModel(Protocol):
    """What every tyre model (Magic Formula, linear, Fiala) offers the kernels."""

    kind: int
    version: int
    params: np.ndarray


def shipped_tyres() -> list[str]:
    """Names (file stems) of the ``.tir`` files shipped with truckdyn."""
    folder = resources.files("truckdyn") / "data" / "tyres"
    return sorted(p.name[:-4] for p in folder.iterdir() if p.name.endswith(".tir"))


def shipped_tyre_path(name: str) -> Path:
    """Path of the shipped ``.tir`` file ``name`` (stem, or stem + '.tir')."""
    stem = name.removesuffix(".tir")
    if stem not in shipped_tyres():
        raise TyreFileError(f"no shipped tyre {name!r}; shipped: {', '.join(shipped_tyres())}")
    return Path(str(resources.files("truckdyn") / "data" / "tyres" / f"{stem}.tir"))


def load_tyre(name_or_path: str | Path) -> MagicFormulaTyre:
    """A ``.tir`` file by path, or a shipped one by name (e.g. ``'CityBus_Pac02Tire'``)."""
    path = Path(name_or_path)
    if not path.exists() and str(name_or_path).removesuffix(".tir") in shipped_tyres():
        path = shipped_tyre_path(str(name_or_path))
    return load_tir(path)


def with_rolling_resistance(tyre: MagicFormulaTyre, c_rr: float) -> MagicFormulaTyre:
    """A copy of ``tyre`` whose rolling-resistance moment is replaced by that of a
    rolling-resistance coefficient ``c_rr`` [-] (force per load, as the EU tyre label's kg/t
    ÷ 1000): My = −C_rr·r_l·Fz, r_l the loaded radius at FNOMIN, so a free-rolling tyre (its
    spin balanced, Fx·r_l = My) carries Fx = −C_rr·Fz (to within r_l(Fz)/r_l(FNOMIN)).

    In MF terms (docs/tyres.md, both families: My = −R0·Fz·LMY·QSY1 once QSY2–6 = 0,
    QSY7 = 1, QSY8 = 0): QSY1 = C_rr·r_l/R0 with LMY = 1; no speed, Fx, camber or pressure
    terms.
    """
    if not 0.0 <= c_rr < 1.0:
        raise ValueError(f"rolling resistance: expected a coefficient in [0, 1), got {c_rr!r}")
    q = tyre.params.copy()
    rl = float(radii(tyre, q[P.FNOMIN])["rl"][0])
    for name in ("QSY2", "QSY3", "QSY4", "QSY5", "QSY6", "QSY8"):
        q[getattr(P, name)] = 0.0
    q[P.QSY7] = 1.0
    q[P.LMY] = 1.0
    q[P.QSY1] = c_rr * rl / q[P.UNLOADED_RADIUS]
    return replace(tyre, params=q)


def two_sided_slip_range(params: np.ndarray) -> np.ndarray:
    """A copy of a parameter row whose valid slip range [KPUMIN, KPUMAX] is widened to be
    symmetric about zero. A file fitted in braking only (KPUMAX = 0, as the shipped G275
    files) would otherwise clip every positive slip to 0: a wheel driven, or rolled back
    against its brake, would get no longitudinal force at all. The Magic Formula itself
    (with its asymmetry PEX4) is evaluated on the positive side."""
    row = params.copy()
    reach = max(abs(row[P.KPUMIN]), abs(row[P.KPUMAX]))
    row[P.KPUMIN] = min(row[P.KPUMIN], -reach)
    row[P.KPUMAX] = max(row[P.KPUMAX], reach)
    return row


def measured_side(tyre: TyreModel) -> Side:
    """The side ``tyre`` describes: 'left' or 'right' from its file's TYRESIDE ('UNKNOWN' or
    none: 'left'), None for a tyre that is its own mirror image (TYRESIDE 'SYMMETRIC', and the
    linear and Fiala models, which have no asymmetric terms)."""
    if getattr(tyre, "kind", kernel.KIND_MF) != kernel.KIND_MF:
        return None
    side = getattr(tyre, "tyreside", "UNKNOWN")
    return None if side == "SYMMETRIC" else "right" if side == "RIGHT" else "left"


def flags_for(
    tyre: TyreModel, *, limits: bool = True, combined: Combined = "file", side: Side = None
) -> int:
    """Kernel flags of ``tyre``: limit checks, combined-slip method and mirroring.

    ``side`` is the side the tyre is mounted on (None: as measured). A ``.tir`` file describes
    the tyre on the side it was measured on (TYRESIDE); on the other side of the vehicle the
    tyre is its mirror image under y → −y: evaluated at (−α, −γ), Fy, Mx and Mz change sign
    (:data:`~truckdyn.tyres.mf.MIRROR`), so a symmetric vehicle has no net force at zero
    slip. 'UNKNOWN' (or no TYRESIDE) is taken as 'LEFT', as Project Chrono's Pac02 and MF
    tyres do (``Pac02Tire.cpp``: "unknown" → LEFT); 'SYMMETRIC' (a file fitted without the
    asymmetric terms) is never mirrored. See :data:`measured_side`.
    """
    if combined not in ("file", "pacejka", "ellipse"):
        raise ValueError(f"combined must be 'file', 'pacejka' or 'ellipse', got {combined!r}")
    if side not in (None, "left", "right"):
        raise ValueError(f"side must be 'left', 'right' or None, got {side!r}")
    flags = LIMITS if limits else 0
    fe = getattr(tyre, "fe_method", False)
    if combined == "ellipse" or (combined == "file" and fe):
        flags |= ELLIPSE
    measured = measured_side(tyre)
    if side is not None and measured is not None and side != measured:
        flags |= MIRROR
    return flags


def tables_of(tyres: Sequence[TyreModel]) -> tuple[np.ndarray, np.ndarray]:
    """The load–deflection and bottoming tables of ``tyres`` as padded arrays for the
    kernels: values (n, 4, m) (rows pen, fz, bottoming pen, bottoming fz) and counts (n, 2)."""
    found = [getattr(t, "tables", {}) for t in tyres]
    m = max(
        [2]
        + [
            len(tab[name])
            for tab in found
            for name in ("DEFLECTION_LOAD_CURVE", "BOTTOMING_CURVE")
            if name in tab
        ]
    )
    values = np.zeros((len(tyres), 4, m))
    counts = np.zeros((len(tyres), 2), dtype=np.int64)
    for i, tab in enumerate(found):
        for j, name in enumerate(("DEFLECTION_LOAD_CURVE", "BOTTOMING_CURVE")):
            if name in tab:
                rows = tab[name]
                values[i, 2 * j : 2 * j + 2, : len(rows)] = rows.T
                counts[i, j] = len(rows)
    return values, counts


class TyreSet:
    """The tyres of a vehicle, compiled into flat arrays for one kernel call.

    ``tyres`` may repeat the same model object; ``sides`` (one per tyre, 'left'/'right'/None)
    sets mirroring. ``steady_state`` evaluates every tyre at once.
    """

    def __init__(
        self,
        tyres: Sequence[TyreModel],
        sides: Sequence[Side] | None = None,
        *,
        limits: bool = True,
        combined: Combined = "file",
    ) -> None:
        if not tyres:
            raise ValueError("a TyreSet needs at least one tyre")
        sides = [None] * len(tyres) if sides is None else list(sides)
        if len(sides) != len(tyres):
            raise ValueError(f"expected {len(tyres)} sides, got {len(sides)}")
        self.tyres = list(tyres)
        self.params = np.ascontiguousarray(np.stack([t.params for t in tyres]))
        self.kind = np.array([t.kind for t in tyres], dtype=np.int64)
        self.version = np.array([t.version for t in tyres], dtype=np.int64)
        self.flags = np.array(
            [
                flags_for(t, limits=limits, combined=combined, side=s)
                for t, s in zip(tyres, sides, strict=True)
            ],
            dtype=np.int64,
        )
        self.index = np.arange(len(tyres), dtype=np.int64)
        self.tables, self.table_counts = tables_of(self.tyres)

    def __len__(self) -> int:
        return len(self.tyres)

    def steady_state_into(
        self,
        fz: np.ndarray,
        kappa: np.ndarray,
        alpha: np.ndarray,
        gamma: np.ndarray,
        vx: np.ndarray,
        pressure: np.ndarray,
        mu: np.ndarray,
        out: np.ndarray,
    ) -> None:
        """Allocation-free evaluation: one value per tyre in each input, ``out`` (n, N_OUT)."""
        kernel.steady(
            self.params,
            self.kind,
            self.version,
            self.flags,
            self.index,
            fz,
            kappa,
            alpha,
            gamma,
            vx,
            pressure,
            mu,
            out,
        )

    def new_state(self) -> np.ndarray:
        """A transient state (contact deflections u, v [m] per tyre) at rest: zeros (n, 2)."""
        return np.zeros((len(self), 2))

    def transient_step(
        self,
        state: np.ndarray,
        fz: np.ndarray,
        vx: np.ndarray,
        vsx: np.ndarray,
        vsy: np.ndarray,
        gamma: np.ndarray,
        pressure: np.ndarray,
        mu: np.ndarray,
        dt: float,
        out: np.ndarray,
        tau_low: float = 0.2,
    ) -> None:
        """Advance ``state`` by ``dt`` and write the forces (see :mod:`truckdyn.tyres.kernel`)."""
        kernel.transient_step(
            self.params,
            self.kind,
            self.version,
            self.flags,
            state,
            fz,
            vx,
            vsx,
            vsy,
            gamma,
            pressure,
            mu,
            dt,
            tau_low,
            out,
        )


def _column(x, n: int, name: str) -> np.ndarray:
    a = np.asarray(x, dtype=float)
    if a.ndim == 0:
        return np.full(n, float(a))
    if a.shape != (n,):
        raise ValueError(f"{name}: expected a scalar or {n} values, got shape {a.shape}")
    return np.ascontiguousarray(a)


def steady_state(
    tyre: TyreModel,
    fz,
    kappa,
    alpha,
    gamma=0.0,
    vx=None,
    pressure=None,
    mu=1.0,
    *,
    limits: bool = True,
    combined: Combined = "file",
    side: Side = None,
) -> dict[str, np.ndarray]:
    """Steady-state combined-slip forces and moments of ``tyre`` at many operating points.

    Scalars broadcast against the longest input. Returns arrays ``fx, fy, mz, mx, my``
    [N, N m] in ISO-W axes, ``fz_used`` [N] (after the limit checks), ``kxk`` [N],
    ``kya`` [N/rad], ``mux``, ``muy`` [-], ``t`` [m] (pneumatic trail), ``mzr`` [N m].
    """
    n = max(np.size(v) for v in (fz, kappa, alpha, gamma, mu))
    if vx is None:
        vx = tyre.params[P.LONGVL] if tyre.kind == kernel.KIND_MF else 10.0
    n = max(n, np.size(vx))
    cols = [
        _column(v, n, name)
        for v, name in (
            (fz, "fz"),
            (kappa, "kappa"),
            (alpha, "alpha"),
            (gamma, "gamma"),
            (vx, "vx"),
            (np.nan if pressure is None else pressure, "pressure"),
            (mu, "mu"),
        )
    ]
    out = np.empty((n, N_OUT))
    flags = np.array([flags_for(tyre, limits=limits, combined=combined, side=side)], np.int64)
    kernel.steady(
        tyre.params[None, :],
        np.array([tyre.kind], np.int64),
        np.array([tyre.version], np.int64),
        flags,
        np.zeros(n, np.int64),
        *cols,
        out,
    )
    return {name: out[:, j] for j, name in enumerate(OUT_NAMES)}


def _single(tyre: TyreModel, n: int):
    tabs, counts = tables_of([tyre])
    return (
        tyre.params[None, :],
        np.array([tyre.kind], np.int64),
        np.array([tyre.version], np.int64),
        tabs,
        counts,
        np.zeros(n, np.int64),
    )


def radii(
    tyre: TyreModel, fz, omega=0.0, fx=0.0, fy=0.0, gamma=0.0, pressure=None
) -> dict[str, np.ndarray]:
    """Deflection ``rho`` [m], loaded radius ``rl`` and effective rolling radius ``re`` [m],
    relaxation lengths ``sigma_x``, ``sigma_y`` [m] at load ``fz`` [N] and wheel speed
    ``omega`` [rad/s] (``fx``, ``fy`` [N] enter the MF 6.x vertical stiffness)."""
    n = max(np.size(v) for v in (fz, omega, fx, fy, gamma))
    cols = [
        _column(v, n, name)
        for v, name in (
            (fz, "fz"),
            (omega, "omega"),
            (fx, "fx"),
            (fy, "fy"),
            (gamma, "gamma"),
            (np.nan if pressure is None else pressure, "pressure"),
        )
    ]
    params, kind, version, tabs, counts, index = _single(tyre, n)
    out = np.empty((n, N_VERT))
    vertical.vertical_state(params, kind, version, tabs, counts, index, *cols, out)
    return {name: out[:, j] for j, name in enumerate(VERT_NAMES)}


def vertical_parameters(tyre: TyreModel) -> dict[str, float]:
    """:func:`radii` at the nominal load and rest, as plain numbers."""
    return {k: float(v[0]) for k, v in radii(tyre, tyre.params[P.FNOMIN]).items()}


def vertical_force(
    tyre: TyreModel, rho, rho_dot=0.0, omega=0.0, fx=0.0, fy=0.0, pressure=None
) -> np.ndarray:
    """Fz [N] from deflection ``rho`` [m] and its rate [m/s]; 0 when off the ground."""
    n = max(np.size(v) for v in (rho, rho_dot, omega, fx, fy))
    cols = [
        _column(v, n, name)
        for v, name in (
            (rho, "rho"),
            (rho_dot, "rho_dot"),
            (omega, "omega"),
            (fx, "fx"),
            (fy, "fy"),
            (np.nan if pressure is None else pressure, "pressure"),
        )
    ]
    params, _, version, tabs, counts, index = _single(tyre, n)
    out = np.empty(n)
    vertical.vertical_forces(params, version, tabs, counts, index, *cols, out)
    return out


# ------------------------------------------------ simple models' parameter sets


@dataclass(frozen=True, eq=False)
class _SimpleTyre:
    """Common part of the simple models: a parameter vector in the shared layout."""

    params: np.ndarray
    version = 0
    tyreside = "UNKNOWN"
    fe_method = False

    @classmethod
    def of(
        cls,
        *,
        fnomin: float,
        kx: float,
        ky: float,
        mu_x: float,
        mu_y: float,
        unloaded_radius: float,
        vertical_stiffness: float,
        vertical_damping: float = 0.0,
        trail: float = 0.0,
        rolling_resistance: float = 0.0,
        slide: float = 1.0,
        relaxation_x: float = 0.0,
        relaxation_y: float = 0.0,
        longvl: float = 16.7,
        vxlow: float = 1.0,
    ):
        """A model from its parameters (SI; stiffnesses at load ``fnomin``, signed as in ISO-W)."""
        values = {
            "FNOMIN": fnomin,
            "SIMPLE_KX": kx,
            "SIMPLE_KY": ky,
            "SIMPLE_MUX": mu_x,
            "SIMPLE_MUY": mu_y,
            "UNLOADED_RADIUS": unloaded_radius,
            "VERTICAL_STIFFNESS": vertical_stiffness,
            "VERTICAL_DAMPING": vertical_damping,
            "SIMPLE_TRAIL": trail,
            "SIMPLE_RR": rolling_resistance,
            "SIMPLE_SLIDE": slide,
            "SIMPLE_SIGMA_X": relaxation_x,
            "SIMPLE_SIGMA_Y": relaxation_y,
            "LONGVL": longvl,
            "VXLOW": vxlow,
        }
        for name, value in (
            ("fnomin", fnomin),
            ("mu_x", mu_x),
            ("mu_y", mu_y),
            ("unloaded_radius", unloaded_radius),
            ("vertical_stiffness", vertical_stiffness),
            ("longvl", longvl),
        ):
            if not value > 0:
                raise ValueError(f"{name} must be positive, got {value}")
        if not 0.0 < slide <= 1.0:
            raise ValueError(f"slide must be in (0, 1], got {slide}")
        params = np.array([DEFAULTS[n] for n in PARAM_NAMES], dtype=float)
        for name, value in values.items():
            params[P[name]] = float(value)
        return cls(params)

    @classmethod
    def from_mf(cls, tyre, fz: float | None = None):
        """Parameters derived from a Magic Formula tyre at load ``fz`` (default FNOMIN): the
        MF's slopes dFx/dκ, dFy/dα and the trail −dMz/dFy at zero slip, its peak friction
        μx, μy, its vertical, rolling-resistance and relaxation data; so both have the same
        slopes at small slip at that load (the MF's offsets SHx, SVy, … are not carried)."""
        fz = tyre["FNOMIN"] if fz is None else float(fz)
        h = 1e-7
        r = steady_state(
            tyre, fz, [-h, h, 0.0, 0.0], [0.0, 0.0, -h, h], 0.0, combined="pacejka", limits=False
        )
        fnom = tyre["FNOMIN"]
        kx = (r["fx"][1] - r["fx"][0]) / (2 * h)
        ky = (r["fy"][3] - r["fy"][2]) / (2 * h)
        dmz = (r["mz"][3] - r["mz"][2]) / (2 * h)
        vert = vertical_parameters(tyre)
        return cls.of(
            fnomin=fnom,
            kx=kx * fnom / fz,
            ky=ky * fnom / fz,
            mu_x=abs(r["mux"][0]),
            mu_y=abs(r["muy"][0]),
            unloaded_radius=tyre["UNLOADED_RADIUS"],
            vertical_stiffness=tyre["VERTICAL_STIFFNESS"],
            vertical_damping=tyre["VERTICAL_DAMPING"],
            trail=-dmz / ky if ky != 0 else 0.0,
            rolling_resistance=-r["my"][0] / (tyre["UNLOADED_RADIUS"] * fz),
            relaxation_x=vert["sigma_x"],
            relaxation_y=vert["sigma_y"],
            longvl=tyre["LONGVL"],
            vxlow=tyre["VXLOW"],
        )

    def __getitem__(self, name: str) -> float:
        return float(self.params[P[name]])


class LinearTyre(_SimpleTyre):
    """Linear tyre with a friction-ellipse cap (see the module docstring)."""

    kind = KIND_LINEAR


class FialaTyre(_SimpleTyre):
    """Fiala brush tyre (see the module docstring)."""

    kind = KIND_FIALA
