"""Tyre sides: a .tir file describes the tyre on one side (TYRESIDE); the tyre on the other
side is its mirror image under y → −y. So Fy, Mx and Mz of the mirrored tyre at (κ, α, γ)
are minus those of the file's tyre at (κ, −α, −γ), and Fx, My are the same (ISO-W: α and γ
change sign with y, κ does not). The oracle is the NumPy copy of the Magic Formula
(:func:`truckdyn.tyres.reference.mf_reference`, the file's tyre as measured)."""

import numpy as np
import pytest

from truckdyn.tyres import load_tyre, shipped_tyres, steady_state
from truckdyn.tyres.model import measured_side
from truckdyn.tyres.params import P
from truckdyn.tyres.reference import mf_reference

SIDES = {"CityBus_Pac02Tire": "left"} | {
    name: "left" for name in shipped_tyres() if name.startswith("335_65R22_5")
}  # 'UNKNOWN'


def _grid(tyre):
    """Points inside the file's slip and camber ranges, at 0.6 to 1.4 FNOMIN."""
    q = tyre.params
    a = 0.8 * min(-q[P.ALPMIN], q[P.ALPMAX])
    g = 0.8 * min(-q[P.CAMMIN], q[P.CAMMAX])
    k = 0.8 * q[P.KPUMIN]  # braking: the G275 files are fitted for κ ≤ 0 only
    alpha, gamma, kappa, load = np.meshgrid(
        np.linspace(-a, a, 7), np.linspace(-g, g, 3), np.linspace(k, 0.0, 4), [0.6, 1.0, 1.4]
    )
    return (kappa.ravel(), alpha.ravel(), gamma.ravel(), load.ravel() * q[P.FNOMIN])


def test_the_measured_side_of_every_shipped_tyre():
    """'UNKNOWN' (the G275 files) is taken as 'LEFT' (as Chrono's Pac02 tyre does)."""
    for name in shipped_tyres():
        assert measured_side(load_tyre(name)) == SIDES[name], name
    assert load_tyre("335_65R22_5_G275MSA_95psi").tyreside == "UNKNOWN"


@pytest.mark.parametrize("name", shipped_tyres())
def test_the_other_side_is_the_mirror_image_by_the_mf_formulas(name):
    tyre = load_tyre(name)
    kappa, alpha, gamma, fz = _grid(tyre)
    vx = tyre.params[P.LONGVL]
    other = "right" if SIDES[name] == "left" else "left"
    mirrored = steady_state(tyre, fz, kappa, alpha, gamma, vx=vx, side=other, combined="pacejka")
    as_measured = steady_state(
        tyre, fz, kappa, alpha, gamma, vx=vx, side=SIDES[name], combined="pacejka"
    )
    pressure = tyre.params[P.INFLPRES]
    ref = mf_reference(tyre.params, tyre.version, fz, kappa, -alpha, -gamma, vx, pressure)
    ref_measured = mf_reference(tyre.params, tyre.version, fz, kappa, alpha, gamma, vx, pressure)
    for key, sign in (("fx", 1), ("fy", -1), ("mz", -1), ("mx", -1), ("my", 1)):
        scale = np.abs(ref[key]).max() + 1.0
        np.testing.assert_allclose(
            mirrored[key], sign * ref[key], rtol=0, atol=1e-9 * scale, err_msg=f"{name} {key}"
        )
        np.testing.assert_allclose(
            as_measured[key], ref_measured[key], rtol=0, atol=1e-9 * scale, err_msg=f"{name} {key}"
        )
    # and the file's asymmetry is real: the two sides differ at zero slip
    zero = [
        steady_state(tyre, tyre.params[P.FNOMIN], 0.0, 0.0, 0.0, vx=vx, side=s)["fy"][0]
        for s in ("left", "right")
    ]
    assert zero[0] == -zero[1] and abs(zero[0]) > 1.0


@pytest.mark.parametrize("name", shipped_tyres())
def test_the_mirror_identity_holds_with_the_file_s_combination(name):
    """With the file's combined-slip method (the friction ellipse for the G275 files): the
    right tyre at (κ, α, γ) is the left tyre at (κ, −α, −γ) with Fy, Mx, Mz negated."""
    tyre = load_tyre(name)
    kappa, alpha, gamma, fz = _grid(tyre)
    right = steady_state(tyre, fz, kappa, alpha, gamma, side="right")
    left = steady_state(tyre, fz, kappa, -alpha, -gamma, side="left")
    for key, sign in (("fx", 1), ("fy", -1), ("mz", -1), ("mx", -1), ("my", 1)):
        np.testing.assert_array_equal(right[key], sign * left[key], err_msg=f"{name} {key}")
    assert np.abs(left["fy"]).max() > 1e3
