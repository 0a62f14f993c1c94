"""Studies without a cluster: key paths, the study file's schema and errors, sampling from a
seed, run ids, and the summary rebuilt from run files. The cluster's tests are in
test_study_cluster.py (marked slow)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from typer.testing import CliRunner

from truckdyn import cli
from truckdyn.describe import keypaths
from truckdyn.describe.files import SpecError
from truckdyn.describe.study import load_study, shipped_studies
from truckdyn.describe.vehicle import load_vehicle
from truckdyn.study.engine import RECORD, SUMMARY, summary, write_summary
from truckdyn.study.plots import standardised_regression
from truckdyn.study.runs import RUNS, read_run, run_specs, write_run
from truckdyn.study.sampling import points

TYRES = ["335_65R22_5_G275MSA_70psi.tir", "335_65R22_5_G275MSA_95psi.tir"]
TREE = {
    "units": [
        {"name": "tractor", "chassis": {"GJ": 1.0}},
        {"name": "trailer", "payload": [{"name": "cargo", "cg": [6.8, 0.0, 2.39]}]},
    ],
    "couplings": [{"kind": "fifth_wheel", "lash_deg": 0.5}],
}


# ---------------------------------------------------------------------------- key paths


def test_a_key_path_picks_list_items_by_name_and_index():
    assert keypaths.parse("units[trailer].payload[0].cg[2]") == (
        "units",
        ("trailer",),
        "payload",
        0,
        "cg",
        2,
    )
    assert keypaths.get(TREE, "units[trailer].payload[cargo].cg[2]") == 2.39
    assert keypaths.get(TREE, "units[1].payload[0].cg[0]") == 6.8
    assert keypaths.get(TREE, "couplings[0].lash_deg") == 0.5


def test_assign_copies_the_path_and_leaves_the_tree_alone():
    new = keypaths.assign(TREE, "units[trailer].payload[0].cg[2]", 2.0)
    assert keypaths.get(new, "units[trailer].payload[0].cg[2]") == 2.0
    assert TREE["units"][1]["payload"][0]["cg"][2] == 2.39
    assert new["units"][0] is TREE["units"][0]  # off the path: shared
    added = keypaths.assign(TREE, "units[tractor].chassis.EI_vertical", 3.0)
    assert added["units"][0]["chassis"] == {"GJ": 1.0, "EI_vertical": 3.0}


@pytest.mark.parametrize(
    ("path", "words"),
    [
        ("units[trailr].chassis.GJ", ["no item named 'trailr'", "tractor, trailer"]),
        ("units[2].chassis", ["has 2 items, no item [2]"]),
        ("unit[0]", ["no key 'unit'", "units, couplings"]),
        ("units[tractor].chassis.GJ.x", ["units[tractor].chassis.GJ is not a mapping"]),
        ("couplings.lash_deg", ["couplings is not a mapping"]),
        ("units[tractor].chassis[0]", ["units[tractor].chassis is not a list"]),
        ("units[trailer]..x", ["'' is not a key"]),
        ("units[-1]", ["'units[-1]' is not a key"]),
    ],
)
def test_a_bad_key_path_says_which_step_fails(path, words):
    with pytest.raises(keypaths.KeyPathError) as err:
        keypaths.get(TREE, path)
    assert f"key path {path!r}" in str(err.value)
    for w in words:
        assert w in str(err.value)


def test_a_vehicle_edited_through_key_paths_is_validated_like_its_file():
    base = load_vehicle("tractor_semitrailer_4x2")
    edited = load_vehicle(
        "tractor_semitrailer_4x2",
        {"units[trailer].payload[cargo].cg[2]": 2.0, "couplings[0].lash_deg": 1.5},
    )
    assert edited.unit("trailer").payload[0].cg[2] == 2.0
    assert edited.couplings[0].lash_deg == 1.5
    assert base.unit("trailer").payload[0].cg[2] == 2.39
    with pytest.raises(
        SpecError, match=r"semitrailer_curtainsider.yaml: chassis: GJ: must be positive"
    ):
        load_vehicle("tractor_semitrailer_4x2", {"units[trailer].chassis.GJ": -1.0})
    with pytest.raises(SpecError, match=r"tractor_semitrailer_4x2.yaml: key path"):
        load_vehicle("tractor_semitrailer_4x2", {"units[dolly].chassis.GJ": 1.0})


# --------------------------------------------------------------------------- study files


def _study(tmp_path: Path, **changes) -> Path:
    data = {
        "schema_version": 1,
        "name": "quick",
        "vehicle": "tractor_semitrailer_4x2",
        "manoeuvres": ["pulse_steer"],
        "parameters": [
            {"path": "units[trailer].payload[cargo].cg[2]", "values": [2.0, 2.2, 2.4]},
            {"path": "couplings[0].lash_deg", "range": {"start": 0.0, "stop": 1.0, "num": 2}},
        ],
        "outputs": [{"name": "ay", "kind": "channel", "channel": "trailer.chassis.cg.ay"}],
    } | changes
    path = tmp_path / "study.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path


def test_the_shipped_studies_load():
    assert {"srt_ra_4x2", "payload_monte_carlo_4x2"} <= set(shipped_studies())
    for name in shipped_studies():
        study = load_study(name)
        assert len(points(study)) >= 20


def test_a_bad_key_path_names_the_study_file_and_the_path(tmp_path):
    path = _study(
        tmp_path,
        parameters=[
            {"path": "units[trailer].payload[cargo].cg[2]", "values": [2.0]},
            {"path": "units[trailer].chasis.GJ", "values": [1e6]},
        ],
    )
    with pytest.raises(SpecError) as err:
        load_study(path)
    text = str(err.value)
    assert text.startswith(f"{path}: parameters[1].path: units[trailer].chasis.GJ")
    assert "no key 'chasis'" in text
    res = CliRunner().invoke(cli.app, ["study", str(path), "-o", str(tmp_path / "out")])
    assert res.exit_code == 2
    assert f"{path}: parameters[1].path: units[trailer].chasis.GJ" in res.output
    assert not (tmp_path / "out").exists()


def test_a_misspelt_last_key_is_refused_by_the_files_schema(tmp_path):
    path = _study(
        tmp_path, parameters=[{"path": "units[trailer].chassis.gj", "values": [1e6, 2e6]}]
    )
    expected = (
        r"parameters\[0\].path: units\[trailer\].chassis.gj: .*chassis.gj: unknown key; "
        r"keys here are: kind, length, EI_vertical, EI_lateral, GJ"
    )
    with pytest.raises(SpecError, match=expected):
        load_study(path)


@pytest.mark.parametrize(
    ("changes", "words"),
    [
        ({"parameters": [{"path": "couplings[0].lash_deg"}]}, "exactly one of values, range"),
        (
            {
                "parameters": [
                    {"path": "x", "distribution": {"kind": "uniform", "low": 0, "high": 1}}
                ]
            },
            "use sampling latin_hypercube or monte_carlo",
        ),
        ({"sampling": {"kind": "monte_carlo", "draws": 4, "seed": 1}}, "needs a parameter with"),
        ({"sampling": {"kind": "list"}}, "their lists have [2, 3] values"),
        ({"manoeuvres": []}, "outputs ay are read from a run: give manoeuvres"),
        ({"outputs": [{"name": "status", "kind": "srt"}]}, "status: a column name taken twice"),
        ({"sampling": {"kind": "grid", "seed": 3}}, "sampling.seed: unknown key"),
        ({"parameters": [{"path": "a[", "values": [1]}]}, "'a[' is not a key"),
        ({"vehicle": "no_such_truck"}, "no shipped vehicle of that name"),
    ],
)
def test_a_study_file_is_strict(tmp_path, changes, words):
    with pytest.raises(SpecError) as err:
        load_study(_study(tmp_path, **changes))
    assert str(err.value).startswith(str(tmp_path / "study.yaml"))
    assert words in str(err.value)


# ------------------------------------------------------------------------------ sampling


def test_a_grid_is_the_product_and_a_list_goes_side_by_side(tmp_path):
    grid = points(load_study(_study(tmp_path)))
    cg, lash = "units[trailer].payload[cargo].cg[2]", "couplings[0].lash_deg"
    assert [(p[cg], p[lash]) for p in grid] == [(a, b) for a in (2.0, 2.2, 2.4) for b in (0.0, 1.0)]
    listed = _study(
        tmp_path,
        sampling={"kind": "list"},
        parameters=[
            {"path": cg, "values": [2.0, 2.2, 2.4]},
            {
                "path": "units[trailer].chassis.GJ",
                "range": {"start": 1e5, "stop": 1e7, "num": 3, "spacing": "log"},
            },
        ],
    )
    got = [tuple(p.values()) for p in points(load_study(listed))]
    assert got == [(2.0, pytest.approx(1e5)), (2.2, pytest.approx(1e6)), (2.4, pytest.approx(1e7))]


def _drawn(tmp_path, kind, seed, draws=50):
    path = _study(
        tmp_path,
        sampling={"kind": kind, "draws": draws, "seed": seed},
        parameters=[
            {
                "path": "units[trailer].payload[cargo].cg[2]",
                "distribution": {"kind": "uniform", "low": 2.0, "high": 2.5},
            },
            {
                "path": "units[trailer].payload[cargo].mass",
                "distribution": {"kind": "normal", "mean": 25800.0, "std": 1000.0},
            },
            {
                "path": "units[trailer].axles[axle1].tyre.file",
                "distribution": {"kind": "choice", "values": TYRES},
            },
            {"path": "couplings[0].lash_deg", "values": [0.0, 1.0]},
        ],
    )
    study = load_study(path)
    return pd.DataFrame(points(study))


@pytest.mark.parametrize("kind", ["latin_hypercube", "monte_carlo"])
def test_draws_are_reproducible_from_the_seed(tmp_path, kind):
    a, b, c = (_drawn(tmp_path, kind, s) for s in (7, 7, 8))
    pd.testing.assert_frame_equal(a, b, check_exact=True)
    assert not a.equals(c)
    assert len(a) == 100  # 50 draws crossed with 2 lash values
    assert set(a["units[trailer].axles[axle1].tyre.file"]) == set(TYRES)
    cg = a["units[trailer].payload[cargo].cg[2]"]
    assert cg.between(2.0, 2.5).all()


def test_a_latin_hypercube_draws_each_stratum_once(tmp_path):
    a = _drawn(tmp_path, "latin_hypercube", 3, draws=40)
    a = a[a["couplings[0].lash_deg"] == 0.0]
    strata = np.floor((a["units[trailer].payload[cargo].cg[2]"] - 2.0) / 0.5 * 40).astype(int)
    assert sorted(strata) == list(range(40))
    # the normal's strata are its quantiles: the mean of 40 stratified draws is far closer to
    # the mean than plain Monte Carlo's standard error σ/√40 ≈ 0.16 σ
    assert abs(a["units[trailer].payload[cargo].mass"].mean() - 25800.0) < 0.05 * 1000.0


# ----------------------------------------------------------------------- ids and summary


def test_run_ids_are_the_hash_of_the_resolved_inputs(tmp_path):
    specs = run_specs(load_study(_study(tmp_path)))
    again = run_specs(load_study(_study(tmp_path)))
    assert [s.run_id for s in specs] == [s.run_id for s in again]
    assert len({s.run_id for s in specs}) == len(specs) == 6
    moved = _study(
        tmp_path,
        parameters=[
            {"path": "units[trailer].payload[cargo].cg[2]", "values": [2.0, 2.2, 2.41]},
            {"path": "couplings[0].lash_deg", "range": {"start": 0.0, "stop": 1.0, "num": 2}},
        ],
    )
    other = run_specs(load_study(moved))
    same = {s.run_id for s in specs} & {s.run_id for s in other}
    assert len(same) == 4  # the 2.41 m runs are new, the others the same runs


def test_the_summary_is_rebuilt_from_the_run_files(tmp_path):
    specs = run_specs(load_study(_study(tmp_path)))
    for k, s in enumerate(specs[:5]):
        row = {
            "run_id": s.run_id,
            "status": "success" if k else "diverged",
            "message": "",
            "wall_s": 0.1 * k,
            **s.parameters,
            "ay": math.nan if k == 0 else 1.0 / 3.0 + k,
        }
        write_run(tmp_path, row, {"pid": 1})
    table = write_summary(tmp_path, specs)
    assert list(table.columns) == [
        "run_id",
        "status",
        "message",
        "wall_s",
        "manoeuvre",
        "units[trailer].payload[cargo].cg[2]",
        "couplings[0].lash_deg",
        "ay",
    ]
    assert list(table["run_id"]) == [s.run_id for s in specs[:5]]  # the sixth is missing
    back = pd.read_parquet(tmp_path / SUMMARY)
    pd.testing.assert_frame_equal(back, table, check_exact=True)
    assert math.isnan(back["ay"][0]) and back["ay"][2] == 1.0 / 3.0 + 2
    assert read_run(tmp_path / RUNS / f"{specs[1].run_id}.json")["wall_s"] == 0.1
    assert len(summary(tmp_path, specs)) == 5


def test_study_plot_needs_a_study_folder(tmp_path):
    res = CliRunner().invoke(cli.app, ["study-plot", str(tmp_path)])
    assert res.exit_code == 2 and f"no {RECORD}" in res.output


def test_standardised_regression_coefficients_of_a_linear_output():
    a, b = np.meshgrid(np.linspace(0.0, 1.0, 7), np.linspace(0.0, 10.0, 5))
    table = pd.DataFrame({"a": a.ravel(), "b": b.ravel()})
    table["y"] = 3.0 * table["a"] - 0.1 * table["b"]
    src = standardised_regression(table, ["a", "b"], "y")
    # exactly linear on a grid (a and b uncorrelated): SRC_j = β_j σ_j / σ_y, and their
    # squares sum to R² = 1
    sy = table["y"].std(ddof=0)
    assert src["a"] == pytest.approx(3.0 * table["a"].std(ddof=0) / sy, rel=1e-9)
    assert src["b"] == pytest.approx(-0.1 * table["b"].std(ddof=0) / sy, rel=1e-9)
    assert src["a"] ** 2 + src["b"] ** 2 == pytest.approx(1.0, rel=1e-12)


def test_a_folder_holding_another_study_is_refused_before_any_run(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / RECORD).write_text('{"name": "other", "run_ids": ["abc"]}', encoding="utf-8")
    res = CliRunner().invoke(cli.app, ["study", str(_study(tmp_path)), "-o", str(out)])
    assert res.exit_code == 2
    assert "holds the runs of another study (other, 1 runs)" in res.output
    res = CliRunner().invoke(cli.app, ["study", str(_study(tmp_path)), "-o", str(tmp_path / "new"),
                                       "--resume"])  # fmt: skip
    assert res.exit_code == 2 and "no study to resume here" in res.output
