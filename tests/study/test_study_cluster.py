"""Studies on a real Dask cluster (a LocalCluster of 2 single-threaded worker processes):
the table equals the runs made one by one, bit for bit; a worker killed mid-study costs only
its runs; an interrupted driver resumes with only the missing runs; a diverging run is a
row. Slow (a cluster, tens of runs): ``make test-slow``."""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from typer.testing import CliRunner

pytestmark = pytest.mark.slow

CG = "units[trailer].payload[cargo].cg[2]"
LASH = "couplings[0].lash_deg"


@pytest.fixture(scope="module")
def client():
    from distributed import Client, LocalCluster

    with (
        LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
        ) as cluster,
        Client(cluster) as c,
    ):
        yield c


@pytest.fixture(scope="module")
def short(tmp_path_factory) -> Path:
    """The first 2 s of the shipped 60 km/h lane change (the steering starts at 1.3 s)."""
    from truckdyn.describe.manoeuvre import manoeuvres_dir

    path = tmp_path_factory.mktemp("man") / "short_lane_change.yaml"
    path.write_text(
        yaml.safe_dump(
            {
                "schema_version": 1,
                "name": "short_lane_change",
                "include": str(manoeuvres_dir() / "double_lane_change_60kmh.yaml"),
                "duration": 2.0,
            }
        ),
        encoding="utf-8",
    )
    return path


def _study(folder: Path, short: Path, cg: list, lash: list, **changes) -> Path:
    data = {
        "schema_version": 1,
        "name": "cluster_test",
        "vehicle": "tractor_semitrailer_4x2",
        "chassis": "rigid",
        "manoeuvres": [str(short)],
        "parameters": [{"path": CG, "values": cg}, {"path": LASH, "values": lash}],
        "outputs": [
            {"name": "ay_peak", "kind": "channel", "channel": "trailer.chassis.cg.ay"},
            {"name": "roll_final", "kind": "channel", "channel": "trailer.chassis.cg.roll",
             "stat": "final"},
            {"name": "ra", "kind": "rearward_amplification"},
        ],
    } | changes  # fmt: skip
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "study.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path


def _files(folder: Path) -> dict[str, tuple[int, bytes]]:
    return {
        p.stem: (p.stat().st_mtime_ns, p.read_bytes()) for p in (folder / "runs").glob("*.json")
    }


def _running(dask_worker) -> int:
    states = ("executing", "cancelled", "long-running")
    return sum(ts.state in states for ts in dask_worker.state.tasks.values())


def _settle(client) -> None:
    """Wait until no worker runs a task (a cancelled run still ends and writes its file)."""
    for _ in range(600):
        if not any(client.run(_running).values()):
            return
        time.sleep(0.1)
    raise AssertionError("tasks still running after 60 s")


def test_a_study_equals_its_runs_made_one_by_one(client, short, tmp_path):
    import truckdyn

    path = _study(tmp_path, short, [2.0, 2.1, 2.2, 2.3, 2.4], [0.0, 0.5, 1.0, 1.5])
    table = truckdyn.run_study(path, tmp_path / "out", client=client)
    assert len(table) == 20 and (table["status"] == "success").all()
    man = truckdyn.load_manoeuvre(short)
    for _, row in table.iterrows():
        vehicle = truckdyn.load_vehicle("tractor_semitrailer_4x2", {CG: row[CG], LASH: row[LASH]})
        r = truckdyn.simulate(truckdyn.build(vehicle, chassis="rigid"), man)
        ay = r["trailer.chassis.cg.ay"]
        assert row["ay_peak"] == np.abs(ay).max()  # bitwise: same inputs, same code
        assert row["roll_final"] == r["trailer.chassis.cg.roll"][-1]
        assert row["ra"] == np.abs(ay).max() / np.abs(r["tractor.chassis.cg.ay"]).max()
    back = pd.read_parquet(tmp_path / "out" / "summary.parquet")
    pd.testing.assert_frame_equal(back, table, check_exact=True)


def test_a_killed_worker_costs_only_its_runs(client, short, tmp_path):
    import truckdyn

    path = _study(tmp_path, short, [2.05, 2.15, 2.25, 2.35, 2.45], [0.1, 0.6, 1.1, 1.6])
    pids = client.run(os.getpid)
    killed: dict = {}

    def kill_one(p) -> None:
        if p.done == 4 and not killed:
            busy = {a: keys for a, keys in client.processing().items() if keys and a in pids}
            address, keys = next(iter(busy.items()))
            killed.update(pid=pids[address], runs={k.removeprefix("truckdyn-run-") for k in keys})
            os.kill(pids[address], signal.SIGKILL)

    table = truckdyn.run_study(path, tmp_path / "out", client=client, progress=kill_one)
    assert killed["runs"], "the killed worker held no run"
    assert len(table) == 20 and table["run_id"].is_unique
    assert (table["status"] == "success").all(), table[["status", "message"]]
    makers = {}
    for f in (tmp_path / "out" / "runs").glob("*.json"):
        import json

        makers[f.stem] = json.loads(f.read_text())["worker"]["pid"]
    assert len(makers) == 20
    for run in killed["runs"]:  # the runs it held were made again, by another process
        assert makers[run] != killed["pid"]
    print(
        f"\nworker {killed['pid']} killed holding {len(killed['runs'])} run(s); 20 runs, each "
        f"once: {sum(v == killed['pid'] for v in makers.values())} by the killed worker before, "
        f"{sum(v != killed['pid'] for v in makers.values())} by the others"
    )


def test_an_interrupted_study_resumes_with_only_the_missing_runs(client, short, tmp_path):
    import truckdyn

    path = _study(tmp_path, short, [2.02, 2.12, 2.22, 2.32, 2.42], [0.2, 0.7, 1.2, 1.7])
    out = tmp_path / "out"

    def interrupt(p) -> None:
        if p.done == 6:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        truckdyn.run_study(path, out, client=client, progress=interrupt)
    _settle(client)
    before = _files(out)
    assert 6 <= len(before) < 20
    seen = []
    table = truckdyn.run_study(path, out, client=client, resume=True, progress=seen.append)
    after = _files(out)
    assert len(table) == 20 and (table["status"] == "success").all()
    assert set(after) == set(table["run_id"])
    assert all(after[k] == before[k] for k in before)  # untouched: not made again
    assert len(seen) == 20 - len(before)  # one call per run made
    assert seen[0].done == len(before) + 1 and seen[-1].left == 0


def test_a_run_that_kills_its_workers_ends_as_a_lost_row(client, short, tmp_path):
    from distributed.diagnostics.plugin import SchedulerPlugin

    import truckdyn
    from truckdyn.study.runs import run_specs

    path = _study(tmp_path, short, [2.03, 2.13], [0.3])
    victim = f"truckdyn-run-{run_specs(truckdyn.load_study(path))[1].run_id}"
    scheduler = client.cluster.scheduler  # in this process: its plugins see every transition
    kills = []

    class KillWhoeverTakesIt(SchedulerPlugin):
        """Kill the worker the victim run is given to, as an out-of-memory kill would."""

        name = "kill-whoever-takes-it"

        def transition(self, key, start, finish, *args, **kwargs) -> None:
            if key == victim and finish == "processing":
                worker = scheduler.tasks[key].processing_on
                os.kill(worker.pid, signal.SIGKILL)
                kills.append(worker.pid)

    plugin = KillWhoeverTakesIt()
    scheduler.allowed_failures = 1  # a run may see one worker die with it, not two
    scheduler.add_plugin(plugin)
    try:
        table = truckdyn.run_study(path, tmp_path / "out", client=client)
    finally:
        scheduler.remove_plugin(name=plugin.name)
        scheduler.allowed_failures = 3
    status = dict(zip(table["run_id"], table["status"], strict=True))
    lost = victim.removeprefix("truckdyn-run-")
    assert status.pop(lost) == "lost" and list(status.values()) == ["success"]
    assert len(kills) == 2
    message = table.set_index("run_id").loc[lost, "message"]
    assert "killed the workers that took it" in message
    client.wait_for_workers(2)


def test_a_diverging_or_refused_run_is_a_row(client, short, tmp_path):
    import truckdyn

    path = _study(
        tmp_path,
        short,
        [2.2],
        [0.5],
        parameters=[
            {"path": CG, "values": [2.2]},
            # a fifth wheel 3e4 times the shipped roll stiffness: the explicit step at 4 ms
            # cannot follow it (its roll period is below the step) and the state blows up;
            # a negative stiffness is refused by the vehicle file's schema
            {"path": "couplings[0].roll_stiffness", "values": [3.55e6, 1e11, -1.0]},
        ],
        keep_results=True,
    )
    table = truckdyn.run_study(path, tmp_path / "out", client=client)
    status = dict(zip(table["couplings[0].roll_stiffness"], table["status"], strict=True))
    assert status == {3.55e6: "success", 1e11: "diverged", -1.0: "invalid"}
    bad = table.set_index("couplings[0].roll_stiffness")
    assert "diverged at" in bad.loc[1e11, "message"] and np.isnan(bad.loc[1e11, "ay_peak"])
    assert "roll_stiffness" in bad.loc[-1.0, "message"]
    assert np.isfinite(bad.loc[3.55e6, "ay_peak"])
    kept = truckdyn.Result.read_parquet(
        tmp_path / "out" / "results" / f"{bad.loc[3.55e6, 'run_id']}.parquet"
    )
    assert np.abs(kept["trailer.chassis.cg.ay"]).max() == bad.loc[3.55e6, "ay_peak"]


def test_the_shipped_study_runs_from_the_command_line(client, tmp_path):
    from truckdyn import cli

    out = tmp_path / "srt"
    address = client.scheduler.address
    res = CliRunner().invoke(
        cli.app, ["study", "srt_ra_4x2", "-o", str(out), "--scheduler", address]
    )
    assert res.exit_code == 0, res.output
    assert "27 runs: 27 success" in res.output
    table = pd.read_parquet(out / "summary.parquet")
    # SRT falls as the payload rises and rises with the trailer's torsional rigidity
    mean = table.groupby(CG)["srt_g"].mean()
    assert mean.is_monotonic_decreasing
    assert table.groupby("units[trailer].chassis.GJ")["srt_g"].mean().is_monotonic_increasing
    res = CliRunner().invoke(cli.app, ["study-plot", str(out)])
    assert res.exit_code == 0, res.output
    assert (out / "figures" / "tornado.png").is_file()
    assert len(list((out / "figures").glob("contour_*.png"))) == 3
