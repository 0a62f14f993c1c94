"""Python facade over the compiled tyre kernels: steady-state evaluation of one tyre or of all
tyres of a vehicle in one compiled call.

Inputs are SI and ISO-W (TYRES.md §3.7): ``fz`` [N], ``kappa`` [-] (κ > 0 driving, −1
locked), ``alpha`` [rad] (tan α = Vcy/|Vcx|), ``gamma`` [rad], ``vx`` [m/s] (longitudinal speed
of the contact point, default the file's LONGVL), ``pressure`` [Pa] (default INFLPRES; MF 6.x
only), ``mu`` [-] road friction scale (1 = the road the file was measured on).
"""

from __future__ import annotations

from collections.abc import Sequence
from importlib import resources
from pathlib import Path
from typing import Literal, Protocol

import numpy as np

from . import kernel
from .mf import ELLIPSE, LIMITS, MIRROR, N_OUT, OUT_NAMES
from .params import P
from .tir import MagicFormulaTyre, TyreFileError, load_tir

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
        raise TyreFileError(
            f"no shipped tyre {name!r}; shipped: {', '.join(shipped_tyres())}"
        )
    return Path(str(resources.files("truckdyn") / "data" / "tyres" / f"{stem}.tir"))


def load_tyre(name_or_path: str | Path) -> MagicFormulaTyre:
    """A ``.tir`` file by path, or a shipped one by name (e.g. ``'CityBus_Pac02Tire'``)."""
    path = Path(name_or_path)
    if not path.exists() and str(name_or_path).removesuffix(".tir") in shipped_tyres():
        path = shipped_tyre_path(str(name_or_path))
    return load_tir(path)


def flags_for(tyre: TyreModel, *, limits: bool = True, combined: Combined = "file",
              side: Side = None) -> int:
    """Kernel flags of ``tyre``: limit checks, combined-slip method and mirroring.

    ``side`` is the side the tyre is mounted on; it is mirrored when that is not the side the
    file was measured on (TYRESIDE 'LEFT'/'RIGHT'; 'UNKNOWN' never mirrors).
    """
    if combined not in ("file", "pacejka", "ellipse"):
        raise ValueError(f"combined must be 'file', 'pacejka' or 'ellipse', got {combined!r}")
    if side not in (None, "left", "right"):
        raise ValueError(f"side must be 'left', 'right' or None, got {side!r}")
    flags = LIMITS if limits else 0
    fe = getattr(tyre, "fe_method", False)
    if combined == "ellipse" or (combined == "file" and fe):
        flags |= ELLIPSE
    measured = getattr(tyre, "tyreside", "UNKNOWN")
    if side is not None and measured in ("LEFT", "RIGHT") and side.upper() != measured:
        flags |= MIRROR
    return flags


class TyreSet:
    """The tyres of a vehicle, compiled into flat arrays for one kernel call.

    ``tyres`` may repeat the same model object; ``sides`` (one per tyre, 'left'/'right'/None)
    sets mirroring. ``steady_state`` evaluates every tyre at once.
    """

    def __init__(self, tyres: Sequence[TyreModel], sides: Sequence[Side] | None = None, *,
                 limits: bool = True, combined: Combined = "file") -> None:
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
            [flags_for(t, limits=limits, combined=combined, side=s)
             for t, s in zip(tyres, sides, strict=True)], dtype=np.int64,
        )
        self.index = np.arange(len(tyres), dtype=np.int64)

    def __len__(self) -> int:
        return len(self.tyres)

    def steady_state_into(self, fz: np.ndarray, kappa: np.ndarray, alpha: np.ndarray,
                          gamma: np.ndarray, vx: np.ndarray, pressure: np.ndarray,
                          mu: np.ndarray, out: np.ndarray) -> None:
        """Allocation-free evaluation: one value per tyre in each input, ``out`` (n, N_OUT)."""
        kernel.steady(self.params, self.kind, self.version, self.flags, self.index, fz, kappa,
                      alpha, gamma, vx, pressure, mu, out)


def _column(x, n: int, name: str) -> np.ndarray:
    a = np.asarray(x, dtype=float)
    if a.ndim == 0:
        return np.full(n, float(a))
    if a.shape != (n,):
        raise ValueError(f"{name}: expected a scalar or {n} values, got shape {a.shape}")
    return np.ascontiguousarray(a)


def steady_state(tyre: TyreModel, fz, kappa, alpha, gamma=0.0, vx=None, pressure=None,
                 mu=1.0, *, limits: bool = True, combined: Combined = "file",
                 side: Side = None) -> dict[str, np.ndarray]:
    """Steady-state combined-slip forces and moments of ``tyre`` at many operating points.

    Scalars broadcast against the longest input. Returns arrays ``fx, fy, mz, mx, my``
    [N, N m] in ISO-W axes, ``fz_used`` [N] (after the limit checks), ``kxk`` [N],
    ``kya`` [N/rad], ``mux``, ``muy`` [-], ``t`` [m] (pneumatic trail), ``mzr`` [N m].
    """
    n = max(np.size(v) for v in (fz, kappa, alpha, gamma, mu))
    if vx is None:
        vx = tyre.params[P.LONGVL] if tyre.kind == kernel.KIND_MF else 10.0
    n = max(n, np.size(vx))
    cols = [_column(v, n, name) for v, name in (
        (fz, "fz"), (kappa, "kappa"), (alpha, "alpha"), (gamma, "gamma"), (vx, "vx"),
        (np.nan if pressure is None else pressure, "pressure"), (mu, "mu"))]
    out = np.empty((n, N_OUT))
    flags = np.array([flags_for(tyre, limits=limits, combined=combined, side=side)], np.int64)
    kernel.steady(tyre.params[None, :], np.array([tyre.kind], np.int64),
                  np.array([tyre.version], np.int64), flags, np.zeros(n, np.int64), *cols, out)
    return {name: out[:, j] for j, name in enumerate(OUT_NAMES)}
