"""Plots of the steady-state model: deformation along each chassis at one a_y, and roll
against a_y for several chassis models side by side. Display units: mm, degrees, g (inside,
SI and radians)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from truckdyn.constants import G
from truckdyn.io.files import write_atomic
from truckdyn.steady.results import SteadyResult


def _save(fig, path: str | Path) -> Path:
    fmt = Path(path).suffix.lstrip(".") or "png"
    out = write_atomic(path, lambda tmp: fig.savefig(tmp, format=fmt, dpi=120))
    plt.close(fig)
    return out


def plot_steady(result: SteadyResult, path: str | Path, title: str = "") -> Path:
    """Vertical displacement and roll along every chassis (one column per unit); axles
    dotted. Rigid and lumped chassis: their rigid motion from the static state; a beam: its
    deflection on its mounts."""
    n = len(result.units)
    fig, axes = plt.subplots(
        2, n, figsize=(4.2 * n, 6.0), squeeze=False, sharey="row", constrained_layout=True
    )
    for j, u in enumerate(result.units):
        top, bottom = axes[0, j], axes[1, j]
        top.plot(u.stations, u.vertical * 1e3, color="tab:blue", lw=1.8)
        bottom.plot(u.stations, np.degrees(u.roll), color="tab:red", lw=1.8)
        top.set_title(f"{u.name} ({u.kind}): twist {np.degrees(u.twist):.2f}°")
        for ax in (top, bottom):
            for x in u.suspension_x:
                ax.axvline(x, color="0.4", lw=0.8, ls=":")
            ax.grid(True, alpha=0.3)
        bottom.set_xlabel("station x from the unit's front end [m]")
    axes[0, 0].set_ylabel("vertical displacement [mm]")
    axes[1, 0].set_ylabel("roll φ [deg] (right side down +)")
    fig.suptitle(title or f"steady turn at {result.ay / G:.3f} g")
    return _save(fig, path)


def plot_roll_sweep(
    sweeps: dict[str, list[SteadyResult]], path: str | Path, title: str = ""
) -> Path:
    """Roll at the front and rear end of each unit against a_y, one panel per chassis
    model (``{label: results along the ramp}``), side by side on shared axes."""
    labels = list(sweeps)
    fig, axes = plt.subplots(
        1,
        len(labels),
        figsize=(5.0 * len(labels), 4.5),
        sharey=True,
        squeeze=False,
        constrained_layout=True,
    )
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for ax, label in zip(axes[0], labels, strict=True):
        results = sweeps[label]
        ay = np.array([r.ay / G for r in results])
        for i, name in enumerate(u.name for u in results[0].units):
            rolls = np.array([[r.units[i].roll[0], r.units[i].roll[-1]] for r in results])
            colour = colours[i % len(colours)]
            ax.plot(ay, np.degrees(rolls[:, 0]), color=colour, lw=1.8, label=f"{name} front")
            ax.plot(
                ay, np.degrees(rolls[:, 1]), color=colour, lw=1.8, ls="--", label=f"{name} rear"
            )
        ax.set_title(f"{label}: rollover at {ay[-1]:.3f} g")
        ax.set_xlabel("lateral acceleration a_y [g]")
        ax.grid(True, alpha=0.3)
    axes[0, 0].set_ylabel("roll φ [deg] (right side down +)")
    axes[0, -1].legend(fontsize=8)
    if title:
        fig.suptitle(title)
    return _save(fig, path)
