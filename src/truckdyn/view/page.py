"""The view of a run as one HTML file: the vehicle of ``RunInfo.geometry`` posed from the
``BODY.pose.*`` channels, the beam chassis deformed from ``UNIT.frame.stationK.*``, the road
and course, and a plot strip of a few channels, animated in the browser (docs/view.md).

Everything is inside the file (three.js, its licence, the data: float32 arrays in base64), and
its content security policy forbids every fetch, so it opens offline and reads nothing else.
The animation samples are the results' own, every k-th so as to be at most ``rate_hz``
(default :data:`DEFAULT_RATE_HZ`); the plot strip keeps every sample.
"""

from __future__ import annotations

import base64
import html
import json
import re
from collections.abc import Iterable
from importlib import resources
from pathlib import Path

import numpy as np

from truckdyn.io.files import write_atomic
from truckdyn.io.result import GEOMETRY_FORMAT, POSE, STATION, Result, missing_channel_message

DEFAULT_RATE_HZ = 50.0
"""Hz, the largest animation rate written (the output rate when it is lower)."""


class ViewError(ValueError):
    """A result that cannot be viewed: what it lacks, and how to get it."""


def _assets() -> resources.abc.Traversable:
    return resources.files("truckdyn.view") / "assets"


def three_script() -> str:
    """three.js (the vendored ES module) as a classic script defining ``window.THREE``: its
    closing ``export{a as B, …}`` becomes the returned namespace of a strict function."""
    text = (_assets() / "three.module.min.js").read_text(encoding="utf-8")
    at = text.rindex("export{")
    names = text[at + len("export{") : text.index("}", at)].split(",")
    pairs = [n.split(" as ") if " as " in n else [n, n] for n in (s.strip() for s in names)]
    body = ",".join(f"{public}:{local}" for local, public in pairs)
    script = f'window.THREE=(function(){{"use strict";{text[:at]}return{{{body}}};}})();'
    return script.replace("</script", "<\\/script")


def _packed(values: np.ndarray) -> str:
    """float32, little-endian, base64."""
    return base64.b64encode(np.ascontiguousarray(values, dtype="<f4").tobytes()).decode()


def default_channels(result: Result) -> list[str]:
    """The plot strip's channels when none are chosen: the steering-wheel angle, the lead and
    last units' lateral acceleration, the last unit's roll, its frame twist or articulation."""
    units = [u["name"] for u in result.info.geometry.get("units", [])]
    first, last = (units[0], units[-1]) if units else ("", "")
    wanted = [
        "driver.steering_wheel_angle",
        f"{first}.chassis.cg.ay",
        f"{last}.chassis.cg.ay",
        f"{last}.chassis.cg.roll",
        f"{last}.frame.twist",
        f"{last}.articulation",
    ]
    return list(dict.fromkeys(n for n in wanted if n in result))[:5]


def _check(result: Result, source: str) -> dict:
    g = result.info.geometry
    bodies = g.get("bodies", [])
    missing = [b["name"] for b in bodies if f"{b['name']}.pose.x" not in result]
    if not bodies or missing:
        raise ViewError(
            f"{source}: no body poses to draw (RunInfo.geometry and the BODY.pose.x … channels "
            f"{'are missing' if not bodies else 'of ' + ', '.join(missing[:3])}); the file was "
            "written without them (by an older truckdyn or another tool): run the simulation "
            "again with this truckdyn (`truckdyn run VEHICLE MANOEUVRE -o FILE.parquet`)"
        )
    if g.get("format") != GEOMETRY_FORMAT:
        raise ViewError(
            f"{source}: geometry format {g.get('format')!r} is not {GEOMETRY_FORMAT}, the one "
            "this truckdyn draws"
        )
    return g


def page_data(result: Result, channels: Iterable[str] | None = None,
              rate_hz: float = DEFAULT_RATE_HZ, source: str = "the result") -> dict:  # fmt: skip
    """What the page reads (JSON): the geometry, the animation samples and the plot strip."""
    g = _check(result, source)
    t = result.time
    names = default_channels(result) if channels is None else list(channels)
    for name in names:
        if name not in result or name == "time":
            raise ViewError(missing_channel_message(name, result.channels, source))
    period = float(np.median(np.diff(t))) if t.size > 1 else 1.0
    keep = np.arange(0, t.size, max(1, round(1.0 / (rate_hz * period))))
    if keep[-1] != t.size - 1:
        keep = np.append(keep, t.size - 1)
    bodies = [b["name"] for b in g["bodies"]]
    poses = np.stack([[result[f"{b}.pose.{q}"][keep] for q in POSE] for b in bodies])
    beams = []
    for beam in g["beams"]:
        n = len(beam["stations"])
        cols = [[result[f"{beam['unit']}.frame.station{k}.{q}"][keep] for q in STATION]
                for k in range(n)]  # fmt: skip
        beams.append(_packed(np.transpose(np.array(cols), (2, 0, 1))))
    swa = "driver.steering_wheel_angle"
    steer = result[swa] if swa in result else np.zeros_like(t)
    return {
        "geometry": g,
        "title": " · ".join(v for v in result.info.names.values()) or "truckdyn run",
        "status": result.info.message,
        "frames": int(keep.size),
        "time": _packed(t[keep]),
        "poses": _packed(np.transpose(poses, (2, 0, 1))),  # frame, body, quantity
        "beams": beams,  # frame, station, quantity
        "fz": _packed(np.stack([result[w["fz"]][keep] for w in g["wheels"]], axis=1)),
        "steering": _packed(steer[keep]),
        "plot": {
            "time": _packed(t),
            "names": names,
            "units": [result.unit(n) for n in names],
            "values": [_packed(result[n]) for n in names],
        },
    }


def render(data: dict) -> str:
    """The HTML page of :func:`page_data`'s ``data``."""
    assets = _assets()
    template = (assets / "view.html").read_text(encoding="utf-8")
    text = json.dumps(data, separators=(",", ":")).replace("</", "<\\/")
    parts = {
        "TITLE": html.escape(data["title"]),
        "CSS": (assets / "view.css").read_text(encoding="utf-8"),
        "LICENCE": html.escape((assets / "LICENSE-three.txt").read_text(encoding="utf-8")),
        "THREE": three_script(),
        "DATA": text,
        "APP": (assets / "view.js").read_text(encoding="utf-8"),
    }
    return re.sub(r"@@(\w+)@@", lambda m: parts[m.group(1)], template)


def write_view(result: Result | str | Path, path: str | Path, *,
               channels: Iterable[str] | None = None,
               rate_hz: float = DEFAULT_RATE_HZ) -> Path:  # fmt: skip
    """Writes the view of ``result`` (a :class:`Result` or a results file) to ``path``
    (atomically); ``channels`` for the plot strip (default :func:`default_channels`)."""
    source = "the result"
    if not isinstance(result, Result):
        source = str(result)
        result = Result.read_parquet(result)
    page = render(page_data(result, channels, rate_hz, source))
    return write_atomic(path, lambda tmp: Path(tmp).write_text(page, encoding="utf-8"))
