"""Magic Formula steady state against MFeval (docs/tyres.md; data and sources in
tests/data/tyres/README.md).

Every row of every oracle CSV is evaluated in one compiled call per file, with MFeval's
settings (useMode 111: combined slip by Pacejka's weighting functions, no turn slip,
limit checks on, the file's TYRESIDE as measured, pressure as in the CSV's P column).
Channels and tolerances:

* Fx, Fy, Mz, Mx, My, Kxk, Kyα, μx, |μy|, Mzr: ≤ 1e-9 relative, with an absolute floor of
  1e-12 of the channel's largest magnitude in that file (near-zero values), on all 484 rows,
  including the 7 ``ex_gt_1`` rows of the MF 5.2 example: like the MFeval 4.3.x copy that made
  the oracle, truckdyn does not clamp Ex and Exα at 1.
* The README: MF 6.1 files agree with MFeval 4.0 in every column; the 6.2 and 5.2 files in
  forces and moments. My and Mx are therefore checked on every file. The FEDA files give no
  QSY3/QSY4, for which MFeval substitutes 4e-4 and 4e-5 (found from its My column); truckdyn's
  default is 0, so the test sets MFeval's values to compare like with like.
* ``t`` is not compared: MFeval reports the pure-slip trail there, truckdyn the combined one.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json

import numpy as np
import pytest

from truckdyn.tyres import load_tir, shipped_tyre_path, steady_state
from truckdyn.tyres.params import P

pytestmark = pytest.mark.oracle

CHANNELS = {
    "Fx": "fx",
    "Fy": "fy",
    "Mz": "mz",
    "Mx": "mx",
    "My": "my",
    "Kxk": "kxk",
    "Kya": "kya",
    "mux": "mux",
    "muy": "muy",
    "Mzr": "mzr",
}
RTOL = 1e-9
FLOOR = 1e-12


def _files(data):
    return json.loads((data / "oracle" / "manifest.json").read_text())["files"]


def _tyre(data, tir: str):
    """The tyre of an oracle file: truck tyres from the package, car tyres from tests/data."""
    if tir.startswith("chrono/"):
        return load_tir(shipped_tyre_path(tir.removeprefix("chrono/")))
    return load_tir(data / tir)


def test_every_oracle_file_is_covered(oracle_tyres):
    csvs = sorted(p.name for p in (oracle_tyres / "oracle").glob("*.mfeval.csv"))
    assert csvs == sorted(_files(oracle_tyres))
    assert len(csvs) == 8


@pytest.mark.parametrize(
    "name",
    [
        "335_65R22_5_G275MSA_40psi",
        "335_65R22_5_G275MSA_60psi",
        "335_65R22_5_G275MSA_70psi",
        "335_65R22_5_G275MSA_95psi",
        "CityBus_Pac02Tire",
    ],
)
def test_shipped_tyres_are_byte_identical(oracle_tyres, name):
    shipped = shipped_tyre_path(name).read_bytes()
    assert shipped == (oracle_tyres / "chrono" / f"{name}.tir").read_bytes()
    readme = (shipped_tyre_path(name).parent / "README.md").read_text()
    assert hashlib.sha256(shipped).hexdigest() in readme
    assert (shipped_tyre_path(name).parent / "LICENSE-chrono.txt").is_file()


def test_against_mfeval(oracle_tyres):
    failures = []
    checked = 0
    for csv, info in sorted(_files(oracle_tyres).items()):
        d = np.genfromtxt(
            oracle_tyres / "oracle" / csv, delimiter=",", names=True, dtype=None, encoding="utf-8"
        )
        assert len(d) == info["rows"] == 484
        tyre = _tyre(oracle_tyres, info["tir"])
        if "QSY3" not in tyre.given:
            tyre.params[P.QSY3], tyre.params[P.QSY4] = 4e-4, 4e-5  # MFeval's substitutes
        got = steady_state(
            tyre,
            d["in_Fz"],
            d["in_kappa"],
            d["in_alpha"],
            d["in_gamma"],
            d["in_Vx"],
            d["P"],
            combined="pacejka",
        )
        for ref_name, name in CHANNELS.items():
            ref = d[ref_name].astype(float)
            val = np.abs(got[name]) if name == "muy" else got[name]
            scale = np.maximum(np.abs(ref), FLOOR * np.abs(ref).max())
            err = np.abs(val - ref) / np.where(scale > 0, scale, 1.0)
            bad = np.flatnonzero(~(err <= RTOL))
            checked += len(ref)
            if bad.size:
                i = bad[np.argmax(err[bad])]
                failures.append(
                    f"{csv} {ref_name}: {bad.size} rows fail, worst row {i} "
                    f"({d['case'][i]}): {val[i]!r} vs {ref[i]!r}"
                )
    assert not failures, "\n".join(failures)
    assert checked == 8 * 484 * len(CHANNELS)


def test_limit_checks_can_be_switched_off(oracle_tyres):
    """Outside the FEDA ranges (κ ≤ 0, |α| ≲ 0.2) the clipped and unclipped forces differ,
    and MFeval's clipped values are only reproduced with the checks on."""
    tyre = load_tir(shipped_tyre_path("335_65R22_5_G275MSA_40psi"))
    on = steady_state(tyre, 16929.0, [0.3, 0.0], [0.0, 0.3], combined="pacejka")
    off = steady_state(tyre, 16929.0, [0.3, 0.0], [0.0, 0.3], combined="pacejka", limits=False)
    assert on["fx"][0] == steady_state(tyre, 16929.0, 0.0, 0.0, combined="pacejka")["fx"][0]
    assert off["fx"][0] > 0.5 * 16929.0
    assert abs(off["fy"][1]) != pytest.approx(abs(on["fy"][1]), rel=1e-3)


def test_numpy_reference_matches_kernel_on_random_points():
    """The readable NumPy copy (the benchmark's reference) and the kernel agree everywhere,
    also off the oracle's grid: loads below FZMIN and above FZMAX, κ beyond the ranges,
    low and negative speeds."""
    from truckdyn.tyres.reference import mf_reference

    rng = np.random.default_rng(7)
    n = 3000
    for name in ("CityBus_Pac02Tire", "335_65R22_5_G275MSA_70psi"):
        tyre = load_tir(shipped_tyre_path(name))
        _compare_reference(tyre, rng, n, mf_reference)


def _compare_reference(tyre, rng, n, mf_reference):
    fz = rng.uniform(0.05, 3.0, n) * tyre["FNOMIN"]
    kappa = rng.uniform(-1.2, 1.2, n)
    alpha = rng.uniform(-0.6, 0.6, n)
    gamma = rng.uniform(-0.15, 0.15, n)
    vx = rng.uniform(-5.0, 40.0, n)
    pressure = rng.uniform(0.7, 1.4, n) * tyre["NOMPRES"] if tyre.version != 52 else np.zeros(n)
    got = steady_state(tyre, fz, kappa, alpha, gamma, vx, pressure, combined="pacejka")
    ref = mf_reference(tyre.params, tyre.version, fz, kappa, alpha, gamma, vx, pressure)
    for key, r in ref.items():
        np.testing.assert_allclose(
            got[key], r, rtol=1e-9, atol=1e-9 * np.abs(r).max(), err_msg=f"{tyre.name} {key}"
        )


def test_numpy_reference_matches_kernel_mf6(oracle_tyres):
    from truckdyn.tyres.reference import mf_reference

    rng = np.random.default_rng(8)
    for name in ("MagicFormula61_Parameters", "MagicFormula62_Parameters"):
        _compare_reference(
            load_tir(oracle_tyres / "mfeval" / f"{name}.tir"), rng, 3000, mf_reference
        )
    # without PKY5 the kernel reuses Kyα's load factor for Mz's Fy0 at γ = 0
    tyre = load_tir(oracle_tyres / "mfeval" / "MagicFormula61_Parameters.tir")
    params = tyre.params.copy()
    params[P.PKY5] = 0.0
    _compare_reference(dataclasses.replace(tyre, params=params), rng, 3000, mf_reference)


def test_radii_and_relaxation_against_mfeval(oracle_tyres):
    """Effective rolling radius on every file; deflection and loaded radius on the MF 6.1
    example (the README: MFeval 4.0 and 4.3 differ in Rl, ρ for the 6.2 and 5.2 files, and
    give ρ = 0 for PacejkaBook, which has no valid vertical data for MFeval); relaxation
    lengths on the MFeval example files (the FEDA files have none: MFeval reports 0, truckdyn
    its documented defaults 0.5·R0 and R0). Wheel speed Ω, Fx and Fy are the oracle's own
    columns (inputs of the vertical model)."""
    from truckdyn.tyres.model import radii

    failures = []
    for csv, info in sorted(_files(oracle_tyres).items()):
        d = np.genfromtxt(
            oracle_tyres / "oracle" / csv, delimiter=",", names=True, dtype=None, encoding="utf-8"
        )
        tyre = _tyre(oracle_tyres, info["tir"])
        fz = np.minimum(d["in_Fz"], tyre["FZMAX"])
        gamma = np.clip(d["in_gamma"], tyre["CAMMIN"], tyre["CAMMAX"])
        got = radii(tyre, fz, d["omega"], d["Fx"], d["Fy"], gamma, d["P"])
        channels = {"Re": "re"}
        if csv.startswith("MagicFormula61"):
            channels |= {"rho": "rho", "Rl": "rl"}
        if info["tir"].startswith("mfeval/"):
            channels |= {"sigmax": "sigma_x", "sigmay": "sigma_y"}
        else:
            assert np.all(d["sigmax"] == 0) and np.all(d["sigmay"] == 0)
            r0 = tyre["UNLOADED_RADIUS"]
            assert np.all(got["sigma_x"] == 0.5 * r0) and np.all(got["sigma_y"] == r0)
        for ref_name, name in channels.items():
            ref = d[ref_name].astype(float)
            err = np.abs(got[name] - ref) / np.abs(ref)
            if not np.all(err <= RTOL):
                failures.append(f"{csv} {ref_name}: worst {err.max():.2e}")
    assert not failures, "\n".join(failures)


def test_friction_ellipse_method():
    """FE_METHOD (the FEDA files): without the curves' shifts, pure slip is unchanged;
    combined slip stays inside the ellipse of the peak factors Dx = μx·Fz, Dy = μy·Fz."""
    tyre = load_tir(shipped_tyre_path("335_65R22_5_G275MSA_70psi"))
    assert tyre.fe_method
    for name in (
        "PHX1",
        "PHX2",
        "PVX1",
        "PVX2",
        "PHY1",
        "PHY2",
        "PHY3",
        "PVY1",
        "PVY2",
        "PVY3",
        "PVY4",
    ):
        tyre.params[P[name]] = 0.0  # the ellipse works on the shifted slips
    fz = tyre["FNOMIN"]
    kappa = np.linspace(-0.8, 0.0, 41)
    alpha = np.linspace(-0.19, 0.19, 39)
    pure_x = steady_state(tyre, fz, kappa, 0.0, combined="pacejka")
    pure_y = steady_state(tyre, fz, 0.0, alpha, combined="pacejka")
    np.testing.assert_allclose(steady_state(tyre, fz, kappa, 0.0)["fx"], pure_x["fx"], rtol=1e-12)
    np.testing.assert_allclose(steady_state(tyre, fz, 0.0, alpha)["fy"], pure_y["fy"], rtol=1e-12)
    k, a = np.meshgrid(kappa, alpha)
    r = steady_state(tyre, fz, k.ravel(), a.ravel())
    ellipse = (r["fx"] / (r["mux"] * fz)) ** 2 + (r["fy"] / (r["muy"] * fz)) ** 2
    assert np.all(ellipse <= 1 + 1e-12)
    assert ellipse.max() > 0.9  # and it is reached near the peaks
    # the FEDA files have RBY1 = RCY1 = 0: Pacejka's weighting would not reduce Fy with κ,
    # the ellipse does
    both = steady_state(tyre, fz, -0.3, 0.1)
    assert abs(both["fy"][0]) < 0.7 * abs(steady_state(tyre, fz, 0.0, 0.1)["fy"][0])
    assert steady_state(tyre, fz, -0.3, 0.1, combined="pacejka")["fy"][0] == pytest.approx(
        steady_state(tyre, fz, 0.0, 0.1, combined="pacejka")["fy"][0], rel=1e-12
    )


def test_road_friction_scales_the_peaks_not_the_stiffness(oracle_tyres):
    for tyre in (
        load_tir(shipped_tyre_path("CityBus_Pac02Tire")),
        load_tir(oracle_tyres / "mfeval" / "MagicFormula61_Parameters.tir"),
    ):
        fz = tyre["FNOMIN"]
        kappa = np.linspace(-0.6, 0.6, 24001)
        alpha = np.linspace(-0.6, 0.6, 24001)
        for mu in (0.3, 0.6):
            dry = steady_state(tyre, fz, kappa, 0.0, limits=False)
            wet = steady_state(tyre, fz, kappa, 0.0, mu=mu, limits=False)
            assert np.abs(wet["fx"]).max() == pytest.approx(mu * np.abs(dry["fx"]).max(), rel=1e-3)
            dry = steady_state(tyre, fz, 0.0, alpha, limits=False)
            wet = steady_state(tyre, fz, 0.0, alpha, mu=mu, limits=False)
            # SVy is constant over α, so half the peak-to-peak is the peak factor Dy
            assert np.ptp(wet["fy"]) == pytest.approx(mu * np.ptp(dry["fy"]), rel=1e-3)
            np.testing.assert_allclose(wet["muy"], mu * dry["muy"], rtol=1e-14)
            assert wet["kxk"][0] == dry["kxk"][0] and wet["kya"][0] == dry["kya"][0]


def test_inflation_pressure_mf6(oracle_tyres):
    """MF 6.x pressure: NaN means INFLPRES; with the limit checks on, pressures beyond
    [PRESMIN, PRESMAX] act as the bound; the pressure changes the forces (the oracle runs at
    the nominal pressure only, so its terms are checked against the NumPy copy above);
    MF 5.2 ignores it."""
    tyre = load_tir(oracle_tyres / "mfeval" / "MagicFormula61_Parameters.tir")
    args = (tyre["FNOMIN"], [0.05, -0.1], [0.03, 0.12], 0.01, 15.0)
    default = steady_state(tyre, *args)
    at_inflpres = steady_state(tyre, *args, pressure=tyre["INFLPRES"])
    high = steady_state(tyre, *args, pressure=2e6)
    at_max = steady_state(tyre, *args, pressure=tyre["PRESMAX"])
    unclipped = steady_state(tyre, *args, pressure=2e6, limits=False)
    for key in ("fx", "fy", "mz", "mx", "my"):
        np.testing.assert_array_equal(default[key], at_inflpres[key])
        np.testing.assert_array_equal(high[key], at_max[key])
        assert np.all(at_max[key] != default[key]) and np.all(unclipped[key] != high[key])
    bus = load_tir(shipped_tyre_path("CityBus_Pac02Tire"))
    a = steady_state(bus, 3e4, 0.05, 0.03, pressure=5e5)
    b = steady_state(bus, 3e4, 0.05, 0.03, pressure=9e5)
    assert all(a[k][0] == b[k][0] for k in ("fx", "fy", "mz", "mx", "my"))
