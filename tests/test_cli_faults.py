"""The command line's faults: outputs checked before a run, a bad step refused, files written
with the umask's mode and never left half-written, an unexpected failure reported in one line
with its traceback logged, SIGTERM leaving no temporary file."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest
from typer.testing import CliRunner

import truckdyn.cli as cli
from truckdyn.io.files import OutputError, check_writable, write_atomic

RUN = ["run", "tractor_semitrailer_4x2", "pulse_steer"]


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--dt", "0"], r"--dt: expected a positive time step in s, got 0\.0"),
        (["--dt", "nan"], r"--dt: expected a positive time step in s, got nan"),
        (["--dt", "-0.004"], r"--dt: expected a positive time step in s, got -0\.004"),
    ],
)
def test_a_bad_step_is_refused(tmp_path, extra, message):
    res = CliRunner().invoke(cli.app, [*RUN, "-o", str(tmp_path / "r.parquet"), *extra])
    assert res.exit_code == 2
    assert __import__("re").search(message, res.output)


def test_outputs_are_checked_before_the_run(tmp_path):
    (tmp_path / "afile").write_text("x")
    cases = {
        str(tmp_path): "is a folder; give a file name",
        str(tmp_path / "afile" / "r.parquet"): "afile is a file, not a folder",
        str(tmp_path / "r.csv"): "the results file is Parquet, its name ends in .parquet",
    }
    for output, message in cases.items():
        res = CliRunner().invoke(cli.app, [*RUN, "-o", output])
        assert res.exit_code == 2 and message in res.output, output
    assert sorted(p.name for p in tmp_path.iterdir()) == ["afile"]  # nothing ran or wrote


def test_a_folder_that_is_not_writable_is_named(tmp_path, monkeypatch):
    """(As root every folder is writable, so the permission check is made to say no.)"""
    monkeypatch.setattr(os, "access", lambda path, mode: False)
    with pytest.raises(OutputError, match=r"the folder .* is not writable"):
        check_writable(tmp_path / "new" / "r.parquet")


def test_files_get_the_umask_mode_and_no_temporary_file_survives(tmp_path):
    old = os.umask(0o027)
    try:
        path = write_atomic(tmp_path / "a.txt", lambda tmp: tmp.write_text("ok"))
    finally:
        os.umask(old)
    assert path.stat().st_mode & 0o777 == 0o640

    def fail(tmp):
        tmp.write_text("half")
        raise RuntimeError("disk full")

    with pytest.raises(RuntimeError):
        write_atomic(tmp_path / "b.txt", fail)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt"]


def test_sigterm_during_a_write_leaves_no_temporary_file(tmp_path):
    code = (
        "import os, signal, sys\n"
        "from pathlib import Path\n"
        "import truckdyn.cli as cli\n"
        "from truckdyn.io.files import write_atomic\n"
        "signal.signal(signal.SIGTERM, cli._terminate)\n"
        "def write(tmp):\n"
        "    tmp.write_text('half')\n"
        "    os.kill(os.getpid(), signal.SIGTERM)\n"
        f"write_atomic(Path({str(tmp_path / 'r.json')!r}), write)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 128 + 15
    assert list(tmp_path.iterdir()) == []


def test_an_unexpected_failure_is_one_line_and_a_log(monkeypatch, capsys):
    def broken():
        raise RuntimeError("something deep")

    monkeypatch.setattr(cli, "app", broken)
    with pytest.raises(SystemExit) as stop:
        cli.main()
    assert stop.value.code == 1
    err = capsys.readouterr().err.splitlines()
    assert err[0] == "error: unexpected failure: RuntimeError: something deep"
    log = err[1].rsplit(" ", 1)[1]
    assert err[1].startswith("please report it") and "something deep" in open(log).read()


def test_sigkill_during_a_write_keeps_the_old_file_whole(tmp_path):
    """SIGKILL cannot be caught: the half-written temporary file beside the results stays
    (hidden, named .NAME.*), but the results file keeps its old content, never partial."""
    target = tmp_path / "r.json"
    target.write_text("old results")
    code = (
        "import os, signal\n"
        "from pathlib import Path\n"
        "from truckdyn.io.files import write_atomic\n"
        "def write(tmp):\n"
        "    tmp.write_text('half')\n"
        "    os.kill(os.getpid(), signal.SIGKILL)\n"
        f"write_atomic(Path({str(target)!r}), write)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == -9
    assert target.read_text() == "old results"
    assert next(p.name for p in tmp_path.iterdir() if p != target).startswith(".r.json.")


FLATBED = cli.shipped_chassis("flatbed")


def test_chassis_solve_with_springs_too_weak_for_the_load_fails_with_the_reason(tmp_path):
    """Spring tables that reach 1 kN at 0.1 m under 60 kN axle loads: the solve
    extrapolates them to hundreds of metres of compression. Exit 1 naming each support,
    no summary printed as if it had worked."""
    case = tmp_path / "weak.yaml"
    case.write_text(FLATBED.read_text().replace("kz: 5.73e5", "kz: [[0.0, 0.0], [0.1, 1000.0]]"))
    res = CliRunner().invoke(cli.app, ["chassis", "solve", str(case)])
    assert res.exit_code == 1, res.output
    lines = res.output.splitlines()
    assert len(lines) == 3 and "largest vertical deflection" not in res.output
    assert lines[0].startswith(f"error: {case}: supports[1] (x = 7.92 m) kz: its spring gives 1000")
    assert "the spring is too weak for the load" in lines[0]


def test_chassis_solve_checks_its_outputs_before_solving(tmp_path, monkeypatch):
    import truckdyn.chassis.case as case

    monkeypatch.setattr(case, "load_case", lambda path: pytest.fail("solved before checking"))
    for option in ("--json", "--plot"):
        res = CliRunner().invoke(cli.app, ["chassis", "solve", str(FLATBED), option, str(tmp_path)])
        assert res.exit_code == 2 and "is a folder; give a file name" in res.output


def test_a_solve_that_fails_after_validation_is_one_line_naming_the_vehicle(
    monkeypatch, capsys, tmp_path
):
    """No static equilibrium (made to fail here: every valid vehicle has one): one line
    with the vehicle file and the reason, exit 1, for run and vehicle info alike."""
    import truckdyn.assemble.vehicle as vehicle

    def no_equilibrium(*args, **kwargs):
        raise RuntimeError("static equilibrium not found: joint accelerations at rest still 3")

    monkeypatch.setattr(vehicle, "static_equilibrium", no_equilibrium)
    for argv in (
        [*RUN, "-o", str(tmp_path / "r.parquet")],
        ["vehicle", "info", "tractor_semitrailer_4x2"],
    ):
        monkeypatch.setattr(sys, "argv", ["truckdyn", *argv])
        with pytest.raises(SystemExit) as stop:
            cli.main()
        assert stop.value.code == 1
        err = capsys.readouterr().err.splitlines()
        assert len(err) == 1 and err[0].startswith("error: ") and "please report" not in err[0]
        assert "tractor_semitrailer_4x2.yaml: static equilibrium not found" in err[0]


def test_allow_turns_a_named_check_off_with_a_warning(tmp_path):
    """A drive axle on 30 kN/m springs would sag 1.8 m under its load: refused by the
    suspension_load check (file and axle named); --allow suspension_load accepts it with a
    warning; an unknown check name lists the names."""
    import shutil

    from truckdyn.describe.vehicle import shipped_vehicle

    vehicles = shutil.copytree(shipped_vehicle("x").parent, tmp_path / "vehicles")
    module = vehicles / "modules" / "drive_axle.yaml"
    module.write_text(module.read_text().replace("rate: 3.2e5}", "rate: 3.0e4}"))
    vehicle = str(vehicles / "tractor_semitrailer_4x2.yaml")
    res = CliRunner().invoke(cli.app, ["vehicle", "check", vehicle])
    assert res.exit_code == 2
    assert (
        f"error: {vehicle}: units[0].axles[1].suspension.spring (tractor.drive): a spring of "
        "30000 N/m carries its static load of" in res.output
    )
    assert "sags at most 1 m (0.5 Hz)" in res.output
    res = CliRunner().invoke(cli.app, ["--allow", "suspension_load", "vehicle", "check", vehicle])
    assert res.exit_code == 0, res.output
    assert "warning: plausibility check 'suspension_load' is off (--allow)" in res.output
    res = CliRunner().invoke(cli.app, ["--allow", "nonsense", "vehicle", "check", vehicle])
    assert res.exit_code == 2 and "no plausibility check 'nonsense'; the checks are mass," in (
        res.output
    )
    res = CliRunner().invoke(cli.app, ["vehicle", "check", vehicle])
    assert res.exit_code == 2  # the check is back on after the command
