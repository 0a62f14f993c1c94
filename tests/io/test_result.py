"""Result: named channels with units, run metadata, Parquet/CSV files written atomically."""

from __future__ import annotations

import hashlib

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from truckdyn.io.result import ChannelError, Result, ResultError, RunInfo, check_channel_name

UNITS = {
    "tractor.chassis.cg.ay": "m/s^2",
    "semitrailer.axle2.left.fz": "N",
    "tractor.chassis.cg.yaw_rate": "rad/s",
    "tractor.cabin.front_centre.ay": "m/s^2",
}


def make_result(n: int = 501, seed: int = 0, **info) -> Result:
    rng = np.random.default_rng(seed)
    t = np.arange(n) * 1e-3
    data = {name: rng.normal(size=n) * 10.0 ** rng.integers(-8, 8) for name in UNITS}
    # awkward values that must survive bit for bit: a stopped run's NaN/inf, -0.0, subnormals
    data["tractor.chassis.cg.yaw_rate"][-3:] = [np.nan, np.inf, -np.inf]
    data["semitrailer.axle2.left.fz"][:3] = [-0.0, 5e-324, np.finfo(float).max]
    return Result(t, data, UNITS, RunInfo(**info) if info else None)


def bits(a: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.float64).view(np.uint64)


def test_named_access_units_and_metadata():
    r = make_result(status="rollover", message="all wheels of semitrailer off the ground")
    assert r.channels == tuple(UNITS)
    assert r["time"] is r.time and r.unit("time") == "s"
    assert r.unit("semitrailer.axle2.left.fz") == "N"
    assert "tractor.chassis.cg.ay" in r and "tractor.chassis.cg.ax" not in r
    assert r.info.status == "rollover" and not r.info.success
    assert make_result().info.success and make_result().info.truckdyn_version == "0.1.0"
    with pytest.raises(ValueError, match="read-only"):
        r["tractor.chassis.cg.ay"][0] = 1.0


def test_missing_channel_lists_close_matches():
    r = make_result()
    with pytest.raises(ChannelError) as err:
        r["tractor.chasis.cg.ay"]
    message = str(err.value)
    assert "no channel 'tractor.chasis.cg.ay'" in message
    assert "tractor.chassis.cg.ay" in message and "semitrailer" not in message
    with pytest.raises(KeyError, match="none close"):
        r.unit("dolly.axle1.right.fz_xyz_long")


@pytest.mark.parametrize(
    "name",
    [
        "tractor.chassis.cg.ay",
        "semitrailer.axle2.left.fz",
        "b_double.trailer_2.cg.yaw_rate",
        "driver.steering_wheel_angle",
    ],
)
def test_good_channel_names(name):
    assert check_channel_name(name) == name


@pytest.mark.parametrize(
    "name, why",
    [
        ("ay", "two or more"),
        ("time", "time base"),
        ("Tractor.cg.ay", "'Tractor'"),
        ("tractor..ay", "segment ''"),
        ("tractor.2axle.fz", "'2axle'"),
        ("tractor.cg.a y", "'a y'"),
        ("tractor.cg.ay.", "segment ''"),
    ],
)
def test_bad_channel_names(name, why):
    with pytest.raises(ResultError, match=why):
        check_channel_name(name)


def test_constructor_checks():
    t = np.arange(5.0)
    with pytest.raises(ResultError, match="expected 5 samples"):
        Result(t, {"a.b": np.zeros(4)}, {"a.b": "m"})
    with pytest.raises(ResultError, match=r"'a\.b': no unit"):
        Result(t, {"a.b": t}, {})
    with pytest.raises(ResultError, match="unknown channel"):
        Result(t, {"a.b": t}, {"a.b": "m", "a.c": "m"})
    with pytest.raises(ResultError, match="non-empty"):
        Result(t, {"a.b": t}, {"a.b": " "})
    with pytest.raises(ResultError, match=r"increase strictly: sample 3 \(2\.0 s\) follows 2\.0 s"):
        Result([0.0, 1.0, 2.0, 2.0, 3.0], {"a.b": t}, {"a.b": "m"})
    with pytest.raises(ResultError, match=r"bad channel name 'A\.b'"):
        Result(t, {"A.b": t}, {"A.b": "m"})


def test_parquet_round_trip_is_bit_exact(tmp_path):
    vehicle, manoeuvre = tmp_path / "v.yaml", tmp_path / "m.yaml"
    vehicle.write_text("units: []\n")
    manoeuvre.write_text("speed: 16.7\n")
    info = RunInfo.from_files(
        [vehicle, manoeuvre],
        status="diverged",
        message="non-finite state at t = 0.498 s",
        solver={"method": "semi_implicit_euler", "dt": 1e-3, "substeps": [1, 2]},
    )
    r = make_result()
    r = Result(r.time, {n: r[n] for n in r.channels}, r.units, info)
    path = r.write_parquet(tmp_path / "out" / "run.parquet")
    back = Result.read_parquet(path)
    assert back.channels == r.channels and back.units == r.units
    assert np.array_equal(bits(back.time), bits(r.time))
    for name in r.channels:
        assert np.array_equal(bits(back[name]), bits(r[name])), name
    assert back.info == info
    digests = [hashlib.sha256(p.read_bytes()).hexdigest() for p in (vehicle, manoeuvre)]
    assert back.info.inputs == dict(zip([str(vehicle), str(manoeuvre)], digests, strict=True))
    assert back.info.input_hash == hashlib.sha256("\n".join(digests).encode()).hexdigest()
    schema = pq.read_schema(path)
    assert schema.field("semitrailer.axle2.left.fz").metadata == {b"unit": b"N"}
    assert b"truckdyn.result" in schema.metadata


def test_solver_settings_as_numpy_values_or_unserialisable(tmp_path):
    r = make_result(n=20, solver={"dt": np.float64(1e-3), "gains": np.array([1.0, 2.0])})
    back = Result.read_parquet(r.write_parquet(tmp_path / "a.parquet"))
    assert back.info.solver == {"dt": 1e-3, "gains": [1.0, 2.0]}
    with pytest.raises(ResultError, match="JSON-serialisable: object"):
        make_result(n=20, solver={"callback": object()}).write_parquet(tmp_path / "b.parquet")
    assert not (tmp_path / "b.parquet").exists()


def test_input_hash_follows_contents_not_names(tmp_path):
    a, b = tmp_path / "a.yaml", tmp_path / "b.yaml"
    a.write_text("x: 1\n")
    b.write_text("x: 1\n")
    assert RunInfo.from_files([a]).input_hash == RunInfo.from_files([b]).input_hash
    b.write_text("x: 2\n")
    assert RunInfo.from_files([a]).input_hash != RunInfo.from_files([b]).input_hash
    assert RunInfo().input_hash == ""


def test_a_failed_write_keeps_the_old_file_and_leaves_no_partial_one(tmp_path, monkeypatch):
    path = tmp_path / "run.parquet"
    old = make_result(seed=1)
    old.write_parquet(path)
    before = path.read_bytes()
    real = pq.write_table

    def crash(table, where, **kw):
        real(table.slice(0, 10), where, **kw)  # part of the data reaches the disk …
        raise OSError("disk full")  # … then the write fails

    monkeypatch.setattr(pq, "write_table", crash)
    with pytest.raises(OSError, match="disk full"):
        make_result(seed=2).write_parquet(path)
    with pytest.raises(OSError, match="disk full"):
        make_result(seed=2).write_parquet(tmp_path / "new.parquet")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run.parquet"]
    assert path.read_bytes() == before
    monkeypatch.undo()
    assert np.array_equal(
        bits(Result.read_parquet(path)["tractor.chassis.cg.ay"]), bits(old["tractor.chassis.cg.ay"])
    )


def test_read_parquet_errors_name_the_file(tmp_path):
    with pytest.raises(ResultError, match=r"nope\.parquet: no such file"):
        Result.read_parquet(tmp_path / "nope.parquet")
    text = tmp_path / "text.parquet"
    text.write_text("time,a.b\n0,1\n")
    with pytest.raises(ResultError, match=r"text\.parquet: not a readable Parquet file"):
        Result.read_parquet(text)
    foreign = tmp_path / "foreign.parquet"
    pq.write_table(pa.table({"time": [0.0, 1.0], "a.b": [1.0, 2.0]}), foreign)
    with pytest.raises(ResultError, match=r"foreign\.parquet: not a truckdyn result"):
        Result.read_parquet(foreign)


def test_csv_has_units_in_the_header_and_reads_back_exactly(tmp_path):
    r = make_result(n=50)
    path = r.write_csv(tmp_path / "run.csv")
    header = path.read_text().splitlines()[0]
    assert header == (
        "time [s],tractor.chassis.cg.ay [m/s^2],semitrailer.axle2.left.fz [N],"
        "tractor.chassis.cg.yaw_rate [rad/s],tractor.cabin.front_centre.ay [m/s^2]"
    )
    rows = np.array(
        [[float(v) for v in line.split(",")] for line in path.read_text().splitlines()[1:]]
    )
    assert np.array_equal(bits(rows[:, 0]), bits(r.time))
    for k, name in enumerate(r.channels, start=1):
        assert np.array_equal(bits(rows[:, k]), bits(r[name])), name
    sub = r.write_csv(tmp_path / "sub.csv", channels=["tractor.chassis.cg.ay"])
    assert sub.read_text().splitlines()[0] == "time [s],tractor.chassis.cg.ay [m/s^2]"
    with pytest.raises(ChannelError, match="close matches"):
        r.write_csv(tmp_path / "bad.csv", channels=["tractor.chassis.cg.ayy"])


def test_to_pandas_and_with_channels():
    r = make_result(n=20)
    df = r.to_pandas()
    assert df.index.name == "time" and list(df.columns) == list(r.channels)
    assert np.array_equal(df["tractor.chassis.cg.ay"].to_numpy(), r["tractor.chassis.cg.ay"])
    assert df.attrs["units"] == r.units and df.attrs["info"]["status"] == "success"
    r2 = r.with_channels(
        {"tractor.chassis.cg.ay": np.ones(20), "tractor.chassis.cg.vx": np.full(20, 16.7)},
        units={"tractor.chassis.cg.vx": "m/s"},
    )
    assert r2.channels[-1] == "tractor.chassis.cg.vx" and r2.unit("tractor.chassis.cg.vx") == "m/s"
    assert np.all(r2["tractor.chassis.cg.ay"] == 1.0)
    assert not np.all(r["tractor.chassis.cg.ay"] == 1.0)
    with pytest.raises(ResultError, match="no unit"):
        r.with_channels({"tractor.chassis.cg.vz": np.zeros(20)})


def test_plot_one_panel_per_channel(tmp_path):
    t = np.linspace(0.0, 2.0, 201)
    r = Result(t, {n: np.sin(k * t) for k, n in enumerate(UNITS)}, UNITS)
    names = ["tractor.chassis.cg.ay", "semitrailer.axle2.left.fz"]
    fig = r.plot(names, title="lane change", path=tmp_path / "p.png")
    axes = fig.get_axes()
    assert [a.get_title(loc="left") for a in axes] == names
    assert [a.get_ylabel() for a in axes] == ["[m/s^2]", "[N]"]
    assert (tmp_path / "p.png").stat().st_size > 10_000
    assert len(r.plot("tractor.chassis.cg.ay").get_axes()) == 1
    with pytest.raises(ChannelError):
        r.plot(["tractor.chassis.cg.ayy"])
