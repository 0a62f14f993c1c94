"""Paper-style figures of a run, a set chosen by the manoeuvre (docs/validation.md).

:func:`figures` writes PNGs into a folder; :func:`build_figures` returns the Matplotlib
figures (file name → figure) without writing them. The set (:data:`FIGURES`) is picked by the
manoeuvre's name (:func:`manoeuvre_kind`):

* ``acceleration`` (from standstill): ``drive.png`` (speed, engine speed, gear and clutch),
  ``longitudinal.png`` (ax at chassis CG and cabin front, cabin pitch rate, chassis and
  cabin roll rates), ``suspension.png``, ``cabin_suspension.png``;
* ``obstacle`` (one-sided bump): ``suspension.png``, ``vertical.png`` (az of chassis and
  cabin, chassis roll and pitch, cabin rates), ``cabin_suspension.png``;
* ``lane_change`` (double lane change): ``lateral.png`` (steering-wheel angle, ay of tractor,
  cabin and trailer, yaw rates, chassis and cabin roll rates), ``suspension.png``;
* ``braking`` (emergency braking): ``braking.png`` (speed, ax, pitch, cabin pitch rate, az),
  ``axle_loads.png`` (left + right tyre fz per axle), ``suspension.png``,
  ``cabin_suspension.png``;
* ``generic`` (any other): ``lateral.png``, ``longitudinal.png``, ``suspension.png``;

and always ``trajectory.png`` (CG paths), ``articulation.png`` (when a unit is towed) and
``chassis_deformation.png`` (beam chassis: ``UNIT.frame.twist`` and ``UNIT.frame.deflection``).
``suspension.png`` is the first unit's four corners (first and last axle, left and right) in a
2×2 grid, ``cabin_suspension.png`` its cabin's. Angles are plotted in deg, rates in deg/s,
accelerations in m/s², displacements in mm, speeds in km/h, engine speed in rpm, forces in
kN; a line's label is its channel name, with ``_deg``, ``_deg_s``, ``_mm``, ``_kmh``,
``_rpm`` or ``_kn`` appended when it is plotted in another unit than the channel's (its
``gid`` is always the bare channel name).

With a measurement (CSV, read by :func:`truckdyn.analysis.compare.read_measurement`), every
measured channel is drawn solid and the simulation dashed, both on the measured time base
through the same zero-phase Butterworth low-pass (:func:`truckdyn.analysis.compare.compare`,
45 Hz) and suspension displacements normalised alike; the simulated channels that were not
measured go through the same filter. A filter at or above the measurement's Nyquist
frequency is skipped (the samples hold nothing above it); the figure's title says which.
"""

from __future__ import annotations

import fnmatch
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from truckdyn.analysis.filters import DEFAULT_CUTOFF_HZ

#: plotted unit → (the channel's SI unit, factor, label suffix)
DISPLAY = {
    "deg": ("rad", 180.0 / math.pi, "_deg"),
    "deg/s": ("rad/s", 180.0 / math.pi, "_deg_s"),
    "mm": ("m", 1e3, "_mm"),
    "km/h": ("m/s", 3.6, "_kmh"),
    "rpm": ("rad/s", 30.0 / math.pi, "_rpm"),
    "kN": ("N", 1e-3, "_kn"),
    "m/s²": ("m/s^2", 1.0, ""),
    "m": ("m", 1.0, ""),
    "1": ("1", 1.0, ""),
}

#: channels normalised (both alike) when a measurement is overlaid, as the reference
#: validation did (docs/validation.md)
NORMALISE = ("*.suspension",)


@dataclass(frozen=True)
class Panel:
    """One axes: channel patterns (``{t}`` the first unit, ``{s}`` the second, ``{a1}``/``{an}``
    its first/last axle; ``a+b`` sums channels) plotted in ``unit`` (a :data:`DISPLAY` key)."""

    title: str
    channels: tuple[str, ...]
    unit: str


@dataclass(frozen=True)
class FigureSpec:
    """A figure file: stacked panels against time, or ``grid`` (rows, columns)."""

    file: str
    title: str
    panels: tuple[Panel, ...]
    grid: tuple[int, int] | None = None


def _corners(part: str, title: str, file: str) -> FigureSpec:
    names = [
        (f"{part}.front_left", "front left"),
        (f"{part}.front_right", "front right"),
        (f"{part}.rear_left", "rear left"),
        (f"{part}.rear_right", "rear right"),
    ]
    return FigureSpec(
        file, title, tuple(Panel(t, (f"{n}.suspension",), "mm") for n, t in names), grid=(2, 2)
    )


SUSPENSION = FigureSpec(
    "suspension.png",
    "suspension compression, first unit",
    (
        Panel("front axle, left", ("{t}.{a1}.left.suspension",), "mm"),
        Panel("front axle, right", ("{t}.{a1}.right.suspension",), "mm"),
        Panel("rear axle, left", ("{t}.{an}.left.suspension",), "mm"),
        Panel("rear axle, right", ("{t}.{an}.right.suspension",), "mm"),
    ),
    grid=(2, 2),
)
CABIN_SUSPENSION = _corners("{t}.cabin", "cabin suspension compression", "cabin_suspension.png")
SPEED = Panel("speed", ("{t}.chassis.cg.vx",), "km/h")
AX = Panel("longitudinal acceleration", ("{t}.chassis.cg.ax", "{t}.cabin.front_centre.ax"), "m/s²")
AZ = Panel(
    "vertical acceleration below and above the cabin suspension",
    ("{t}.chassis.cg.az", "{t}.cabin.front_centre.az"),
    "m/s²",
)
AY = Panel(
    "lateral acceleration",
    ("{t}.chassis.cg.ay", "{t}.cabin.front_centre.ay", "{s}.chassis.cg.ay"),
    "m/s²",
)
YAW_RATE = Panel("yaw rate", ("{t}.chassis.cg.yaw_rate", "{s}.chassis.cg.yaw_rate"), "deg/s")
ROLL_RATE = Panel(
    "roll rate",
    ("{t}.chassis.cg.roll_rate", "{t}.cabin.roll_rate", "{s}.chassis.cg.roll_rate"),
    "deg/s",
)

#: the figure set of each kind of manoeuvre (the ones every run gets are added to it)
FIGURES: dict[str, tuple[FigureSpec, ...]] = {
    "acceleration": (
        FigureSpec(
            "drive.png",
            "drive line",
            (
                SPEED,
                Panel("engine speed", ("{t}.engine.speed",), "rpm"),
                Panel("gear and clutch (1 = engaged)", ("{t}.gearbox.gear", "driver.clutch"), "1"),
            ),
        ),
        FigureSpec(
            "longitudinal.png",
            "longitudinal response",
            (
                AX,
                Panel("cabin pitch rate", ("{t}.cabin.pitch_rate",), "deg/s"),
                Panel(
                    "roll rate (drive torque twisting the chassis)",
                    ("{t}.chassis.cg.roll_rate", "{t}.cabin.roll_rate"),
                    "deg/s",
                ),
            ),
        ),
        SUSPENSION,
        CABIN_SUSPENSION,
    ),
    "obstacle": (
        SUSPENSION,
        FigureSpec(
            "vertical.png",
            "vertical response",
            (
                AZ,
                Panel("chassis roll", ("{t}.chassis.cg.roll", "{s}.chassis.cg.roll"), "deg"),
                Panel("chassis pitch", ("{t}.chassis.cg.pitch", "{s}.chassis.cg.pitch"), "deg"),
                Panel(
                    "cabin rates",
                    ("{t}.cabin.roll_rate", "{t}.cabin.pitch_rate", "{t}.cabin.yaw_rate"),
                    "deg/s",
                ),
            ),
        ),
        CABIN_SUSPENSION,
    ),
    "lane_change": (
        FigureSpec(
            "lateral.png",
            "lateral response",
            (
                Panel("steering-wheel angle", ("driver.steering_wheel_angle",), "deg"),
                AY,
                YAW_RATE,
                ROLL_RATE,
            ),
        ),
        SUSPENSION,
    ),
    "braking": (
        FigureSpec(
            "braking.png",
            "braking",
            (
                SPEED,
                AX,
                Panel("chassis pitch", ("{t}.chassis.cg.pitch", "{s}.chassis.cg.pitch"), "deg"),
                Panel("cabin pitch rate", ("{t}.cabin.pitch_rate",), "deg/s"),
                AZ,
            ),
        ),
        FigureSpec("axle_loads.png", "axle loads (left + right tyre fz)", ()),
        SUSPENSION,
        CABIN_SUSPENSION,
    ),
    "generic": (
        FigureSpec("lateral.png", "lateral response", (AY, YAW_RATE, ROLL_RATE)),
        FigureSpec(
            "longitudinal.png",
            "longitudinal and vertical response",
            (
                SPEED,
                AX,
                Panel("vertical acceleration", AZ.channels, "m/s²"),
            ),
        ),
        SUSPENSION,
    ),
}

#: (name fragments, kind): the first whose fragments all occur in the manoeuvre's name
KINDS = (
    (("acceleration",), "acceleration"),
    (("obstacle",), "obstacle"),
    (("double", "lane_change"), "lane_change"),
    (("iso3888",), "lane_change"),
    (("braking",), "braking"),
)


def manoeuvre_kind(name: str | None) -> str:
    """The figure set (a :data:`FIGURES` key) for a manoeuvre name; ``generic`` if none fits."""
    key = (name or "").lower().replace("-", "_").replace(" ", "_")
    return next((kind for parts, kind in KINDS if all(p in key for p in parts)), "generic")


def manoeuvre_name(result) -> str | None:
    """The name of the manoeuvre a result ran (its metadata's ``names``), None if unknown."""
    return result.info.names.get("manoeuvre")


# -- what to draw ------------------------------------------------------------------------------
def _roles(result) -> dict[str, str]:
    names = result.channels
    units = list(dict.fromkeys(n.split(".")[0] for n in names if ".chassis.cg." in n))
    t = units[0] if units else "tractor"
    axles = list(
        dict.fromkeys(
            n.split(".")[1]
            for n in names
            if n.startswith(f"{t}.") and n.endswith(".left.suspension")
        )
    )
    return {
        "t": t,
        "s": units[1] if len(units) > 1 else "",
        "a1": axles[0] if axles else "",
        "an": axles[-1] if axles else "",
    }


def _resolve(pattern: str, roles: Mapping[str, str], result) -> tuple[str, ...]:
    """The channels a pattern names in this result (empty if any is missing)."""
    parts = tuple(p.format(**roles) for p in pattern.split("+"))
    return parts if all(p in result for p in parts) else ()


def _always(result) -> tuple[FigureSpec, ...]:
    names = result.channels
    arts = tuple(n for n in names if n.endswith(".articulation"))
    beams = [n.split(".")[0] for n in names if n.endswith(".frame.twist")]
    out = []
    if arts:
        out.append(
            FigureSpec(
                "articulation.png",
                "articulation (yaw about the coupling)",
                (Panel("articulation angle", arts, "deg"),),
            )
        )
    if beams:
        out.append(
            FigureSpec(
                "chassis_deformation.png",
                "beam chassis deformation",
                (
                    Panel("twist, front − rear", tuple(f"{u}.frame.twist" for u in beams), "deg"),
                    Panel(
                        "largest vertical deflection",
                        tuple(f"{u}.frame.deflection" for u in beams),
                        "mm",
                    ),
                ),
            )
        )
    return tuple(out)


def _axle_loads(result) -> tuple[Panel, ...]:
    units = list(dict.fromkeys(n.split(".")[0] for n in result.channels if n.endswith(".left.fz")))
    panels = []
    for u in units:
        axles = [
            n.split(".")[1]
            for n in result.channels
            if n.startswith(f"{u}.") and n.endswith(".left.fz")
        ]
        panels.append(Panel(u, tuple(f"{u}.{a}.left.fz+{u}.{a}.right.fz" for a in axles), "kN"))
    return tuple(panels)


def figure_set(result, manoeuvre: str | None = None) -> tuple[str, tuple[FigureSpec, ...]]:
    """(kind, figures) for a result: the set of ``manoeuvre``'s kind (by default the shipped
    manoeuvre the result's metadata names), then those every run gets."""
    kind = manoeuvre_kind(manoeuvre if manoeuvre is not None else manoeuvre_name(result))
    figs = [
        FigureSpec(f.file, f.title, _axle_loads(result)) if f.file == "axle_loads.png" else f
        for f in FIGURES[kind]
    ]
    return kind, (*figs, *_always(result))


# -- measurement -------------------------------------------------------------------------------
@dataclass(frozen=True)
class _Signals:
    """What the figures draw: simulated (and measured) channels on a time base, SI units."""

    time: np.ndarray
    simulated: Mapping[str, np.ndarray]
    measured: Mapping[str, np.ndarray]
    normalised: tuple[str, ...]
    note: str


def _signals(result, measured, wanted: Sequence[str], cutoff_hz: float | None) -> _Signals:
    """Without a measurement the result as it is; with one, the measured channels and the
    simulation through :func:`~truckdyn.analysis.compare.compare` (same filter, normalised
    alike), the unmeasured ones through the same filter on the result's time base."""
    if measured is None:
        return _Signals(result.time, {n: result[n] for n in wanted}, {}, (), "")
    from truckdyn.analysis.compare import (
        ComparisonError,
        Measurement,
        compare,
        read_measurement,
    )
    from truckdyn.analysis.filters import lowpass_result, sampling_rate
    from truckdyn.io.result import close_matches

    m = measured if isinstance(measured, Measurement) else read_measurement(measured)
    unknown = [n for n in m.signals if n not in result]
    if unknown:
        raise ComparisonError(
            f"{m.path}: column(s) not among the result's channels: "
            + "; ".join(
                f"{n} (close: {', '.join(close_matches(n, result.channels, 3)) or 'none'})"
                for n in unknown
            )
        )
    both = [n for n in wanted if n in m.signals]
    cut = cutoff_hz
    if cut is not None and cut >= 0.5 * sampling_rate(m.time):
        cut = None
    note = (
        f"zero-phase Butterworth low-pass {cut:g} Hz"
        if cut is not None
        else (
            "unfiltered"
            if cutoff_hz is None
            else f"unfiltered: {sampling_rate(m.time):g} Hz sampling holds nothing above "
            f"{0.5 * sampling_rate(m.time):g} Hz, the {cutoff_hz:g} Hz filter is moot"
        )
    )
    if not both:
        return _Signals(
            result.time,
            {n: result[n] for n in wanted},
            {},
            (),
            f"{m.path.name}: none of these channels measured",
        )
    c = compare(result, m, channels=both, cutoff_hz=cut, normalise=NORMALISE)
    rest = [n for n in wanted if n not in c.simulated]
    sim = dict(c.simulated)
    if rest:
        fine = cut is not None and cut < 0.5 * sampling_rate(result.time)
        other = lowpass_result(result, cut, rest) if fine else result
        sim.update({n: np.interp(c.time, result.time, other[n]) for n in rest})
    return _Signals(
        c.time,
        sim,
        dict(c.measured),
        c.normalised,
        f"{m.path.name} solid, simulation dashed, {note}",
    )


# -- drawing -----------------------------------------------------------------------------------
def _sum_label(parts: Sequence[str]) -> str:
    """``a.b.left.fz`` + ``a.b.right.fz`` → ``a.b.left+right.fz`` (the segments that differ
    joined by +), else the names joined by +."""
    split = [p.split(".") for p in parts]
    if len(parts) > 1 and len({len(s) for s in split}) == 1:
        differ = [k for k in range(len(split[0])) if len({s[k] for s in split}) > 1]
        if len(differ) == 1:
            k = differ[0]
            return ".".join([*split[0][:k], "+".join(s[k] for s in split), *split[0][k + 1 :]])
    return "+".join(parts)


def _draw_panel(ax, panel: Panel, roles, result, sig: _Signals) -> int:
    """Draw a panel's traces; returns how many channels it drew."""
    si, factor, suffix = DISPLAY[panel.unit]
    drawn = 0
    for k, pattern in enumerate(panel.channels):
        parts = _resolve(pattern, roles, result)
        if not parts:
            continue
        name, text = "+".join(parts), _sum_label(parts)
        normalised = all(p in sig.normalised for p in parts)
        scale, tag = (1.0, "_norm") if normalised else (factor, suffix)
        for p in parts:
            if not normalised and result.unit(p) != si:
                raise ValueError(
                    f"figure panel {panel.title!r}: channel {p} is in "
                    f"[{result.unit(p)}], expected [{si}]"
                )
        colour = f"C{k % 10}"
        over = all(p in sig.measured for p in parts)
        if over:
            y = scale * sum(sig.measured[p] for p in parts)
            (line,) = ax.plot(
                sig.time, y, color=colour, lw=1.2, ls="-", label=f"{text}{tag} (measured)"
            )
            line.set_gid(f"{name}:measured")
        y = scale * sum(sig.simulated[p] for p in parts)
        (line,) = ax.plot(
            sig.time,
            y,
            color=colour,
            lw=1.3,
            ls="--" if sig.measured else "-",
            label=f"{text}{tag}",
        )
        line.set_gid(name)
        drawn += 1
    if drawn:
        norm = all(
            p in sig.normalised for pat in panel.channels for p in _resolve(pat, roles, result)
        )
        ax.set_title(panel.title, loc="left", fontsize=9)
        ax.set_ylabel("normalised [1]" if norm else f"[{panel.unit}]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="best", frameon=False)
    return drawn


def _draw(fig_spec: FigureSpec, roles, result, sig: _Signals, manoeuvre: str):
    import matplotlib.pyplot as plt

    panels = [p for p in fig_spec.panels if any(_resolve(c, roles, result) for c in p.channels)]
    if not panels:
        return None
    if fig_spec.grid is not None:
        shape, size = fig_spec.grid, (10.0, 6.5)
    else:
        shape, size = (len(panels), 1), (9.0, 1.4 + 2.0 * len(panels))
    fig, axes = plt.subplots(
        *shape, sharex=True, squeeze=False, figsize=size, constrained_layout=True
    )
    for ax, panel in zip(axes.flat, panels, strict=False):
        _draw_panel(ax, panel, roles, result, sig)
    for ax in list(axes.flat)[len(panels) :]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
        ax.set_xlim(sig.time[0], sig.time[-1])
    head = f"{manoeuvre}: " if manoeuvre else ""
    fig.suptitle(f"{head}{fig_spec.title}" + (f"\n{sig.note}" if sig.note else ""), fontsize=10)
    return fig


def _trajectory(result, roles, sig: _Signals, manoeuvre: str):
    import matplotlib.pyplot as plt

    units = list(
        dict.fromkeys(n.split(".")[0] for n in result.channels if n.endswith(".chassis.cg.x"))
    )
    fig, ax = plt.subplots(figsize=(9.0, 4.0), constrained_layout=True)
    for k, u in enumerate(units):
        x, y = f"{u}.chassis.cg.x", f"{u}.chassis.cg.y"
        if x in sig.measured and y in sig.measured:
            (line,) = ax.plot(
                sig.measured[x],
                sig.measured[y],
                color=f"C{k}",
                lw=1.2,
                label=f"{u}.chassis.cg (measured)",
            )
            line.set_gid(f"{u}.chassis.cg:measured")
        (line,) = ax.plot(
            sig.simulated[x],
            sig.simulated[y],
            color=f"C{k}",
            lw=1.3,
            ls="--" if sig.measured else "-",
            label=f"{u}.chassis.cg",
        )
        line.set_gid(f"{u}.chassis.cg")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("paths of the units' CGs (world axes)", loc="left", fontsize=9)
    ax.legend(fontsize=8, frameon=False)
    ax.grid(True, alpha=0.3)
    head = f"{manoeuvre}: " if manoeuvre else ""
    fig.suptitle(f"{head}trajectory" + (f"\n{sig.note}" if sig.note else ""), fontsize=10)
    return fig


def build_figures(
    result,
    measured=None,
    *,
    manoeuvre: str | None = None,
    cutoff_hz: float | None = DEFAULT_CUTOFF_HZ,
) -> dict:
    """The figures of a run (file name → Matplotlib figure; see the module docstring).

    ``measured``: a measurement CSV path or a :class:`~truckdyn.analysis.compare.Measurement`
    to overlay; ``manoeuvre``: its name picks the set (default: from the result's metadata);
    ``cutoff_hz`` (Hz): the overlay's zero-phase low-pass, None for none.
    """
    if manoeuvre is not None and not isinstance(manoeuvre, str):
        manoeuvre = manoeuvre.name
    name = manoeuvre if manoeuvre is not None else manoeuvre_name(result)
    _, specs = figure_set(result, name or "")
    roles = _roles(result)
    wanted = [
        p
        for spec in specs
        for panel in spec.panels
        for c in panel.channels
        for p in _resolve(c, roles, result)
    ]
    wanted += [n for n in result.channels if fnmatch.fnmatchcase(n, "*.chassis.cg.[xy]")]
    sig = _signals(result, measured, list(dict.fromkeys(wanted)), cutoff_hz)
    out = {}
    for spec in specs:
        fig = _draw(spec, roles, result, sig, name or "")
        if fig is not None:
            out[spec.file] = fig
    out["trajectory.png"] = _trajectory(result, roles, sig, name or "")
    return out


def figures(
    result,
    out: str | Path,
    measured=None,
    *,
    manoeuvre: str | None = None,
    cutoff_hz: float | None = DEFAULT_CUTOFF_HZ,
) -> list[Path]:
    """Write the figures of a run into the folder ``out`` (PNG, each atomically); returns
    their paths. Arguments as for :func:`build_figures`."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from truckdyn.io.result import save_figure

    paths = []
    for file, fig in build_figures(
        result, measured, manoeuvre=manoeuvre, cutoff_hz=cutoff_hz
    ).items():
        try:
            paths.append(save_figure(fig, Path(out) / file))
        finally:
            plt.close(fig)
    return paths
