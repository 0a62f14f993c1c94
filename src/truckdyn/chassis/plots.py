"""Plots an engineer recognises: deformation along the chassis."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from truckdyn.chassis.values import Deformation
from truckdyn.io.files import write_atomic


def plot_chassis_deformation(d: Deformation, path: str | Path, title: str = "") -> Path:
    """Vertical deflection, vertical bending moment and twist along the chassis (PNG/SVG).

    The x axis is the station from the front end; supports are marked. Display units:
    mm, kN m and degrees (inside truckdyn everything is SI and radians).
    """
    x = d.stations
    fig, axes = plt.subplots(3, 1, figsize=(9, 8.5), sharex=True, constrained_layout=True)
    panels = (
        (d.vertical_deflection * 1e3, "vertical deflection [mm]", "tab:blue"),
        (
            d.bending_moment_vertical * 1e-3,
            "bending moment, vertical [kN m]\n(sagging +)",
            "tab:green",
        ),
        (np.degrees(d.twist), "twist φ [deg]\n(right side down +)", "tab:red"),
    )
    for ax, (y, label, colour) in zip(axes, panels, strict=True):
        ax.plot(x, y, color=colour, lw=1.8)
        ax.axhline(0.0, color="0.6", lw=0.8)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        for r in d.support_reactions:
            ax.axvline(r.x, color="0.3", lw=0.8, ls=":")
    for r in d.support_reactions:
        axes[0].annotate(
            f"{r.fz / 1e3:.1f} kN",
            (r.x, 1.0),
            xycoords=("data", "axes fraction"),
            ha="center",
            va="bottom",
            fontsize=8,
        )
    axes[-1].set_xlabel("station x from the front end [m]  (supports dotted, reactions on top)")
    axes[-1].set_xlim(x.min(), x.max())
    if title:
        fig.suptitle(title)
    fmt = Path(path).suffix.lstrip(".") or "png"
    out = write_atomic(path, lambda tmp: fig.savefig(tmp, format=fmt, dpi=120))
    plt.close(fig)
    return out
