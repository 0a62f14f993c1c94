"""The .tir reader: units, file variants and errors that name file, line and key."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from truckdyn.describe.files import SpecError
from truckdyn.tyres import TyreFileError, load_tir, shipped_tyre_path, steady_state
from truckdyn.tyres.params import P

CITYBUS = shipped_tyre_path("CityBus_Pac02Tire").read_text()
PATH = "mem.tir"


def _load(text):
    return load_tir(PATH, text)


def _set(text: str, key: str, value: str) -> str:
    out, n = re.subn(rf"(?m)^{key}(\s*=\s*)\S+", rf"{key}\g<1>{value}", text, count=1)
    assert n == 1, key
    return out


def test_error_type_is_truckdyns():
    assert issubclass(TyreFileError, SpecError)


def test_unit_conversion_mm_kn_deg_kpa(oracle_tyres):
    """The MF 6.1 example rewritten in mm, kN, degrees, kPa, grams and milliseconds reads to
    the same SI parameters and the same forces."""
    src = (oracle_tyres / "mfeval" / "MagicFormula61_Parameters.tir").read_text()
    si = load_tir("si.tir", src)
    scale = {  # key: factor from SI to the new units
        "UNLOADED_RADIUS": 1e3,
        "WIDTH": 1e3,
        "RIM_RADIUS": 1e3,
        "FNOMIN": 1e-3,
        "FZMIN": 1e-3,
        "FZMAX": 1e-3,
        "VERTICAL_STIFFNESS": 1e-6,
        "VERTICAL_DAMPING": 1e-3,
        "LONGITUDINAL_STIFFNESS": 1e-6,
        "LATERAL_STIFFNESS": 1e-6,
        "LONGVL": 1.0,
        "VXLOW": 1.0,  # mm / ms = m/s
        "INFLPRES": 1e-3,
        "NOMPRES": 1e-3,
        "PRESMIN": 1e-3,
        "PRESMAX": 1e-3,
        "ALPMIN": 180 / math.pi,
        "ALPMAX": 180 / math.pi,
        "CAMMIN": 180 / math.pi,
        "CAMMAX": 180 / math.pi,
        "BOTTOM_OFFST": 1e3,
        "BOTTOM_STIFF": 1e-6,
    }
    text = src
    for key, f in scale.items():
        text = _set(text, key, repr(si[key] * f))
    for key, unit in (
        ("LENGTH", "'mm'"),
        ("FORCE", "'kN'"),
        ("ANGLE", "'deg'"),
        ("MASS", "'gram'"),
        ("TIME", "'millisecond'"),
    ):
        text = _set(text, key, unit)
    text = text.replace("[UNITS]", "[UNITS]\nPRESSURE = 'kPa'")
    conv = load_tir("conv.tir", text)
    np.testing.assert_allclose(conv.params, si.params, rtol=1e-12, atol=0)
    args = (5000.0, [0.1, -0.05], [0.05, 0.2], 0.02, 12.0, 2.5e5)
    for key in ("fx", "fy", "mz", "mx", "my"):
        np.testing.assert_allclose(
            steady_state(conv, *args)[key], steady_state(si, *args)[key], rtol=1e-12
        )


def test_file_variants():
    assert _load(CITYBUS).version == 52  # PAC2002 without FITTYP
    for fittyp, version in ((5, 52), (6, 52), (21, 52), (61, 61), (62, 62)):
        text = CITYBUS.replace("[MODEL]", f"[MODEL]\nFITTYP = {fittyp}")
        assert _load(text).version == version
    crlf = _load(CITYBUS.replace("\n", "\r\n"))
    np.testing.assert_array_equal(crlf.params, _load(CITYBUS).params)
    t = _load(
        CITYBUS.replace("FNOMIN                     = 35000", "FNOMIN = 3.5D+04 $ Fortran exponent")
    )
    assert t["FNOMIN"] == 35000.0
    assert _load(CITYBUS)["INFLPRES"] == 800000.0  # Chrono's [TIRE_CONDITIONS] IP


BAD = [
    (
        lambda t: t.replace("PROPERTY_FILE_FORMAT       = 'PAC2002'", "USE_MODE_X = 1"),
        r":\d+: \[MODEL\] FITTYP: missing",
    ),
    (lambda t: t.replace("[MODEL]", "[MODEL]\nFITTYP = 7"), r":\d+: \[MODEL\] FITTYP: unsupp"),
    (lambda t: _set(t, "FNOMIN", "'heavy'"), r":\d+: \[VERTICAL\] FNOMIN: expected a number"),
    (lambda t: _set(t, "FNOMIN", "'heavy"), r":\d+: \[VERTICAL\] FNOMIN: unterminated"),
    (lambda t: _set(t, "FNOMIN", "-5"), r":\d+: \[VERTICAL\] FNOMIN: must be positive"),
    (
        lambda t: t.replace("[VERTICAL]", "[VERTICAL]\nFNOMIN = 1"),
        r":\d+: \[VERTICAL\] FNOMIN: key given twice \(first on line \d+\)",
    ),
    (lambda t: "PCX1 = 1\n" + t, r":1: 'PCX1' before any \[SECTION\]"),
    (lambda t: t.replace("[VERTICAL]", "[VERTICAL"), r":\d+: malformed section header"),
    (lambda t: _set(t, "LENGTH", "'furlong'"), r":\d+: \[UNITS\] LENGTH: unknown unit"),
    (
        lambda t: re.sub(r"(?m)^PCY1.*$", "", t),
        r":\d+: \[LATERAL_COEFFICIENTS\] PCY1: required parameter is missing",
    ),
    (lambda t: _set(t, "FZMIN", "1e6"), r":\d+: FZMIN: must not exceed FZMAX"),
    (
        lambda t: t + "[DEFLECTION_LOAD_CURVE]\n{pen fz}\n0 0\n0.1 abc\n",
        r":\d+: \[DEFLECTION_LOAD_CURVE\]: table row",
    ),
    (lambda t: t + "[BOTTOMING_CURVE]\n0 0\n0.1 2 3\n", r":\d+: \[BOTTOMING_CURVE\]: expected 2"),
    (lambda t: t + "[BOTTOMING_CURVE]\n0.1 0\n0.0 2\n", r":\d+: \[BOTTOMING_CURVE\]: penetra"),
    (
        lambda t: t.replace("[VERTICAL]", "[VERTICAL]\nthis is not a key"),
        r":\d+: \[VERTICAL\]: expected KEY = value",
    ),
    (lambda t: _set(t, "PCX1", "inf"), r":\d+: \[LONGITUDINAL_COEFFICIENTS\] PCX1"),
]


@pytest.mark.parametrize(("mutate", "pattern"), BAD)
def test_errors_name_file_line_and_key(mutate, pattern):
    with pytest.raises(TyreFileError, match=rf"^{re.escape(PATH)}{pattern}"):
        _load(mutate(CITYBUS))


def test_missing_file():
    with pytest.raises(TyreFileError, match=r"nowhere\.tir: cannot read"):
        load_tir("/nowhere.tir")


LINES = CITYBUS.splitlines()


@st.composite
def mangled(draw):
    """A valid file with a few lines deleted, duplicated, truncated or spliced with noise."""
    lines = list(LINES)
    for _ in range(draw(st.integers(1, 4))):
        i = draw(st.integers(0, len(lines) - 1))
        op = draw(st.sampled_from(["delete", "duplicate", "truncate", "noise", "swap"]))
        if op == "delete":
            del lines[i]
        elif op == "duplicate":
            lines.insert(i, lines[i])
        elif op == "truncate":
            lines[i] = lines[i][: draw(st.integers(0, max(len(lines[i]) - 1, 0)))]
        elif op == "noise":
            cut = draw(st.integers(0, len(lines[i])))
            noise = draw(st.text(alphabet="=$!'[]{}-+.eE0123456789 abcXYZ_\t\r", max_size=12))
            lines[i] = lines[i][:cut] + noise + lines[i][cut:]
        else:
            j = draw(st.integers(0, len(lines) - 1))
            lines[i], lines[j] = lines[j], lines[i]
    return "\n".join(lines)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(mangled())
def test_malformed_files_raise_only_tyre_file_errors_with_location(text):
    try:
        tyre = _load(text)
    except TyreFileError as err:
        msg = str(err)
        # a line number, or (a section missing altogether) the section and key
        assert re.match(rf"^{re.escape(PATH)}:\d+: ", msg) or re.match(
            rf"^{re.escape(PATH)}: \[[A-Z_]+\] [A-Z_0-9]+: ", msg
        ), msg
    else:
        assert tyre.params.shape == (len(P),)
        assert np.all(~np.isnan(tyre.params))


@settings(max_examples=200, deadline=None)
@given(st.binary(max_size=400))
def test_random_bytes_never_crash_the_reader(data):
    text = data.decode("latin-1")
    try:
        _load(text)
    except TyreFileError as err:
        assert str(err).startswith(PATH)
