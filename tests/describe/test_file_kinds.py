"""Every file read is UTF-8 text, and a file of the wrong kind for its place says so."""

import re
import shutil

import pytest

from truckdyn.describe.chassis_case import read_case
from truckdyn.describe.files import SpecError
from truckdyn.describe.manoeuvre import load_manoeuvre
from truckdyn.describe.vehicle import load_vehicle, shipped_tyres, shipped_vehicle
from truckdyn.tyres import TyreFileError, load_tir

CITYBUS = shipped_tyres() / "CityBus_Pac02Tire.tir"
NOT_TEXT = {
    "binary": bytes(range(256)) * 4,
    "utf16": "schema_version: 1\nname: x\n".encode("utf-16"),
    "utf16_no_bom": "schema_version: 1\nname: x\n".encode("utf-16-le"),
    "latin1": "schema_version: 1\nname: 'Anhänger'\n".encode("latin-1"),
}


@pytest.mark.parametrize("kind", sorted(NOT_TEXT))
@pytest.mark.parametrize(
    "reader",
    [load_vehicle, load_manoeuvre, read_case, load_tir],
    ids=["vehicle", "manoeuvre", "chassis_case", "tir"],
)
def test_a_file_that_is_not_utf8_text_is_named(tmp_path, kind, reader):
    path = tmp_path / ("bad.tir" if reader is load_tir else "bad.yaml")
    path.write_bytes(NOT_TEXT[kind])
    with pytest.raises(SpecError, match=rf"^{re.escape(str(path))}: not a UTF-8 text file$"):
        reader(path)


def test_an_included_part_that_is_not_text_is_named(tmp_path):
    vehicles = shutil.copytree(shipped_vehicle("x").parent, tmp_path / "v")
    (vehicles / "modules" / "sleeper_cab.yaml").write_bytes(NOT_TEXT["binary"])
    with pytest.raises(SpecError, match=r"modules/sleeper_cab\.yaml: not a UTF-8 text file$"):
        load_vehicle(vehicles / "tractor_semitrailer_4x2.yaml")


@pytest.mark.parametrize("name", ["tyre.tir", "tyre.yaml"])
@pytest.mark.parametrize(
    "reader",
    [load_vehicle, load_manoeuvre, read_case],
    ids=["vehicle", "manoeuvre", "chassis_case"],
)
def test_a_tyre_file_where_a_yaml_file_is_expected_says_so(tmp_path, name, reader):
    path = tmp_path / name
    shutil.copy(CITYBUS, path)
    with pytest.raises(
        SpecError,
        match=rf"^{re.escape(str(path))}: a tyre property file "
        r"\(\.tir\), not a YAML file",
    ):
        reader(path)


def test_a_yaml_file_where_a_tyre_file_is_expected_says_so(tmp_path):
    path = tmp_path / "steer.tir"
    shutil.copy(shipped_vehicle("x").parent / "modules" / "steer_axle.yaml", path)
    with pytest.raises(
        TyreFileError,
        match=rf"^{re.escape(str(path))}: a YAML file, not a "
        r"tyre property file",
    ):
        load_tir(path)


def test_a_yaml_file_named_as_an_axles_tyre_says_so(tmp_path):
    vehicles = shutil.copytree(shipped_vehicle("x").parent, tmp_path / "v")
    shutil.copy(vehicles / "modules" / "steer_axle.yaml", vehicles / "modules" / "fake.tir")
    axle = vehicles / "modules" / "steer_axle.yaml"
    axle.write_text(axle.read_text().replace("CityBus_Pac02Tire.tir", "fake.tir"))
    from truckdyn.run.simulation import prepare

    with pytest.raises(SpecError, match=r"fake\.tir: a YAML file, not a tyre property file"):
        prepare(vehicles / "tractor_semitrailer_4x2.yaml")
