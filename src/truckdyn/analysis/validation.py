"""The validation report (``truckdyn validate``): closed-form checks with their errors, and the
reference validation's cases with what its sources state beside what truckdyn gives.

Nothing here is tuned: a case whose result disagrees with a stated behaviour is reported as
disagreeing. SI units inside; the page shows degrees and g where engineers read them.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np

from truckdyn.analysis.offtracking import circle_radius, offtracking_radius
from truckdyn.analysis.single_track import SingleTrack, measured, steady_turns
from truckdyn.assemble.statics import mass_properties
from truckdyn.constants import G
from truckdyn.describe.manoeuvre import Manoeuvre
from truckdyn.describe.vehicle import load_vehicle, with_chassis
from truckdyn.io.files import write_atomic
from truckdyn.io.result import Result, save_figure
from truckdyn.multibody.modes import linearise
from truckdyn.run.simulation import prepare, simulate
from truckdyn.steady.compare import compare_chassis
from truckdyn.steady.rollover import rollover_threshold

REFERENCE = "tractor_semitrailer_4x2"
CHASSIS_KINDS = ("rigid", "lumped", "beam")


@dataclass(frozen=True)
class Check:
    """A closed form: ``expected`` from the formula, ``obtained`` from truckdyn; passes when
    the relative error is within ``tolerance`` (set by the physics, given in ``why``)."""

    name: str
    formula: str
    expected: float
    obtained: float
    tolerance: float
    why: str

    @property
    def error(self) -> float:
        return self.obtained / self.expected - 1.0

    @property
    def passed(self) -> bool:
        return abs(self.error) <= self.tolerance


@dataclass(frozen=True)
class Statement:
    """A quantity or behaviour a source states, what truckdyn gives, and whether they agree
    (None: reported only, the source gives no figure to hold it to)."""

    quantity: str
    stated: str
    truckdyn: str
    agrees: bool | None = None


@dataclass
class Case:
    title: str
    source: str
    statements: list[Statement] = field(default_factory=list)
    figure: Path | None = None


# ------------------------------------------------------------------------- closed forms


def _validation_file(name: str) -> Path:
    return Path(str(resources.files("truckdyn") / "data" / "validation" / name))


def rigid_srt_checks() -> list[Check]:
    """A vehicle with rigid suspension and tyres rolls over at a_y/g = T/(2h), and the
    tilt-table angle is atan(T/(2h))."""
    c = load_vehicle(_validation_file("rigid_truck.yaml"))
    unit = c.units[0]
    track = unit.axles[0].track
    h = float(mass_properties(unit).cg[2])
    r = rollover_threshold(c)
    why = (
        "springs 1e10 N/m, anti-roll 1e12 N m/rad, tyres 1e11 N/m: their deflection moves "
        "the CG by < 1e-4 of h; the threshold is resolved to 2e-4 g"
    )
    return [
        Check(
            "static rollover threshold of a rigid vehicle",
            "a_y/g = T/(2h)",
            track / (2 * h),
            r.srt_g,
            5e-3,
            why,
        ),
        Check(
            "tilt-table angle of a rigid vehicle",
            "tan θ = T/(2h)",
            track / (2 * h),
            math.tan(math.radians(r.tilt_table_deg)),
            5e-3,
            why,
        ),
    ]


def slow_circle(radius: float = 25.0, speed: float = 1.5, duration: float = 70.0) -> Manoeuvre:
    """A closed-loop steady circle at walking pace (the front axle on ``radius``, m)."""
    return Manoeuvre.model_validate(
        {
            "schema_version": 1,
            "name": "slow_circle",
            "duration": duration,
            "initial_speed": speed,
            "driver": {
                "steering": {
                    "kind": "path_follower",
                    "path": {
                        "kind": "circle",
                        "radius": radius,
                        "direction": "left",
                        "entry_length": 5.0,
                        "laps": 1.0,
                    },
                },
                "pedals": {"kind": "speed_controller", "speed": [[0.0, speed]]},
            },
            "output_rate_hz": 20.0,
        }
    )


def circle_checks(chassis: str = "rigid") -> list[Check]:
    """The reference 4x2 on a slow 25 m circle: yaw rate v/R and the accelerometer's
    a_y = v²/R cos φ + g sin φ at the tractor's CG (R fitted to its own path), and the
    tridem's offtracking against the equivalent-wheelbase closed form."""
    vm = prepare(REFERENCE, chassis)
    r = simulate(vm, slow_circle())
    late = r["time"] > 50.0
    radius = circle_radius(r["tractor.chassis.cg.x"][late], r["tractor.chassis.cg.y"][late])
    v = float(np.hypot(r["tractor.chassis.cg.vx"][late], r["tractor.chassis.cg.vy"][late]).mean())
    roll = float(r["tractor.chassis.cg.roll"][late].mean())
    r1 = circle_radius(r["tractor.steer.x"][late], r["tractor.steer.y"][late])
    r2 = circle_radius(r["trailer.axle2.x"][late], r["trailer.axle2.y"][late])
    closed = offtracking_radius(vm, r1, v)
    steady = "steady state after 50 s; its residual drift and the 20 Hz sampling: < 0.1 %"
    return [
        Check(
            f"steady circle, yaw rate ({chassis})",
            "ψ̇ = v/R",
            v / radius,
            float(r["tractor.chassis.cg.yaw_rate"][late].mean()),
            0.01,
            steady,
        ),
        Check(
            f"steady circle, lateral acceleration ({chassis})",
            "a_y = v²/R cos φ + g sin φ",
            v**2 / radius * math.cos(roll) + G * math.sin(roll),
            float(r["tractor.chassis.cg.ay"][late].mean()),
            0.01,
            steady,
        ),
        Check(
            f"low-speed offtracking, 25 m circle ({chassis})",
            "R1 − R2, equivalent wheelbases (Fancher & Winkler)",
            r1 - closed,
            r1 - r2,
            0.01,
            "the closed form's tyre forces are the .tir curves at the static loads; the "
            "loads' shift in the turn changes them by < 1 %",
        ),
    ]


def single_track_checks() -> list[Check]:
    """The reference 4x2 (rigid chassis) turning left and right at 20 m/s on a 2° steering
    wheel (R ≈ 2 500 m, 0.016 g), halved: steer angle and articulation against the linear
    single-track model with its first-order tyre and load terms."""
    vm = prepare(REFERENCE, "rigid")
    ratio = vm.combination.units[0].axles[0].steering.ratio
    v, rho, delta, gamma = measured(steady_turns(vm), ratio)
    d_model, g_model = SingleTrack(vm).solve(v, rho)
    why = (
        "the model's left-out second-order terms (load transfer on C, the curves' "
        "non-linearity) are about 0.1 % at 0.016 g"
    )
    return [
        Check(
            "linear single-track, steer angle (rigid)",
            "δ of the linear model",
            d_model,
            delta,
            0.01,
            why,
        ),
        Check(
            "linear single-track, articulation (rigid)",
            "Γ of the linear model",
            g_model,
            gamma,
            0.01,
            why,
        ),
    ]


def closed_form_checks() -> list[Check]:
    return rigid_srt_checks() + circle_checks() + single_track_checks()


# ------------------------------------------------------------------- the seed's cases

#: per validation manoeuvre: the signals the reference measured (name, label, unit, scale)
SIGNALS = {
    "acceleration_first_gear": [
        ("tractor.chassis.cg.ax", "a_x, chassis CG", "m/s²", 1.0),
        ("tractor.cabin.front_centre.ax", "a_x, cab front", "m/s²", 1.0),
        ("tractor.cabin.pitch_rate", "cab pitch rate", "°/s", 180 / math.pi),
        ("tractor.cabin.roll_rate", "cab roll rate", "°/s", 180 / math.pi),
        ("tractor.chassis.cg.roll_rate", "frame roll rate", "°/s", 180 / math.pi),
    ],
    "obstacle_right": [
        ("tractor.chassis.cg.az", "a_z, chassis CG (below the cab)", "m/s²", 1.0),
        ("tractor.cabin.front_centre.az", "a_z, cab front (above)", "m/s²", 1.0),
        ("tractor.cabin.pitch_rate", "cab pitch rate", "°/s", 180 / math.pi),
        ("tractor.cabin.roll_rate", "cab roll rate", "°/s", 180 / math.pi),
        ("tractor.cabin.yaw_rate", "cab yaw rate", "°/s", 180 / math.pi),
    ],
    "double_lane_change_60kmh": [
        ("tractor.chassis.cg.ay", "a_y, chassis CG", "m/s²", 1.0),
        ("tractor.cabin.front_centre.ay", "a_y, cab front", "m/s²", 1.0),
        ("tractor.cabin.roll_rate", "cab roll rate", "°/s", 180 / math.pi),
        ("tractor.chassis.cg.yaw_rate", "frame yaw rate", "°/s", 180 / math.pi),
        ("tractor.cabin.yaw_rate", "cab yaw rate", "°/s", 180 / math.pi),
    ],
    "emergency_braking_60kmh": [
        ("tractor.chassis.cg.ax", "a_x, chassis CG", "m/s²", 1.0),
        ("tractor.cabin.front_centre.ax", "a_x, cab front", "m/s²", 1.0),
        ("tractor.chassis.cg.az", "a_z, chassis CG (below the cab)", "m/s²", 1.0),
        ("tractor.cabin.front_centre.az", "a_z, cab front (above)", "m/s²", 1.0),
        ("tractor.cabin.pitch_rate", "cab pitch rate", "°/s", 180 / math.pi),
    ],
}

TITLES = {
    "acceleration_first_gear": "Acceleration from standstill in first gear to about 9 km/h",
    "obstacle_right": "Trapezium obstacle under the right wheels",
    "double_lane_change_60kmh": "Double lane change at about 60 km/h",
    "emergency_braking_60kmh": "Emergency braking from 60 km/h to standstill",
}

SOURCE_6 = (
    "the reference validation of an air-sprung 4x2 tractor with a 3-axle semi-trailer "
    "(measured signals listed; the published comparison gives no figures here)"
)


def _peak(x: np.ndarray) -> float:
    """The signed value of largest magnitude."""
    return float(x[np.argmax(np.abs(x))]) if x.size else math.nan


def _gravity_free_peak(r: Result, name: str) -> float:
    """Peak of an accelerometer channel less its value at the start (gravity's share)."""
    x = r[name]
    return _peak(x - x[0])


def manoeuvre_case(name: str, kinds: tuple[str, ...], figures: Path | None) -> Case:
    """One validation manoeuvre on the reference 4x2 with each chassis kind: the peaks of
    the signals the reference measured, and the behaviours its sources state."""
    runs = {k: simulate(prepare(REFERENCE, k), name) for k in kinds}
    case = Case(TITLES[name], SOURCE_6)
    for channel, label, unit, scale in SIGNALS[name]:
        az = channel.endswith(".az")
        peaks = [
            scale * (_gravity_free_peak(r, channel) if az else _peak(r[channel]))
            for r in runs.values()
        ]
        text = ", ".join(f"{k} {p:+.2f}" for k, p in zip(kinds, peaks, strict=True))
        case.statements.append(
            Statement(
                f"peak {label} [{unit}]" + (" (less g)" if az else ""), "measured (no figure)", text
            )
        )
    for k, r in runs.items():
        case.statements.append(Statement(f"how the run ended ({k})", "—", r.info.message))
    case.statements += STATED.get(name, lambda runs: [])(runs)
    if figures is not None:
        case.figure = _figure(name, runs, figures)
    return case


def _cab_follows_frame(runs: dict[str, Result]) -> list[Statement]:
    out = []
    for k, r in runs.items():
        frame, cab = r["tractor.chassis.cg.yaw_rate"], r["tractor.cabin.yaw_rate"]
        ratio = np.abs(cab).max() / np.abs(frame).max()
        out.append(
            Statement(
                f"cab yaw rate peak ÷ frame's ({k})",
                "a fraction of a degree of cab yaw relative to the frame: ≈ 1 "
                "(cabs sit on pivots stiff in yaw)",
                f"{ratio:.2f}",
                abs(ratio - 1.0) < 0.05,
            )
        )
    return out


def _stops_in_4_to_5_s(runs: dict[str, Result]) -> list[Statement]:
    out = []
    for k, r in runs.items():
        v = np.hypot(r["tractor.chassis.cg.vx"], r["tractor.chassis.cg.vy"])
        braking = r["time"][np.argmax(r["tractor.chassis.cg.ax"] < -1.0)]
        stopped = r["time"][np.argmax(v < 0.1)] if np.any(v < 0.1) else math.nan
        out.append(
            Statement(
                f"time from 60 km/h to rest ({k})",
                "about 4–5 s (the test's constant pedal)",
                f"{stopped - braking:.2f} s",
                4.0 <= stopped - braking <= 5.0,
            )
        )
    return out


def _drive_torque_rolls(runs: dict[str, Result]) -> list[Statement]:
    """The drive torque's reaction twists a deformable frame, which rolls the cab beyond what
    the suspension's compliance alone (the rigid chassis) gives."""
    if "rigid" not in runs:
        return []
    rigid = np.degrees(np.abs(runs["rigid"]["tractor.cabin.roll_rate"]).max())
    out = []
    for k, r in runs.items():
        if k == "rigid":
            continue
        cab = np.degrees(np.abs(r["tractor.cabin.roll_rate"]).max())
        out.append(
            Statement(
                f"cab roll rate from the drive torque ({k} against rigid)",
                "a roll velocity caused by the drive torque twisting the chassis",
                f"{cab:.2f} °/s against {rigid:.2f} °/s",
                cab > rigid,
            )
        )
    return out


STATED: dict[str, Callable[[dict[str, Result]], list[Statement]]] = {
    "double_lane_change_60kmh": _cab_follows_frame,
    "emergency_braking_60kmh": _stops_in_4_to_5_s,
    "acceleration_first_gear": _drive_torque_rolls,
}


def _figure(name: str, runs: dict[str, Result], folder: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    signals = SIGNALS[name]
    fig, axes = plt.subplots(len(signals), 1, figsize=(7.0, 1.7 * len(signals)), sharex=True)
    for ax, (channel, label, unit, scale) in zip(axes, signals, strict=True):
        for k, r in runs.items():
            ax.plot(r["time"], scale * r[channel], lw=0.9, label=k)
        ax.set_ylabel(f"{label}\n[{unit}]", fontsize=7)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, ncol=len(runs))
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(f"{name}: reference 4x2, each chassis kind", fontsize=9)
    fig.tight_layout()
    path = save_figure(fig, folder / f"{name}.png")
    plt.close(fig)
    return path


def flatbed_case() -> Case:
    """The steady-state study's flatbed at 0.2 g: which end of the trailer rolls further, how
    wrong a rigid chassis is at each suspension, and the static rollover threshold."""
    c = load_vehicle("flatbed")
    d = compare_chassis(c, "trailer", 0.2 * G)
    beam = d["models"]["beam"]
    front, rear = beam["sensor_roll_deg"]  # 10 m and 2.5 m from the rear end
    twist = beam["twist_deg"]
    worst = max(abs(e["roll_error_deg"]) for e in d["errors"]["rigid"])
    srt = rollover_threshold(c, tilt_table=False).srt_g
    case = Case(
        "Flatbed semi-trailer: steady 0.2 g turn and rollover threshold",
        "the steady-state turning study of a flatbed with a very high payload (roll "
        "sensors 10 m and 2.5 m from the rear)",
    )
    case.statements += [
        Statement(
            "roll at the front sensor vs the rear sensor (beam)",
            "the front rolled further than the rear",
            f"{front:.3f}° vs {rear:.3f}°",
            abs(front) > abs(rear),
        ),
        Statement(
            "rigid chassis' largest roll error at a suspension",
            "about half the chassis twist",
            f"{worst:.3f}° against half the twist {abs(twist) / 2:.3f}°",
            0.25 * abs(twist) <= worst <= 0.75 * abs(twist),
        ),
        Statement(
            "static rollover threshold (beam)", "0.31 g", f"{srt:.3f} g", abs(srt - 0.31) <= 0.005
        ),
    ]
    return case


def straight_case(kinds: tuple[str, ...]) -> Case:
    """The reference 4x2 coasting straight from 80 km/h in neutral, no steering, 500 m: a
    symmetric vehicle (its right tyres the mirror images of its left) runs straight."""
    man = Manoeuvre.model_validate(
        {
            "schema_version": 1,
            "name": "coast_straight",
            "duration": 40.0,
            "initial_speed": 80 / 3.6,
            "stop": {"x_above": 500.0},
            "driver": {"pedals": {"kind": "tables"}, "gear": [[0.0, 0.0]]},
            "output_rate_hz": 20.0,
        }
    )
    case = Case(
        "Standing and coasting straight from 80 km/h, no steering, 500 m",
        "a parked vehicle stands; a symmetric vehicle runs straight: articulation below "
        "0.01°, every axle within 0.05 m of its line",
    )
    for k in kinds:
        vm = prepare(REFERENCE, k)
        eq = vm.equilibrium()
        lam = np.linalg.eigvals(linearise(vm.tree, eq.q, None, system=vm.system(eq.work)))
        diverging = lam.real[lam.real > 1e-6]
        case.statements.append(
            Statement(
                f"the parked vehicle's fastest divergence, linearised at rest ({k})",
                "none (a parked vehicle stands)",
                f"{diverging.max():.3f} 1/s" if diverging.size else "none",
                not diverging.size,
            )
        )
        r = simulate(vm, man)
        art = np.degrees(np.abs(r["trailer.articulation"]).max())
        drift = max(
            np.abs(r[f"{a}.y"] - r[f"{a}.y"][0]).max() for a in ("tractor.steer", "trailer.axle3")
        )
        case.statements.append(
            Statement(
                f"peak articulation, largest lateral drift ({k})",
                "< 0.01°, < 0.05 m",
                f"{art:.4f}°, {drift:.3f} m",
                art < 0.01 and drift < 0.05,
            )
        )
    return case


def rollover_case(kinds: tuple[str, ...]) -> Case:
    """The shipped ramp steer to rollover on the reference 4x2 with each chassis kind: which
    axle lifts first and at what trailer a_y, beside the steady model's lift-off order."""
    case = Case(
        "Ramp steer to rollover: which unit goes first",
        "real tractor semi-trailers: the trailer rolls over first and takes the tractor "
        "with it; the static rollover threshold of the steady model",
    )
    reference = load_vehicle(REFERENCE)
    for k in kinds:
        c = with_chassis(reference, {u.name: k for u in reference.units})
        r = simulate(prepare(c), "ramp_steer_rollover", output_rate_hz=20.0)
        ay = (
            (r["trailer.chassis.cg.ay"] - G * np.sin(r["trailer.chassis.cg.roll"]))
            / np.cos(r["trailer.chassis.cg.roll"])
            / G
        )
        lifts = []
        for a in (
            *(f"tractor.{x.name}" for x in c.units[0].axles),
            *(f"trailer.{x.name}" for x in c.units[1].axles),
        ):
            ltr = np.abs(r[f"{a}.ltr"])
            if np.any(ltr >= 0.999):
                i = int(np.argmax(ltr >= 0.999))
                lifts.append((float(r["time"][i]), a, float(ay[i])))
        lifts.sort()
        steady = rollover_threshold(c, tilt_table=False)
        first = min(((v, f"{u}.{a}") for u, a, v in steady.lift_off if v is not None))
        order = ", ".join(f"{a} {g:.3f} g" for _, a, g in lifts[:3])
        t_steer = min((t for t, a, _ in lifts if a.startswith("tractor.steer")), default=math.inf)
        t_trailer = min((t for t, a, _ in lifts if a.startswith("trailer.")), default=math.inf)
        case.statements.append(
            Statement(
                f"axles lifting, in order ({k})",
                "the trailer's before the tractor's steer axle",
                f"ramp: {order}; steady: first {first[1]} at {first[0]:.3f} g, SRT "
                f"{steady.srt_g:.3f} g",
                t_trailer < t_steer,
            )
        )
    return case


# ------------------------------------------------------------------------------ page


def report(
    out: Path,
    *,
    kinds: tuple[str, ...] = CHASSIS_KINDS,
    manoeuvres: tuple[str, ...] = tuple(SIGNALS),
) -> tuple[Path, list[Check]]:
    """Run every check and case and write ``out/validation.md`` with its figures in
    ``out/validation/``; returns the page and the closed-form checks."""
    checks = closed_form_checks()
    cases = [manoeuvre_case(m, kinds, out / "validation") for m in manoeuvres]
    cases.append(straight_case(kinds))
    cases.append(rollover_case(kinds))
    cases.append(flatbed_case())
    page = write_atomic(
        out / "validation.md",
        lambda tmp: tmp.write_text(_page(checks, cases, out), encoding="utf-8"),
    )
    return page, checks


def _mark(agrees: bool | None) -> str:
    return {True: "agrees", False: "**disagrees**", None: "reported"}[agrees]


def _page(checks: list[Check], cases: list[Case], out: Path) -> str:
    lines = [
        "# Validation report",
        "",
        "Written by `truckdyn validate` (`make validate`); do not edit by hand. Closed forms",
        "first, each with its error and tolerance; then the reference validation's cases, with",
        "what their sources state beside what truckdyn gives. Nothing is tuned to agree: where",
        "the model disagrees with a stated behaviour, the table says so.",
        "",
        "## Closed forms",
        "",
        "| check | formula | expected | truckdyn | error | tolerance | | why this tolerance |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for c in checks:
        lines.append(
            f"| {c.name} | {c.formula} | {c.expected:.5g} | {c.obtained:.5g} | "
            f"{100 * c.error:+.3f} % | {100 * c.tolerance:g} % | "
            f"{'pass' if c.passed else '**FAIL**'} | {c.why} |"
        )
    for case in cases:
        lines += [
            "",
            f"## {case.title}",
            "",
            f"Source: {case.source}.",
            "",
            "| quantity | stated | truckdyn | |",
            "|---|---|---|---|",
        ]
        lines += [
            f"| {s.quantity} | {s.stated} | {s.truckdyn} | {_mark(s.agrees)} |"
            for s in case.statements
        ]
        if case.figure is not None:
            lines += ["", f"![{case.title}]({case.figure.relative_to(out).as_posix()})"]
    return "\n".join(lines) + "\n"
