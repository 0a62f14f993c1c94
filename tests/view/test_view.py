"""The 3-D view: the page holds what the run recorded, a real browser (headless Chromium from
the system's packages) draws it with no network and no console errors, the vehicle moves
between two times, the video has its frames, and a results file without poses is refused."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import truckdyn
from truckdyn.io.result import POSE, Result, RunInfo
from truckdyn.view import ViewError, write_view
from truckdyn.view.browser import INSTALL, Browser, find_chromium
from truckdyn.view.page import page_data, three_script
from truckdyn.view.video import frame_count, write_video

SHOTS = Path(__file__).resolve().parents[2] / "results" / "view-test"


@pytest.fixture(scope="module")
def run():
    """3 s of the 60 km/h double lane change, beam chassis (the first steer at 1.4 s)."""
    vm = truckdyn.build(truckdyn.load_vehicle("tractor_semitrailer_4x2"), chassis="beam")
    man = truckdyn.load_manoeuvre("double_lane_change_60kmh")
    return truckdyn.simulate(vm, man.model_copy(update={"duration": 3.0}))


def _browser_or_skip():
    if find_chromium() is None:
        message = f"no Chromium: install it (`{INSTALL}`) to run the browser tests"
        if os.environ.get("TRUCKDYN_REQUIRE_BROWSER"):
            pytest.fail(message + " (TRUCKDYN_REQUIRE_BROWSER is set: CI needs them)")
        pytest.skip(message)


def test_the_run_records_every_body_and_the_beam_stations(run):
    g = run.info.geometry
    names = [b["name"] for b in g["bodies"]]
    assert len(names) == 21 and "trailer.frame" in names and "tractor.cabin" in names
    for b in names:
        q = np.stack([run[f"{b}.pose.{c}"] for c in POSE[3:]])
        assert np.allclose(np.linalg.norm(q, axis=0), 1.0, atol=1e-9), b
    # the pose of the trailer's frame body and its recorded chassis point agree: the CG
    # sensor is fixed to that body, so its distance to the body's origin never changes
    origin = np.stack([run[f"trailer.frame.pose.{c}"] for c in "xyz"], axis=1)
    cg = np.stack([run[f"trailer.chassis.cg.{c}"] for c in "xyz"], axis=1)
    gap = np.linalg.norm(cg - origin, axis=1)
    assert np.ptp(gap) < 1e-9
    # the beam's twist at its ends is the recorded front-minus-rear twist
    beam = next(b for b in g["beams"] if b["unit"] == "trailer")
    last = len(beam["stations"]) - 1
    twist = run["trailer.frame.station0.twist"] - run[f"trailer.frame.station{last}.twist"]
    assert np.allclose(twist, run["trailer.frame.twist"], atol=1e-12)
    assert beam["stations"][0] == 0.0 and beam["stations"][-1] == 13.6
    assert max(np.diff(beam["stations"])) <= 1.0


def test_the_geometry_survives_the_file(run, tmp_path):
    back = Result.read_parquet(run.write_parquet(tmp_path / "r.parquet"))
    assert back.info.geometry == json.loads(json.dumps(run.info.geometry))


def test_a_result_without_poses_is_refused_with_what_to_do(run, tmp_path):
    bare = Result(run.time, {"driver.steering_wheel_angle": run["driver.steering_wheel_angle"]},
                  {"driver.steering_wheel_angle": "rad"}, RunInfo())  # fmt: skip
    path = bare.write_parquet(tmp_path / "old.parquet")
    with pytest.raises(ViewError, match=r"old\.parquet: no body poses.*truckdyn run"):
        write_view(path, tmp_path / "old.html")
    from typer.testing import CliRunner

    from truckdyn.cli import app

    res = CliRunner().invoke(app, ["view", str(path), "-o", str(tmp_path / "old.html")])
    assert res.exit_code == 2 and "no body poses" in res.output
    assert not (tmp_path / "old.html").exists()


def test_the_page_is_self_contained(run, tmp_path):
    page = write_view(run, tmp_path / "run.html").read_text(encoding="utf-8")
    assert "default-src 'none'" in page  # the page may fetch nothing
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", page)
    assert "Copyright © 2010-2024 three.js authors" in page
    assert three_script().startswith("window.THREE=(function(){")
    data = page_data(run)
    assert data["frames"] == 151  # 3 s at 50 Hz from the 250 Hz output, both ends
    with pytest.raises(ViewError, match="close matches"):
        page_data(run, channels=["trailer.chasis.cg.ay"])


@pytest.mark.slow
def test_the_browser_draws_the_run_offline_and_the_vehicle_moves(run, tmp_path):
    _browser_or_skip()
    page = write_view(run, tmp_path / "run.html")
    SHOTS.mkdir(parents=True, exist_ok=True)
    with Browser(1000, 700) as b:
        b.open(page)
        scene = b.evaluate(
            "({n: truckdynScene.bodies, names: truckdynScene.bodyNames, "
            "frames: truckdynScene.frames, errors: truckdynScene.errors})"
        )
        assert scene["n"] == len(run.info.geometry["bodies"]) == 21
        assert scene["frames"] == 151 and scene["errors"] == []
        b.evaluate("truckdynScene.setCamera('top'); truckdynScene.seek(0.5)")
        first = b.screenshot()
        x0 = b.evaluate("truckdynScene.worldPosition('tractor.frame')")[0]
        b.evaluate("truckdynScene.seek(2.5)")
        second = b.screenshot()
        x1 = b.evaluate("truckdynScene.worldPosition('tractor.frame')")[0]
        for name in ("chase", "side", "rear"):
            b.evaluate(f"truckdynScene.setCamera('{name}'); truckdynScene.setExaggeration(5)")
        (SHOTS / "t0.5.png").write_bytes(first)
        (SHOTS / "t2.5.png").write_bytes(second)
        (SHOTS / "rear_x5.png").write_bytes(b.screenshot())
        assert b.errors == []
        assert all(u.startswith("file://") for u in b.requests), b.requests
    # 2 s at 60 km/h: the tractor moved 33 m, and the picture changed with it
    assert x1 - x0 == pytest.approx(np.interp(2.5, run.time, run["tractor.frame.pose.x"])
                                    - np.interp(0.5, run.time, run["tractor.frame.pose.x"]),
                                    abs=1e-3)  # fmt: skip
    assert x1 - x0 > 30.0
    assert _changed_fraction(first, second) > 0.01


def _changed_fraction(a: bytes, b: bytes) -> float:
    from io import BytesIO

    from PIL import Image

    pa = np.asarray(Image.open(BytesIO(a)).convert("RGB"), dtype=int)
    pb = np.asarray(Image.open(BytesIO(b)).convert("RGB"), dtype=int)
    return float(np.mean(np.abs(pa - pb).sum(axis=2) > 30))


@pytest.mark.slow
def test_the_video_has_a_frame_per_step_of_the_run(run, tmp_path):
    _browser_or_skip()
    if shutil.which("ffprobe") is None:
        if os.environ.get("TRUCKDYN_REQUIRE_BROWSER"):
            pytest.fail("no ffmpeg: `apt-get install -y ffmpeg` (CI needs it)")
        pytest.skip("no ffmpeg: install it (`apt-get install -y ffmpeg`) to test the video")
    page = write_view(run, tmp_path / "run.html")
    path, n = write_video(page, tmp_path / "run.mp4", fps=5.0, width=480, height=320)
    assert n == frame_count(0.0, 3.0, 5.0, 1.0) == 16
    probe = subprocess.run(
        ["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
         "stream=nb_read_frames", "-of", "csv=p=0", str(path)],
        capture_output=True, text=True, check=True,
    )  # fmt: skip
    assert int(probe.stdout.strip()) == 16
