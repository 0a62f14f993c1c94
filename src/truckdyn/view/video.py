"""A video of a view (MP4 or GIF by the suffix): the page opened in a headless Chromium
(:mod:`.browser`), one screenshot per frame at times ``speed / fps`` apart from the start to
the end of the run, encoded by ffmpeg (``apt-get install ffmpeg``)."""

from __future__ import annotations

import math
import shutil
import subprocess
from pathlib import Path

from truckdyn.io.files import write_atomic

from .browser import Browser, BrowserError

FORMATS = {
    ".mp4": ["-c:v", "libx264", "-pix_fmt", "yuv420p", "-movflags", "+faststart"],
    ".gif": ["-filter_complex", "split[a][b];[a]palettegen[p];[b][p]paletteuse", "-f", "gif"],
}


def frame_count(start: float, end: float, fps: float, speed: float) -> int:
    """Frames of a video of ``start``..``end`` s of run time at ``fps`` frames per second of
    video, ``speed`` s of run per s of video: both ends included."""
    return math.floor((end - start) * fps / speed + 1e-9) + 1


def write_video(page: str | Path, path: str | Path, *, fps: float = 25.0, speed: float = 1.0,
                camera: str = "chase", exaggeration: float = 1.0, width: int = 1280,
                height: int = 720) -> tuple[Path, int]:  # fmt: skip
    """Writes the video of the view ``page`` (an HTML file of :func:`~.page.write_view`) to
    ``path`` (.mp4 or .gif, atomically); returns the path and the frame count."""
    path = Path(path)
    codec = FORMATS.get(path.suffix.lower())
    if codec is None:
        raise BrowserError(f"{path}: a video is .mp4 or .gif")
    ffmpeg = shutil.which("ffmpeg")
    if ffmpeg is None:
        raise BrowserError("no ffmpeg found: install it (`apt-get install -y ffmpeg`)")
    with Browser(width, height) as browser:
        browser.open(page)
        scene = "window.truckdynScene"
        start, end = browser.evaluate(f"[{scene}.start, {scene}.end]")
        browser.evaluate(f"{scene}.setCamera({camera!r}); {scene}.setExaggeration({exaggeration})")
        n = frame_count(start, end, fps, speed)

        def encode(tmp: Path) -> None:
            cmd = [ffmpeg, "-loglevel", "error", "-y", "-f", "image2pipe", "-framerate",
                   f"{fps:g}", "-c:v", "png", "-i", "-", *codec, str(tmp)]  # fmt: skip
            with subprocess.Popen(cmd, stdin=subprocess.PIPE, stderr=subprocess.PIPE) as enc:
                for k in range(n):
                    browser.evaluate(f"{scene}.seek({min(end, start + k * speed / fps)!r})")
                    enc.stdin.write(browser.screenshot())
                enc.stdin.close()
                if enc.wait() != 0:
                    raise BrowserError(f"ffmpeg failed: {enc.stderr.read().decode().strip()}")

        if browser.errors:
            raise BrowserError(f"{page}: the page reported errors: {'; '.join(browser.errors)}")
        write_atomic(path, lambda tmp: encode(Path(tmp)))
    return path, n
