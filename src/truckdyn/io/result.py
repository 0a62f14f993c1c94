"""The result of a run: time histories of named channels with units, and run metadata.

A :class:`Result` holds ``time`` (s, strictly increasing) and channels with dotted, stable,
lowercase names (``tractor.cabin.front_centre.ay``, ``semitrailer.axle2.left.fz``,
``tractor.chassis.cg.yaw_rate``), each with a unit string (``m/s^2``, ``N``, ``rad/s``; ``1``
for a dimensionless channel). Values are float64, SI, ISO 8855 axes. A run that stopped
early (divergence, rollover) keeps every sample up to the stop; its :class:`RunInfo` says
why (``status``, ``message``).

Files:

* Parquet (:meth:`Result.write_parquet`, :meth:`Result.read_parquet`): one float64 column
  per channel after ``time``; units and run metadata as JSON in the schema metadata under
  the key ``truckdyn.result`` (``{"format": 1, "units": {...}, "info": {...}}``), and each
  column's unit also in its field metadata (key ``unit``) for other tools. Round trips are
  bit-exact.
* CSV (:meth:`Result.write_csv`): one header line whose cells are ``name [unit]``
  (``time [s],tractor.chassis.cg.ay [m/s^2],...``), then one row per sample with every value
  written so that it reads back exactly. CSV carries no run metadata: keep the Parquet file.

Both are written atomically (a temporary file beside the target, then ``os.replace``).
"""

from __future__ import annotations

import difflib
import hashlib
import json
import re
from collections.abc import Iterable, Mapping
from dataclasses import asdict, dataclass, field
from fnmatch import fnmatch
from importlib import metadata
from pathlib import Path
from typing import Any

import numpy as np

from truckdyn.io.files import write_atomic

FORMAT = 1
METADATA_KEY = b"truckdyn.result"
_SEGMENT = r"[a-z][a-z0-9_]*"
_NAME = re.compile(rf"^{_SEGMENT}(?:\.{_SEGMENT})+$")


POSE = ("x", "y", "z", "qw", "qx", "qy", "qz")
"""The quantities of a body's pose channels ``BODY.pose.Q``: world position of the body's
origin [m], its rotation body → world as a unit quaternion (w first; the sign kept continuous
from sample to sample)."""
STATION = ("w", "v", "twist")
"""The quantities of a beam chassis station ``UNIT.frame.stationK.Q``: vertical and lateral
deflection [m], twist [rad], relative to the floating frame."""
GEOMETRY_FORMAT = 1
"""The version of ``RunInfo.geometry`` (what a view draws)."""


class ResultError(ValueError):
    """A result that cannot be built or a results file that cannot be read."""


class ChannelError(KeyError):
    """A channel that is not in the result; the message lists close matches."""

    def __str__(self) -> str:
        return str(self.args[0])


def check_channel_name(name: object) -> str:
    """``name`` if it is a valid channel name, else a :class:`ResultError` saying why.

    A channel name is two or more dot-separated segments, each a lowercase letter followed
    by lowercase letters, digits or underscores (``semitrailer.axle2.left.fz``); ``time`` is
    reserved for the time base.
    """
    if not isinstance(name, str):
        raise ResultError(f"channel name must be a string, got {name!r}")
    if _NAME.match(name):
        return name
    if name == "time":
        raise ResultError("'time' is the time base, not a channel")
    bad = [s for s in name.split(".") if not re.fullmatch(_SEGMENT, s)]
    if "." not in name:
        why = "needs two or more dot-separated segments (unit.part.quantity)"
    else:
        why = f"segment {bad[0]!r} is not a lowercase letter followed by [a-z0-9_]"
    raise ResultError(f"bad channel name {name!r}: {why}")


CHANNEL_MEANINGS: tuple[tuple[str, str], ...] = (
    (
        "*.articulation",
        "yaw of this (towed) unit minus the towing unit's, ψ_towed − ψ_towing: "
        "negative in a steady left turn",
    ),
    (
        "*.ltr",
        "load transfer ratio (Fz_right − Fz_left) / (Fz_right + Fz_left): positive in a left turn",
    ),
    ("*.left.fx", "tyre force, ISO-W (x along the wheel, y left, z up), summed over twins"),
    ("*.right.fx", "tyre force, ISO-W (x along the wheel, y left, z up), summed over twins"),
    ("*.left.fy", "tyre force, ISO-W (x along the wheel, y left, z up), summed over twins"),
    ("*.right.fy", "tyre force, ISO-W (x along the wheel, y left, z up), summed over twins"),
    ("*.suspension", "spring compression from the static design position, positive in bump"),
    ("*.chassis.cg.roll", "ZYX roll angle, positive right side down (ISO 8855)"),
    ("driver.steering_wheel_angle", "positive turns left"),
)
"""(glob pattern, meaning) of the channels whose sign is not plain from the name (first match)."""


def channel_meaning(name: str) -> str | None:
    """The sign convention of channel ``name`` from :data:`CHANNEL_MEANINGS`, if it has one."""
    return next((text for pattern, text in CHANNEL_MEANINGS if fnmatch(name, pattern)), None)


def close_matches(name: str, names: Iterable[str], n: int = 5) -> list[str]:
    """Names among ``names`` that look like ``name`` (difflib), best first."""
    return difflib.get_close_matches(name, list(names), n=n, cutoff=0.6)


def missing_channel_message(name: str, names: Iterable[str], where: str = "the result") -> str:
    """``no channel 'x' in the result; close matches: a, b`` (or how many there are)."""
    names = list(names)
    near = close_matches(name, names)
    hint = (
        f"close matches: {', '.join(near)}"
        if near
        else f"{len(names)} channels, none close (list them with `truckdyn channels FILE`)"
    )
    return f"no channel {name!r} in {where}; {hint}"


def file_sha256(path: str | Path) -> str:
    """SHA-256 (hex) of a file's bytes."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _version() -> str:
    return metadata.version("truckdyn")


@dataclass(frozen=True)
class RunInfo:
    """Run metadata: what produced a result and how the run ended.

    ``status`` is a short word (``success`` when the run reached its end time; otherwise
    what stopped it, e.g. ``diverged``, ``rollover``) and ``message`` says it in words;
    ``solver`` holds the solver settings (JSON-serialisable: step, method, tolerances);
    ``inputs`` maps each input file (vehicle, manoeuvre, road …) to the SHA-256 of its bytes;
    ``names`` what ran, by name (``{"vehicle": …, "manoeuvre": …}`` for a simulation, with
    ``"road"`` when the road is named) and ``descriptions`` the same inputs' description
    texts (those given); ``geometry`` what a 3-D view of the run draws besides the
    channels (the bodies of the tree, the shapes on them from the vehicle file, the beam
    chassis' stations, the road and the course; docs/channels.md), empty when not recorded.
    """

    status: str = "success"
    message: str = ""
    solver: dict[str, Any] = field(default_factory=dict)
    inputs: dict[str, str] = field(default_factory=dict)
    names: dict[str, str] = field(default_factory=dict)
    descriptions: dict[str, str] = field(default_factory=dict)
    geometry: dict[str, Any] = field(default_factory=dict)
    truckdyn_version: str = field(default_factory=_version)

    @classmethod
    def from_files(cls, files: Iterable[str | Path], **kwargs: Any) -> RunInfo:
        """Run metadata whose ``inputs`` hash the given files' contents (in that order)."""
        return cls(inputs={str(p): file_sha256(p) for p in files}, **kwargs)

    @property
    def input_hash(self) -> str:
        """One SHA-256 over the input files' content hashes, in order ('' without inputs):
        equal whenever the same contents went in, whatever the files are called."""
        if not self.inputs:
            return ""
        return hashlib.sha256("\n".join(self.inputs.values()).encode()).hexdigest()

    @property
    def success(self) -> bool:
        """Whether the run reached its end."""
        return self.status == "success"

    def to_dict(self) -> dict[str, Any]:
        """The metadata as plain JSON types (with ``input_hash``)."""
        return {**asdict(self), "input_hash": self.input_hash}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> RunInfo:
        """The inverse of :meth:`to_dict` (``input_hash`` is derived, not read)."""
        keys = {
            "status",
            "message",
            "solver",
            "inputs",
            "names",
            "descriptions",
            "geometry",
            "truckdyn_version",
        }
        return cls(**{k: data[k] for k in keys if k in data})


def _frozen(values: Any, n: int | None, what: str) -> np.ndarray:
    """A read-only float64 copy of ``values`` (a read-only float64 array is shared, so that
    derived results do not copy every channel)."""
    shared = (
        isinstance(values, np.ndarray) and values.dtype == np.float64 and not values.flags.writeable
    )
    a = values if shared else np.array(values, dtype=np.float64)
    if a.ndim != 1:
        raise ResultError(f"{what}: expected a 1-D array, got shape {a.shape}")
    if n is not None and a.size != n:
        raise ResultError(f"{what}: expected {n} samples (as many as time), got {a.size}")
    a.flags.writeable = False
    return a


class Result:
    """Time histories of named channels with units, and the run's metadata.

    ``r["tractor.chassis.cg.ay"]`` is a channel's values (``r["time"]`` the time base),
    ``r.channels`` the names in order, ``r.unit(name)`` a unit, ``r.info`` the
    :class:`RunInfo`. Arrays are read-only; :meth:`with_channels` makes a changed copy.
    """

    def __init__(
        self,
        time: Any,
        channels: Mapping[str, Any],
        units: Mapping[str, str],
        info: RunInfo | None = None,
    ) -> None:
        self.time = _frozen(time, None, "time")
        if self.time.size == 0:
            raise ResultError("time: expected at least one sample")
        if not np.all(np.isfinite(self.time)):
            raise ResultError("time: every sample must be finite")
        steps = np.diff(self.time)
        if np.any(steps <= 0.0):
            i = int(np.argmax(steps <= 0.0))
            raise ResultError(
                f"time must increase strictly: sample {i + 1} "
                f"({float(self.time[i + 1])!r} s) follows {float(self.time[i])!r} s"
            )
        extra = sorted(set(units) - set(channels))
        if extra:
            raise ResultError(f"units given for unknown channel(s): {', '.join(extra)}")
        self._data: dict[str, np.ndarray] = {}
        self._units: dict[str, str] = {}
        for name, values in channels.items():
            check_channel_name(name)
            if name not in units:
                raise ResultError(f"channel {name!r}: no unit given")
            unit = units[name]
            if not isinstance(unit, str) or not unit.strip():
                raise ResultError(
                    f"channel {name!r}: unit must be a non-empty string "
                    f"('1' if dimensionless), got {unit!r}"
                )
            self._data[name] = _frozen(values, self.time.size, f"channel {name!r}")
            self._units[name] = unit
        self.info = info if info is not None else RunInfo()

    # -- access ---------------------------------------------------------------------------
    @property
    def channels(self) -> tuple[str, ...]:
        """Channel names, in order (``time`` is not among them)."""
        return tuple(self._data)

    @property
    def units(self) -> dict[str, str]:
        """Unit of every channel (a copy)."""
        return dict(self._units)

    def unit(self, name: str) -> str:
        """Unit of a channel (``s`` for ``time``)."""
        if name == "time":
            return "s"
        self._check(name)
        return self._units[name]

    def __getitem__(self, name: str) -> np.ndarray:
        if name == "time":
            return self.time
        self._check(name)
        return self._data[name]

    def __contains__(self, name: object) -> bool:
        return name == "time" or name in self._data

    def _check(self, name: str) -> None:
        if name not in self._data:
            raise ChannelError(missing_channel_message(name, self._data))

    def __repr__(self) -> str:
        return (
            f"Result({self.time.size} samples, {self.time[0]:g}..{self.time[-1]:g} s, "
            f"{len(self._data)} channels, status {self.info.status!r})"
        )

    def with_channels(
        self, values: Mapping[str, Any], units: Mapping[str, str] | None = None
    ) -> Result:
        """A copy with some channels' values replaced or channels added (new ones need a
        unit in ``units``; a unit given for an existing channel replaces its unit)."""
        units = dict(units or {})
        new_units = {**self._units, **units}
        return Result(self.time, {**self._data, **values}, new_units, self.info)

    def to_pandas(self):
        """A ``pandas.DataFrame`` indexed by ``time``; ``df.attrs`` holds ``units`` and
        ``info`` (the metadata as a dict)."""
        import pandas as pd

        df = pd.DataFrame(self._data, index=pd.Index(self.time, name="time"))
        df.attrs["units"] = self.units
        df.attrs["info"] = self.info.to_dict()
        return df

    # -- plots ----------------------------------------------------------------------------
    def plot(
        self, channels: str | Iterable[str], *, title: str = "", path: str | Path | None = None
    ):
        """One panel per channel against time (Matplotlib); returns the figure, and also
        writes it (PNG/SVG by suffix, atomically) when ``path`` is given."""
        import matplotlib.pyplot as plt

        names = [channels] if isinstance(channels, str) else list(channels)
        if not names:
            raise ResultError("plot: no channels given")
        for name in names:
            self._check(name)
        fig, axes = plt.subplots(
            len(names),
            1,
            sharex=True,
            squeeze=False,
            figsize=(9.0, 1.2 + 1.9 * len(names)),
            constrained_layout=True,
        )
        for ax, name in zip(axes[:, 0], names, strict=True):
            ax.plot(self.time, self._data[name], lw=1.4)
            ax.set_title(name, loc="left", fontsize=9)
            ax.set_ylabel(f"[{self._units[name]}]")
            ax.grid(True, alpha=0.3)
        axes[-1, 0].set_xlabel("time [s]")
        axes[-1, 0].set_xlim(self.time[0], self.time[-1])
        if title:
            fig.suptitle(title)
        if path is not None:
            save_figure(fig, path)
        return fig

    # -- files ----------------------------------------------------------------------------
    def write_parquet(self, path: str | Path) -> Path:
        """Write the result as Parquet (units and metadata in the schema), atomically."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        fields = [pa.field("time", pa.float64(), nullable=False, metadata={b"unit": b"s"})]
        fields += [
            pa.field(n, pa.float64(), nullable=False, metadata={b"unit": u.encode()})
            for n, u in self._units.items()
        ]
        meta = {"format": FORMAT, "units": self._units, "info": self.info.to_dict()}
        try:
            text = json.dumps(meta, default=_plain)
        except TypeError as err:
            raise ResultError(f"run metadata must be JSON-serialisable: {err}") from None
        schema = pa.schema(fields, metadata={METADATA_KEY: text.encode()})
        table = pa.Table.from_arrays([self.time, *self._data.values()], schema=schema)
        return write_atomic(path, lambda tmp: pq.write_table(table, tmp))

    @classmethod
    def read_parquet(cls, path: str | Path) -> Result:
        """Read a file written by :meth:`write_parquet`; a :class:`ResultError` naming the
        file if it is missing, not Parquet or not a truckdyn result."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        path = Path(path)
        if not path.is_file():
            raise ResultError(f"{path}: no such file")
        try:
            table = pq.read_table(path)
        except (pa.ArrowException, OSError) as err:
            raise ResultError(f"{path}: not a readable Parquet file ({err})") from None
        raw = (table.schema.metadata or {}).get(METADATA_KEY)
        if raw is None:
            raise ResultError(
                f"{path}: not a truckdyn result (no {METADATA_KEY.decode()!r} schema metadata)"
            )
        meta = json.loads(raw)
        if meta.get("format") != FORMAT:
            raise ResultError(
                f"{path}: result format {meta.get('format')!r} is not "
                f"{FORMAT}, the one this truckdyn reads"
            )
        names = table.column_names
        if not names or names[0] != "time":
            raise ResultError(f"{path}: the first column must be 'time'")
        data = {n: table.column(n).to_numpy() for n in names[1:]}
        try:
            return cls(
                table.column("time").to_numpy(),
                data,
                meta["units"],
                RunInfo.from_dict(meta["info"]),
            )
        except ResultError as err:
            raise ResultError(f"{path}: {err}") from None

    def write_csv(self, path: str | Path, channels: Iterable[str] | None = None) -> Path:
        """Write ``time`` and the channels (all, or those named) as CSV with a
        ``name [unit]`` header, atomically. Values read back exactly."""
        import pandas as pd

        names = list(self._data) if channels is None else list(channels)
        for name in names:
            self._check(name)
        df = pd.DataFrame(
            {"time [s]": self.time, **{f"{n} [{self._units[n]}]": self._data[n] for n in names}}
        )
        return write_atomic(path, lambda tmp: df.to_csv(tmp, index=False, na_rep="nan"))


def _plain(value: Any) -> Any:
    """NumPy scalars and arrays as plain JSON types (for solver settings)."""
    if isinstance(value, np.generic | np.ndarray):
        return value.tolist()
    raise TypeError(f"{type(value).__name__} {value!r} is not JSON-serialisable")


def save_figure(fig, path: str | Path, dpi: int = 130) -> Path:
    """Save a Matplotlib figure atomically, in the format its suffix names (png, svg, pdf)."""
    fmt = Path(path).suffix.lstrip(".") or "png"
    return write_atomic(path, lambda tmp: fig.savefig(tmp, format=fmt, dpi=dpi))
