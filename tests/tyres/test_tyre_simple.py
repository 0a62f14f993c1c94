"""Linear and Fiala tyres: closed-form limits and agreement with the MF file they come from."""

from __future__ import annotations

import numpy as np
import pytest

from truckdyn.tyres import TyreSet, load_tyre, steady_state
from truckdyn.tyres.model import FialaTyre, LinearTyre

MF = load_tyre("CityBus_Pac02Tire")
FZ = MF["FNOMIN"]
MODELS = {"linear": LinearTyre.from_mf(MF), "fiala": FialaTyre.from_mf(MF)}


def _slope(tyre, key, kappa=0.0, alpha=0.0, h=1e-9):
    """Central difference of channel ``key`` in κ (kappa=None) or α (alpha=None)."""
    if kappa is None:
        r = steady_state(tyre, FZ, [-h, h], alpha, combined="pacejka", limits=False)
    else:
        r = steady_state(tyre, FZ, kappa, [-h, h], combined="pacejka", limits=False)
    return (r[key][1] - r[key][0]) / (2 * h)


@pytest.mark.parametrize("name", MODELS)
def test_initial_slope_is_the_stiffness_and_the_mf_slope(name):
    tyre = MODELS[name]
    assert _slope(tyre, "fx", kappa=None) == pytest.approx(tyre["SIMPLE_KX"], rel=1e-6)
    assert _slope(tyre, "fy", alpha=None) == pytest.approx(tyre["SIMPLE_KY"], rel=1e-6)
    assert tyre["SIMPLE_KY"] < 0 < tyre["SIMPLE_KX"]
    # the MF file's own slopes at zero slip and nominal load
    assert _slope(tyre, "fx", kappa=None) == pytest.approx(_slope(MF, "fx", kappa=None), rel=1e-4)
    assert _slope(tyre, "fy", alpha=None) == pytest.approx(_slope(MF, "fy", alpha=None), rel=1e-4)
    assert _slope(tyre, "mz", alpha=None) == pytest.approx(_slope(MF, "mz", alpha=None), rel=1e-4)
    # load-proportional stiffness
    r = steady_state(tyre, 0.5 * FZ, 0.0, 0.0)
    assert r["kxk"][0] == pytest.approx(0.5 * tyre["SIMPLE_KX"], rel=1e-12)


@pytest.mark.parametrize("name", MODELS)
def test_saturation_at_mu_fz(name):
    tyre = MODELS[name]
    mux, muy = tyre["SIMPLE_MUX"], tyre["SIMPLE_MUY"]
    r = steady_state(tyre, FZ, [100.0, -100.0, 0.0], [0.0, 0.0, 1.4], mu=[1.0, 1.0, 0.5])
    tol = 1e-3 if name == "fiala" else 1e-12
    assert abs(r["fx"][0]) == pytest.approx(mux * FZ, rel=tol)
    assert abs(r["fx"][1]) == pytest.approx(mux * FZ, rel=tol)
    assert abs(r["fy"][2]) == pytest.approx(0.5 * muy * FZ, rel=1e-12)
    # never beyond the friction limit, anywhere
    k, a = np.meshgrid(np.linspace(-2, 2, 81), np.linspace(-1.2, 1.2, 81))
    r = steady_state(tyre, FZ, k.ravel(), a.ravel())
    assert np.all(np.abs(r["fx"]) <= mux * FZ * (1 + 1e-12))
    assert np.all(np.abs(r["fy"]) <= muy * FZ * (1 + 1e-12))
    assert np.all(r["fy"][a.ravel() > 0] < 0)  # ISO-W: α > 0 gives Fy < 0 (PKY1 < 0 file)


@pytest.mark.parametrize("name", MODELS)
def test_odd_symmetry(name):
    tyre = MODELS[name]
    rng = np.random.default_rng(3)
    k = rng.uniform(-1, 1, 500)
    a = rng.uniform(-0.8, 0.8, 500)
    p = steady_state(tyre, FZ, k, a)
    m = steady_state(tyre, FZ, -k, -a)
    for key in ("fx", "fy", "mz"):
        np.testing.assert_allclose(m[key], -p[key], rtol=0, atol=1e-9 * FZ)
    np.testing.assert_allclose(steady_state(tyre, FZ, k, -a)["fx"], p["fx"], atol=1e-9 * FZ)


@pytest.mark.parametrize("name", MODELS)
def test_continuity(name):
    """No jumps: on a fine sweep each step changes the force by at most the initial slope
    times the step (the curves are concave beyond the origin), including at the Fiala
    critical slips and the linear model's friction cap."""
    tyre = MODELS[name]
    k = np.linspace(-1.0, 1.0, 200001)
    fx = steady_state(tyre, FZ, k, 0.0)["fx"]
    assert np.max(np.abs(np.diff(fx))) <= abs(tyre["SIMPLE_KX"]) * (k[1] - k[0]) * (1 + 1e-6)
    a = np.linspace(-0.6, 0.6, 200001)
    r = steady_state(tyre, FZ, 0.0, a)
    assert np.max(np.abs(np.diff(r["fy"]))) <= abs(tyre["SIMPLE_KY"]) * (a[1] - a[0]) * 1.0001
    assert np.max(np.abs(np.diff(r["mz"]))) < 1e-3 * np.max(np.abs(r["mz"]))


def test_one_call_for_mixed_models():
    """A TyreSet of MF, linear and Fiala tyres (and a mirrored MF) equals per-model calls."""
    tyres = [MF, MODELS["linear"], MODELS["fiala"], MF]
    ts = TyreSet(tyres, sides=["left", None, None, "right"])
    n = len(tyres)
    fz = np.array([0.8, 1.0, 1.2, 0.9]) * FZ
    kappa = np.array([0.05, -0.1, 0.2, -0.03])
    alpha = np.array([0.03, 0.1, -0.2, 0.04])
    gamma = np.array([0.01, 0.0, 0.0, -0.01])
    vx = np.full(n, 15.0)
    out = np.empty((n, 12))
    ts.steady_state_into(fz, kappa, alpha, gamma, vx, np.full(n, np.nan), np.ones(n), out)
    for i, (tyre, side) in enumerate(zip(tyres, ["left", None, None, "right"], strict=True)):
        one = steady_state(tyre, fz[i], kappa[i], alpha[i], gamma[i], vx[i], side=side)
        np.testing.assert_array_equal(out[i, :3], [one["fx"][0], one["fy"][0], one["mz"][0]])
    # the CityBus file was measured on the left: on the right it is its mirror image
    right = steady_state(MF, FZ, 0.05, 0.03, 0.01, side="right")
    left = steady_state(MF, FZ, 0.05, -0.03, -0.01, side="left")
    assert right["fy"][0] == -left["fy"][0] and right["mz"][0] == -left["mz"][0]
    assert right["fx"][0] == left["fx"][0]


def test_invalid_parameters_are_refused():
    with pytest.raises(ValueError, match="mu_x must be positive"):
        LinearTyre.of(
            fnomin=1e4,
            kx=1e5,
            ky=-1e5,
            mu_x=0.0,
            mu_y=0.8,
            unloaded_radius=0.5,
            vertical_stiffness=1e6,
        )
    with pytest.raises(ValueError, match="slide"):
        FialaTyre.of(
            fnomin=1e4,
            kx=1e5,
            ky=-1e5,
            mu_x=0.8,
            mu_y=0.8,
            unloaded_radius=0.5,
            vertical_stiffness=1e6,
            slide=1.5,
        )
