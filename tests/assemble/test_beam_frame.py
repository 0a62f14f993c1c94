"""The beam chassis in the assembled vehicle: its free–free march against the influence-based
beam solver of truckdyn.chassis, the stiff limit against the rigid chassis, balanced loads,
and the error estimate deciding the re-solves of a run."""

import numpy as np
import pytest

from truckdyn.assemble import build_vehicle, vehicle_info
from truckdyn.assemble.beam_kernel import (
    CY,
    CZ,
    DPHI,
    DV,
    DW,
    PL,
    PV,
    TX,
    _balance,
    _measure,
    _solve_mounts,
    march,
    new_beam_work,
)
from truckdyn.chassis.beam import BeamChassis, solve
from truckdyn.chassis.values import PointLoad, Support
from truckdyn.describe.vehicle import load_vehicle, shipped_vehicle, with_chassis


def _flatbed(**chassis):
    c = load_vehicle(shipped_vehicle("flatbed"))
    units = [
        u.model_copy(update={"chassis": u.chassis.model_copy(update=chassis)})
        if u.name == "trailer"
        else u
        for u in c.units
    ]
    return c.model_copy(update={"units": units})


@pytest.fixture(scope="module")
def flatbed():
    vm = build_vehicle(shipped_vehicle("flatbed"))
    return vm, vm.equilibrium()


def test_the_shipped_flatbed_trailer_is_a_beam_whose_mount_loads_balance(flatbed):
    vm, eq = flatbed
    assert [u.chassis.kind for u in vm.units] == ["lumped", "beam"]
    loads = eq.work.beam.expected
    weight = vm.total_mass * 9.81
    assert abs(loads[:, PV].sum()) < 1e-9 * weight
    assert eq.work.beam.imbalance.max() < 1e-6 * weight  # the lumped masses balance the body


def test_the_march_matches_the_beam_solver_on_the_same_loads(flatbed):
    """The nodal loads of the equilibrium, applied to truckdyn.chassis' solver with rigid
    supports at the two reference stations: same deflections and twist (reactions ≈ 0)."""
    vm, eq = flatbed
    ba = vm.beams
    loads = eq.work.beam.expected.copy()
    loads[:, CY] = loads[:, CZ] = 0.0
    loads[:, PL] = np.linspace(-1.0, 1.0, len(loads)) * 1e3  # some lateral load too
    loads[:, PL] -= loads[:, PL].mean()
    loads[:, PL] -= (
        (loads[:, PL] @ (ba.s - ba.s.mean()))
        / ((ba.s - ba.s.mean()) ** 2).sum()
        * (ba.s - ba.s.mean())
    )
    loads[:, TX] -= loads[:, TX].mean()
    r1, r2 = ba.ref[0]
    i1, i2 = np.abs(ba.s - r1).argmin(), np.abs(ba.s - r2).argmin()
    for col in (PV, PL):  # balance again without the couples: forces at the two references
        F, M = loads[:, col].sum(), loads[:, col] @ ba.s
        f2 = (M - F * ba.s[i1]) / (ba.s[i2] - ba.s[i1])
        loads[i1, col] -= F - f2
        loads[i2, col] -= f2
    ours = np.zeros((len(loads), 3))
    march(ba, 0, loads, ours)
    trailer = vm.combination.units[1].chassis
    r1, r2 = ba.s[i1], ba.s[i2]
    chassis = BeamChassis.from_properties(
        trailer.length,
        list(np.diff(ba.s)),
        trailer.EI_vertical,
        trailer.EI_lateral,
        trailer.GJ,
        [
            Support.of(r1, kz="rigid", ky="rigid", k_roll="rigid"),
            Support.of(r2, kz="rigid", ky="rigid"),
        ],
    )
    theirs = solve(
        chassis,
        [PointLoad(x=s, fz=p[PV], fy=p[PL], mx=p[TX]) for s, p in zip(ba.s, loads, strict=True)],
    ).at(ba.s)
    scale = np.abs(ours[:, DW]).max()
    assert scale > 1e-3
    assert np.abs(ours[:, DW] - theirs.vertical_deflection).max() < 1e-9 * scale
    assert np.abs(ours[:, DV] - theirs.lateral_deflection).max() < 1e-9 * np.abs(ours[:, DV]).max()
    phi_ours = ours[:, DPHI] - np.interp(r1, ba.s, ours[:, DPHI])
    assert np.abs(phi_ours - theirs.twist).max() < 1e-9 * np.abs(theirs.twist).max()
    for reaction in theirs.support_reactions:
        assert abs(reaction.fz) < 1e-6 * np.abs(loads[:, PV]).max()


def test_a_beam_with_stiff_sections_is_the_rigid_chassis():
    stiff = build_vehicle(_flatbed(EI_vertical=1e16, EI_lateral=1e16, GJ=1e16))
    rigid = build_vehicle(_flatbed(kind="rigid"))
    eq = stiff.equilibrium()
    assert np.abs(eq.work.beam.deformation).max() < 1e-9
    a, b = vehicle_info(stiff, eq), vehicle_info(rigid)
    loads = [f for x in b["static_axle_loads"] for f in (x["fz_left"], x["fz_right"])]
    assert [
        f for x in a["static_axle_loads"] for f in (x["fz_left"], x["fz_right"])
    ] == pytest.approx(loads, rel=1e-9)
    assert [m["frequency_hz"] for m in a["modes"]] == pytest.approx(
        [m["frequency_hz"] for m in b["modes"]], rel=1e-6
    )


def test_the_error_estimate_re_solves_only_when_the_loads_move(flatbed, parked):
    vm, _ = flatbed
    quiet = parked(vm, 1.0).result.info.solver
    assert quiet["beam_resolves"] == 0  # standing still: the equilibrium's solve holds
    pushed = parked(vm, 1.0, {"trailer.frame": (0.0, 0.0, -2e4, 0.0, 0.0, 0.0)})
    steps, resolves = (pushed.result.info.solver[k] for k in ("beam_steps", "beam_resolves"))
    assert steps >= 250 and 0 < resolves < steps


def test_the_mount_solve_is_the_dense_solve_with_a_lash_engaged():
    """The implicit mount solve (its I + G K factorised once, with row swaps) against numpy's
    dense solve of (I + G K) δ = δ₀ + G K δ_last, on the 4x2 with both units on beams and the
    fifth wheel's roll lash engaged (its spring joins the two frames: the rows swap)."""
    c = load_vehicle(shipped_vehicle("tractor_semitrailer_4x2"))
    vm = build_vehicle(with_chassis(c, {u.name: "beam" for u in c.units}))
    ba, ea, m = vm.beams, vm.elements, vm.tree.arrays
    bw = new_beam_work(ba, ea.st_pa.shape[0], vm.tree.nb, vm.tree.nv)
    q = vm.tree.rest_q()
    q[ea.ls_iq] = 1.5 * ea.ls_lash  # past every lash
    rng = np.random.default_rng(1)
    bw.loads[:, :] = rng.normal(0.0, 1e3, bw.loads.shape)
    for f in range(len(ba.body)):
        _balance(ba, f, bw)
    bw.previous[:, :] = rng.normal(0.0, 1e-3, bw.previous.shape)
    loads, previous = bw.loads.copy(), bw.previous.copy()
    _solve_mounts(m, ba, ea, q, bw, True)
    nm = len(ba.mount_kind)
    G = np.zeros((nm, nm))
    for f in range(len(ba.body)):
        lo, hi, g0 = ba.mount_ptr[f], ba.mount_ptr[f + 1], ba.g_ptr[f]
        G[lo:hi, lo:hi] = ba.g[g0 : g0 + (hi - lo) ** 2].reshape(hi - lo, hi - lo)
    K = bw.k
    assert (K != 0.0)[: ba.mount_ptr[1], ba.mount_ptr[1] :].any()  # the lash joins the frames
    assert (bw.pivot != np.arange(nm)).any()
    free = np.zeros_like(previous)
    measure = np.zeros((2, nm))
    for f in range(len(ba.body)):
        march(ba, f, loads, free)
    for i in range(nm):
        measure[:, i] = _measure(ba, i, free), _measure(ba, i, previous)
    dense = np.linalg.solve(np.eye(nm) + G @ K, measure[0] + G @ K @ measure[1])
    assert bw.b[:, 0] == pytest.approx(dense, rel=1e-9, abs=1e-12 * np.abs(dense).max())
