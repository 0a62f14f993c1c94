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
