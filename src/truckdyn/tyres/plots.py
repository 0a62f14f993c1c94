"""Tyre characteristic plots: Fy(α), Fx(κ), Mz(α) at several loads and the friction ellipse."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from truckdyn.io.files import write_atomic


def plot_curves(curves: dict, path: str | Path, title: str = "") -> Path:
    """Four panels from :func:`truckdyn.tyres.cli.characteristic_curves` output (PNG/SVG).

    Display units: kN, kN m, degrees and percent slip; ISO-W signs (α > 0 gives Fy < 0 for
    a usual tyre).
    """
    fig, axes = plt.subplots(2, 2, figsize=(11, 8.5), constrained_layout=True)
    (ax_fy, ax_fx), (ax_mz, ax_el) = axes
    alpha_deg = np.degrees(curves["alpha"])
    kappa_pct = 100.0 * curves["kappa"]
    for fz, c in zip(curves["fz"], curves["by_load"], strict=True):
        label = f"Fz = {fz / 1e3:.1f} kN"
        ax_fy.plot(alpha_deg, c["fy"] / 1e3, label=label)
        ax_fx.plot(kappa_pct, c["fx"] / 1e3, label=label)
        ax_mz.plot(alpha_deg, c["mz"] / 1e3, label=label)
        for fx, fy in c["ellipse"]:
            ax_el.plot(fy / 1e3, fx / 1e3, lw=0.9, color=ax_fy.lines[-1].get_color())
    panels = (
        (ax_fy, "slip angle α [deg]", "lateral force Fy [kN]", "Fy(α), κ = 0"),
        (ax_fx, "longitudinal slip κ [%]", "longitudinal force Fx [kN]", "Fx(κ), α = 0"),
        (ax_mz, "slip angle α [deg]", "aligning moment Mz [kN m]", "Mz(α), κ = 0"),
        (ax_el, "Fy [kN]", "Fx [kN]", "friction ellipse: κ sweeps at fixed α"),
    )
    for ax, xlabel, ylabel, name in panels:
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.set_title(name, fontsize=10)
        ax.axhline(0.0, color="0.6", lw=0.8)
        ax.axvline(0.0, color="0.6", lw=0.8)
        ax.grid(True, alpha=0.3)
    ax_el.set_aspect("equal", adjustable="datalim")
    ax_fy.legend(fontsize=8)
    if title:
        fig.suptitle(title)
    path = Path(path)
    write_atomic(path, lambda tmp: fig.savefig(tmp, dpi=120, format=path.suffix[1:] or "png"))
    plt.close(fig)
    return path
