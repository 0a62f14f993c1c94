"""The fit's overlay figure: measured, initial and fitted signals of each channel, in the
paper style of :func:`truckdyn.analysis.compare.plot_comparison` (filtered alike)."""

from __future__ import annotations

from pathlib import Path

from truckdyn.fit.identify import FitResult
from truckdyn.io.result import save_figure


def plot_fit(result: FitResult, case: int = 0, *, title: str = "", path: str | Path | None = None):
    """One panel per channel (stacked): measured solid black, the starting vehicle dotted
    grey, the fitted one dashed red. Returns the figure; writes it too when ``path`` is
    given."""
    import matplotlib.pyplot as plt

    before, after = result.comparisons["initial"][case], result.comparisons["final"][case]
    names = list(after.metrics)
    fig, axes = plt.subplots(
        len(names), 1, sharex=True, squeeze=False, figsize=(9.0, 1.2 + 2.0 * len(names)),
        constrained_layout=True,
    )  # fmt: skip
    t = after.time
    for ax, n in zip(axes[:, 0], names, strict=True):
        ax.plot(t, after.measured[n], color="black", lw=1.2, ls="-", label="measured")
        if before is not None:
            ax.plot(t, before.simulated[n], color="0.55", lw=1.2, ls=":", label="initial")
        ax.plot(t, after.simulated[n], color="tab:red", lw=1.4, ls="--", label="fitted")
        ax.set_title(n, loc="left", fontsize=9)
        ax.set_ylabel(f"[{after.metrics[n].unit}]")
        ax.grid(True, alpha=0.3)
    axes[-1, 0].set_xlabel("time [s]")
    axes[-1, 0].set_xlim(t[0], t[-1])
    axes[0, 0].legend(loc="best", fontsize=8, frameon=False)
    filt = (
        f"zero-phase Butterworth low-pass {after.cutoff_hz:g} Hz"
        if after.cutoff_hz is not None
        else "unfiltered"
    )
    fig.suptitle(
        f"{title + ': ' if title else ''}measured, initial and fitted ({filt})", fontsize=10
    )
    if path is not None:
        save_figure(fig, path)
    return fig
