"""The linear single-track (bicycle) model of a tractor semi-trailer in a steady turn, every
first-order effect of the tyres and the loads included, at one operating point (20 m/s, a
steering-wheel angle of 2°): the road-wheel steer angle δ and the articulation Γ a turn of
radius R needs. ``truckdyn validate`` and the tests compare it with the time simulation.

The linear model (derived here; docs/standards.md gives its two-axle-per-unit special case,
δ = L1/R + K a_y/g, Γ = (L2 + c)/R + (W_r/C_r − W_t/C_t) a_y/g): per unit, lateral force
and yaw moment balance in steady turning (yaw rate r, forward speed v, ρ = r/v = 1/R,
a_y = v²ρ on every point), every axle on its own (the tridem's three axles at their own
stations, so its scrub and the lateral kingpin force it causes are in), the fifth wheel a pin
passing a lateral force F and no yaw moment. Unknowns: the tractor's lateral velocity at the
front axle β·v, the steer angle δ, the articulation Γ (tractor yaw − trailer yaw), F. Slip
angles α = −v_y/v at each axle (+δ for the steer axle), v_y(s) = v(β − sρ) on the tractor,
v(β − s_k ρ + Γ − dρ) on the trailer (s from the front axle, d from the kingpin). Axle
forces Fy = C α, C the sum of its tyres' cornering stiffnesses from the shipped .tir files
(``truckdyn.tyres.steady_state``, central difference at α = 0) at the static loads of
``vm.equilibrium()``; masses and CG stations from the same static loads. Left and right
runs are halved to remove what is left of the tyres' ply-steer and conicity (mirrored
left to right, they cancel at zero load transfer only).

First-order effects the bare formula leaves out, their share of δ / Γ at this operating
point (20 m/s, R ≈ 2500 m, 0.016 g), and so included as linear terms:

* aligning moments Mz = −C_m α (C_m from the .tir files): 6.3 % / 0.3 %;
* twin-tyre scrub of the drive axle (both tyres of a pair on one wheel: the outer rolls
  faster, a yaw couple −Σ C_κ s_tw²/2 · ρ) 1.3 % / 0.3 %, and the twin pair's loaded tyre
  rolling on a smaller effective radius (axle roll φ_a: ΔFz = k_z s_tw φ_a), 0.5 % / 0.1 %;
* the mirrored ply-steer/conicity of the tractor's tyres under lateral load transfer (left
  and right offsets no longer cancel): 1.5 % / 1.8 %;
* the rolling-resistance couple left/right under load transfer (M = −T/2 · ΔFx): 1.3 % /
  0.2 % (the trailer's, with its C_rr, of opposite sign: 0.4 % / 0.6 %); at one torque T_w
  both sides (zero free rolling, the open differential driven) Fx = (T_w + My)/r_l, so
  ΔFx = (ΔMy − Fx Δr_l)/r_l, the loaded tyre's shorter lever r_l: 0.1 % / 0.06 %;
* camber from axle roll on the tyres (camber thrust and moment): 0.3 % / 0.4 %;
* longitudinal slip of the rolling tyres (steer and trailer tyres free rolling, Fx·r_l = My;
  drive tyres carrying the others' rolling resistance), which lowers C through the
  combined-slip weighting: 1.2 % / 0.7 % (0.6 % / 0.4 % of it without the trailer's
  rolling resistance); the steer tyres' Fx along the steered wheel: 0.15 % / 0 %;
* the rolling-resistance moments My pitch the tractor: ≈ 200 N from the steer to the drive
  axle at speed (ΔW_r = −ΣMy / L1), so C is taken at those loads: ≈ 0.9 % / 0.1 %;
* the trailer's rolling resistance pulls on the kingpin (P ≈ 1.24 kN) at the fifth-wheel
  height h: it pitches the trailer (ΔW_k d = P h + ΣMy, d kingpin to tridem: ≈ 110 N from
  the tridem to the kingpin) and the tractor (ΔW_r L1 = s_k ΔW_k + P h: ≈ 350 N off the
  steer axle), C taken at those loads: 1.4 % / 0.4 %;
* that pull, along the trailer, reaches the tractor turned by the articulation: a lateral
  force P·Γ at the kingpin: 0.2 % / 0.2 %.

Lateral load transfer per axle (which several terms need) comes from the steady roll model
(``truckdyn.steady``, rigid chassis), linear in a_y. Roll steer is zero by construction (the
axles roll about the chassis' x axis). Left out: second-order terms in a_y (the load
transfer's effect on C, the curve's nonlinearity: ~1 % at 0.045 g, ~0.1 % here), and the
drive-line's torque reaction about x (it moves load across the drive axle the same way in
both turns, so the halving removes it but for second-order terms).
"""

from __future__ import annotations

import numpy as np

from truckdyn.constants import G
from truckdyn.describe.manoeuvre import Manoeuvre
from truckdyn.describe.vehicle import with_chassis
from truckdyn.run.simulation import simulate
from truckdyn.steady.solve import steady_state as steady_turn
from truckdyn.tyres import load_tyre, radii, steady_state, with_rolling_resistance

H = 1e-3  # rad, m/s², the central differences' step
SPEED = 20.0  # m/s
WHEEL_DEG = 2.0  # steering-wheel angle: R ≈ 2500 m, a_y ≈ 0.16 m/s²
STEADY_FROM = 15.0  # s


def steady_turns(vm) -> dict:
    """Left (key 1.0) and right (−1.0) turns at the steering-wheel angle :data:`WHEEL_DEG`,
    the speed controller at :data:`SPEED`."""
    out = {}
    for sign in (1.0, -1.0):
        man = Manoeuvre.model_validate(
            {
                "schema_version": 1,
                "name": "steady_turn",
                "duration": 20.0,
                "initial_speed": SPEED,
                "driver": {
                    "steering": {
                        "kind": "table",
                        "angle_deg": [[0.0, 0.0], [1.0, 0.0], [3.0, sign * WHEEL_DEG]],
                    },
                    "pedals": {"kind": "speed_controller", "speed": [[0.0, SPEED]]},
                },
                "output_rate_hz": 20.0,
            }
        )
        r = simulate(vm, man)
        if r.info.status != "success":
            raise RuntimeError(f"steady turn: {r.info.message}")
        out[sign] = r
    return out


def _tyre(ref):
    """The tyre of a vehicle file's ``tyre:``, with its rolling-resistance override."""
    tyre = load_tyre(ref.path)
    if ref.rolling_resistance is not None:
        tyre = with_rolling_resistance(tyre, ref.rolling_resistance)
    return tyre


def _kappa(tyre, fz, side, fx):
    """The longitudinal slip where the tyre's Fx (at α = 0) is ``fx``."""
    ks = np.linspace(-0.01, 0.01, 4001)
    f = steady_state(tyre, fz, ks, 0.0, 0.0, vx=SPEED, side=side)["fx"]
    rising = np.where(np.diff(f) > 0)[0]  # (a braking-only fit is flat above κ = 0)
    lo, hi = rising[0], rising[-1] + 2
    return float(np.interp(fx, f[lo:hi], ks[lo:hi]))


class SingleTrack:
    """The linear single-track model of the module docstring for a tractor–semitrailer."""

    def __init__(self, vm):
        c = vm.combination
        tractor, trailer = c.units
        fw = c.couplings[0]
        x0 = tractor.axles[0].x
        self.sk = fw.x_towing - x0
        fz = vm.equilibrium().tyre_loads()
        ay = 0.5
        lt = steady_turn(with_chassis(c, {u.name: "rigid" for u in c.units}), ay)
        self.axles = []
        for k, (at, (unit, spec)) in enumerate(
            zip(
                vm.axles,
                [(0, a) for a in tractor.axles] + [(1, a) for a in trailer.axles],
                strict=True,
            )
        ):
            assert at.axle == spec.name
            self.axles.append(
                dict(
                    unit=unit,
                    name=f"{at.unit}.{at.axle}",
                    tyre=_tyre(spec.tyre),
                    n=len(at.left),
                    fz=float(fz[at.left[0]]),
                    track=spec.track,
                    s=spec.x - (x0 if unit == 0 else fw.x_towed),
                    steered=spec.steering is not None,
                    driven=spec.kind == "drive",
                    twin=spec.twin_spacing or 0.0,
                    dfz=(lt.axles[k].fz_right - lt.axles[k].fz_left) / ay,
                )
            )
        # masses and CG stations from the static loads (the kingpin load closes the trailer)
        W = [2 * a["n"] * a["fz"] for a in self.axles]
        self.m2 = vm.units[1].mass
        wk = self.m2 * G - sum(w for w, a in zip(W, self.axles, strict=True) if a["unit"] == 1)
        tw = [(w, a["s"]) for w, a in zip(W, self.axles, strict=True) if a["unit"] == 0]
        self.m1 = (sum(w for w, _ in tw) - wk) / G
        self.s1 = (sum(w * s for w, s in tw) - wk * self.sk) / (self.m1 * G)
        self.d2 = sum(w * a["s"] for w, a in zip(W, self.axles, strict=True) if a["unit"] == 1) / (
            self.m2 * G
        )
        # rolling state: steer tyres free rolling (Fx = My / r_l), the drive tyres carry it
        for a in self.axles:
            p = steady_state(a["tyre"], a["fz"], 0.0, 0.0, 0.0, vx=SPEED)
            a["rl"] = float(radii(a["tyre"], a["fz"])["rl"][0])
            a["fx"] = float(p["my"][0]) / a["rl"]
        drive = -sum(2 * a["n"] * a["fx"] for a in self.axles if not a["driven"])
        n_drive = sum(2 * a["n"] for a in self.axles if a["driven"])
        for a in self.axles:
            if a["driven"]:
                a["fx"] = drive / n_drive
        # the trailer's rolling resistance pulls on the kingpin (P forward on the trailer) at
        # the fifth-wheel height h; with the My couples (free rolling: My = Fx r_l) it pitches
        # the trailer, ΔW_k d = P h + ΣMy (d: kingpin to the tridem, which shares its load
        # equally), and with the kingpin load the tractor, ΔW_r L1 = s_k ΔW_k + P h − ΣMy
        front, rear = self.axles[0], self.axles[1]
        trailer = [a for a in self.axles if a["unit"] == 1]
        self.pull = -sum(2 * a["n"] * a["fx"] for a in trailer)
        my_trailer = sum(2 * a["n"] * a["fx"] * a["rl"] for a in trailer)
        d = sum(a["s"] for a in trailer) / len(trailer)
        dwk = (fw.height * self.pull + my_trailer) / d
        my = sum(
            2
            * a["n"]
            * float(
                steady_state(
                    a["tyre"],
                    a["fz"],
                    _kappa(a["tyre"], a["fz"], "left", a["fx"]),
                    0.0,
                    0.0,
                    vx=SPEED,
                )["my"][0]
            )
            for a in (front, rear)
        )
        shift = (self.sk * dwk + fw.height * self.pull - my) / rear["s"]
        front["fz"] += (dwk - shift) / (2 * front["n"])
        rear["fz"] += shift / (2 * rear["n"])
        for a in trailer:
            a["fz"] -= dwk / (2 * a["n"] * len(trailer))
        for a in self.axles:
            self._tyre_terms(a)

    @staticmethod
    def _tyre_terms(a):
        tyre, n, fz = a["tyre"], a["n"], a["fz"]
        C = Cm = Cg = Cgm = fy_off = mz_off = my_lr = rl_lr = ck = 0.0
        q = a["dfz"] / n / 2.0  # per tyre and side, N per m/s²
        step = 0.05 * fz / abs(q)  # m/s², a finite step for the load-transfer terms
        for side, sign in (("left", -1.0), ("right", 1.0)):
            kap = _kappa(tyre, fz, side, a["fx"])
            p = steady_state(
                tyre, fz, kap, np.array([-H, H, 0, 0]), np.array([0, 0, -H, H]), vx=SPEED, side=side
            )
            C += -(p["fy"][1] - p["fy"][0]) / (2 * H)  # Fy = C α, α = −v_y / v
            Cm += (p["mz"][1] - p["mz"][0]) / (2 * H)  # Mz = −C_m α
            Cg += (p["fy"][3] - p["fy"][2]) / (2 * H)  # per rad of camber (ISO)
            Cgm += (p["mz"][3] - p["mz"][2]) / (2 * H)
            base = steady_state(tyre, fz, kap, 0.0, 0.0, vx=SPEED, side=side)
            moved = steady_state(tyre, fz + sign * q * step, kap, 0.0, 0.0, vx=SPEED, side=side)
            fy_off += (moved["fy"][0] - base["fy"][0]) / step
            mz_off += (moved["mz"][0] - base["mz"][0]) / step
            my_lr += -sign * (moved["my"][0] - base["my"][0]) / step  # My_left − My_right
            rl_lr += -sign * float(radii(tyre, fz + sign * q * step)["rl"][0] - a["rl"]) / step
            pk = steady_state(tyre, fz, kap + np.array([-H, H]), 0.0, 0.0, vx=SPEED, side=side)
            ck += (pk["fx"][1] - pk["fx"][0]) / (2 * H)  # per tyre
        rho = radii(tyre, fz + np.array([-q, q]) * step)["rho"]
        a["gamma"] = (rho[1] - rho[0]) / a["track"] / step  # axle roll, rad per m/s²
        a.update(C=n * C, Cm=n * Cm, Cg=n * Cg, Cgm=n * Cgm, fy_off=n * fy_off, mz_off=n * mz_off)
        # per m/s²: Fx = (T + My)/r_l, T the same both sides (free rolling 0, open differential)
        a["m_rr"] = -(a["track"] / 2) * n * (my_lr - a["fx"] * rl_lr) / a["rl"]
        a["m_tw"] = a["m_re"] = 0.0
        if n == 2:  # twin pairs on one wheel
            s = a["twin"]
            a["m_tw"] = -ck * s**2 / 2  # per 1/R
            om = SPEED / a["rl"]
            rr = radii(tyre, fz + np.array([-100.0, 100.0]), omega=om)
            dre = (rr["re"][1] - rr["re"][0]) / 200.0
            kz = 200.0 / (rr["rho"][1] - rr["rho"][0])
            re = float(radii(tyre, fz, omega=om)["re"][0])
            a["m_re"] = ck / 2 * s**2 / 2 * kz * a["gamma"] * dre / re  # per m/s²

    def solve(self, v: float, rho: float, scale=None) -> tuple[float, float]:
        """(δ, Γ) at forward speed v [m/s] and ρ = 1/R [1/m]; ``scale`` multiplies each
        axle's cornering stiffness (to show the comparison can fail)."""
        ay = v * v * rho
        A, b = np.zeros((4, 4)), np.zeros(4)  # rows: tractor Fy, Mz (front axle); trailer
        b[:] = (self.m1 * ay, -self.s1 * self.m1 * ay, self.m2 * ay, -self.d2 * self.m2 * ay)
        A[0, 3], A[1, 3], A[2, 3] = -1.0, self.sk, 1.0  # x = (β, δ, Γ, F)
        # the kingpin pull P along the trailer, seen from the tractor: a lateral P·Γ
        A[0, 2], A[1, 2] = self.pull, -self.sk * self.pull
        for i, a in enumerate(self.axles):
            C = a["C"] * (1.0 if scale is None else scale[i])
            cm = a["Cm"] * C / a["C"]
            if a["unit"] == 0:
                g, g0, rows = np.array([-1.0, float(a["steered"]), 0.0, 0.0]), a["s"] * rho, (0, 1)
            else:
                g, g0, rows = np.array([-1.0, 0.0, -1.0, 0.0]), (self.sk + a["s"]) * rho, (2, 3)
            fy = (a["fy_off"] + a["Cg"] * a["gamma"]) * ay
            mz = (a["mz_off"] + a["Cgm"] * a["gamma"] + a["m_rr"] + a["m_re"]) * ay + a[
                "m_tw"
            ] * rho
            A[rows[0]] += C * g
            b[rows[0]] -= C * g0 + fy
            A[rows[1]] += (-a["s"] * C - cm) * g
            b[rows[1]] -= (-a["s"] * C - cm) * g0 - a["s"] * fy + mz
            if a["steered"]:
                A[0, 1] += 2 * a["n"] * a["fx"]  # the tyres' Fx along the steered wheel
        x = np.linalg.solve(A, b)
        return float(x[1]), float(x[2])


def measured(turns: dict, ratio: float) -> tuple[float, float, float, float]:
    """(v, ρ, δ, Γ), left and right halved: v the tractor's forward speed, ρ = r / v from the
    heading's slope, δ the steering-wheel angle over the ratio."""

    def mean(sign, name):
        r = turns[sign]
        late = r["time"] >= STEADY_FROM
        if name == "r":
            return np.polyfit(r["time"][late], np.unwrap(r["tractor.chassis.cg.yaw"])[late], 1)[0]
        return float(r[name][late].mean())

    def half(name):
        return (mean(1.0, name) - mean(-1.0, name)) / 2.0

    v = (mean(1.0, "tractor.chassis.cg.vx") + mean(-1.0, "tractor.chassis.cg.vx")) / 2.0
    return (
        v,
        half("r") / v,
        half("driver.steering_wheel_angle") / ratio,
        -half("trailer.articulation"),
    )
