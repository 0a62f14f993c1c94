"""Study files (``schema_version: 1``): many runs of one vehicle with some of its values (or
its manoeuvre's) varied, and the numbers to keep from each run.

A study names a base ``vehicle`` and ``manoeuvres`` (shipped names, or paths relative to the
study file), the ``parameters`` to vary — each a key path into the vehicle or manoeuvre file
(:mod:`truckdyn.describe.keypaths`: ``units[trailer].payload[0].cg[2]``) with its values (a
list, a range) or a distribution —, how they are combined (``sampling``: a full grid, lists
side by side, a Latin hypercube or Monte Carlo draws from a seed), and the ``outputs`` of a
run (a channel's summary, rearward amplification, load transfer, lift-off, offtracking, the
static rollover threshold, a steady turn, a PBS measure). Every run of a study is every
manoeuvre at every point of its parameters. Running one is :mod:`truckdyn.study`'s; this
module only reads and checks the file.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, PrivateAttr, model_validator

from truckdyn.describe.files import SchemaVersion, SpecError
from truckdyn.describe.keypaths import parse
from truckdyn.describe.manoeuvre import find_manoeuvre, load_manoeuvre
from truckdyn.describe.tree import Spec, kinds, validate_tree
from truckdyn.describe.vehicle import find_vehicle, load_vehicle

Number = float
Positive = Annotated[Number, Field(gt=0)]
Value = int | float | str  # int first: an integer stays one (a count of segments)
Name = Annotated[str, Field(pattern=r"^[A-Za-z][A-Za-z0-9_]*$")]

#: columns of every summary row; no parameter or output may take these names
RESERVED = ("run_id", "status", "message", "wall_s", "manoeuvre")


def _key_path(path: str) -> str:
    parse(path)  # a KeyPathError (a ValueError) names what is wrong
    return path


KeyPath = Annotated[str, Field(min_length=1)]


# ------------------------------------------------------------------- parameter values


class Range(Spec):
    """``num`` values from ``start`` to ``stop`` (both included), evenly spaced, or evenly
    spaced in their logarithm (``spacing: log``, for stiffnesses spanning decades)."""

    start: Number
    stop: Number
    num: Annotated[int, Field(ge=2, le=10000)]
    spacing: Literal["linear", "log"] = "linear"

    @model_validator(mode="after")
    def _log_positive(self) -> Range:
        if self.spacing == "log" and not (self.start > 0 and self.stop > 0):
            raise ValueError("spacing log needs a positive start and stop")
        return self


class Uniform(Spec):
    """Uniform between ``low`` and ``high``."""

    kind: Literal["uniform"]
    low: Number
    high: Number

    @model_validator(mode="after")
    def _ordered(self) -> Uniform:
        if not self.low < self.high:
            raise ValueError(f"low ({self.low:g}) must be below high ({self.high:g})")
        return self


class Normal(Spec):
    """Normal (Gaussian) of ``mean`` and standard deviation ``std``."""

    kind: Literal["normal"]
    mean: Number
    std: Positive


class Triangular(Spec):
    """Triangular from ``low`` to ``high``, most likely at ``mode``."""

    kind: Literal["triangular"]
    low: Number
    mode: Number
    high: Number

    @model_validator(mode="after")
    def _ordered(self) -> Triangular:
        if not (self.low <= self.mode <= self.high and self.low < self.high):
            raise ValueError("expected low <= mode <= high and low < high")
        return self


class Choice(Spec):
    """One of ``values``, each equally likely (tyre files, gear ratios)."""

    kind: Literal["choice"]
    values: Annotated[list[Value], Field(min_length=1)]


DISTRIBUTIONS, Distribution = kinds(Uniform, Normal, Triangular, Choice)


class Parameter(Spec):
    """A value varied over the study: ``path`` into the ``file`` (the vehicle or the
    manoeuvre) and exactly one of ``values``, ``range`` or ``distribution``. Its summary
    column is the path (``manoeuvre:PATH`` for the manoeuvre's)."""

    path: Annotated[KeyPath, Field(description="key path: units[trailer].chassis.GJ")]
    file: Literal["vehicle", "manoeuvre"] = "vehicle"
    values: Annotated[list[Value], Field(min_length=1)] | None = None
    range: Range | None = None
    distribution: Distribution | None = None

    @model_validator(mode="after")
    def _one_source(self) -> Parameter:
        _key_path(self.path)
        given = [k for k in ("values", "range", "distribution") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError(
                "give exactly one of values, range or distribution"
                + (f" (got {', '.join(given)})" if given else "")
            )
        return self

    @property
    def column(self) -> str:
        """The parameter's column in the summary table."""
        return self.path if self.file == "vehicle" else f"manoeuvre:{self.path}"

    def sample_value(self) -> Value:
        """A value it takes, to check its path against the base file."""
        if self.values is not None:
            return self.values[0]
        if self.range is not None:
            return self.range.start
        d = self.distribution
        return {
            "uniform": lambda: 0.5 * (d.low + d.high),
            "normal": lambda: d.mean,
            "triangular": lambda: d.mode,
            "choice": lambda: d.values[0],
        }[d.kind]()


# ----------------------------------------------------------------------------- sampling


class Grid(Spec):
    """Every combination of the parameters' values (their product)."""

    kind: Literal["grid"]


class Lists(Spec):
    """The parameters' value lists side by side: run i takes every parameter's i-th value
    (the lists have one length)."""

    kind: Literal["list"]


class LatinHypercube(Spec):
    """``draws`` points of a Latin hypercube over the distributions (each parameter's range
    cut in ``draws`` equally likely strata, each stratum drawn once), from ``seed``.
    Parameters with values or a range are crossed with the draws."""

    kind: Literal["latin_hypercube"]
    draws: Annotated[int, Field(ge=1, le=1_000_000)]
    seed: Annotated[int, Field(ge=0)]


class MonteCarlo(Spec):
    """``draws`` independent draws of the distributions from ``seed``; parameters with values
    or a range are crossed with the draws."""

    kind: Literal["monte_carlo"]
    draws: Annotated[int, Field(ge=1, le=1_000_000)]
    seed: Annotated[int, Field(ge=0)]


SAMPLINGS, Sampling = kinds(Grid, Lists, LatinHypercube, MonteCarlo)


# ------------------------------------------------------------------------------ outputs


class _Output(Spec):
    name: Name


class ChannelOutput(_Output):
    """A summary of a result channel over the run: its largest magnitude (``abs_max``),
    ``max``, ``min``, ``mean``, ``rms`` or ``final`` value, in the channel's unit."""

    kind: Literal["channel"]
    channel: Annotated[str, Field(min_length=1)]
    stat: Literal["abs_max", "max", "min", "mean", "rms", "final"] = "abs_max"


class RearwardAmplificationOutput(_Output):
    """Rearward amplification: peak |a_y| of the last unit's CG ÷ that of the first unit's
    (time domain, as the PBS report)."""

    kind: Literal["rearward_amplification"]


class LoadTransferOutput(_Output):
    """Largest |LTR| over the run of ``unit`` (all its axles' loads summed), 1 at lift-off."""

    kind: Literal["ltr"]
    unit: Name


class LiftOffOutput(_Output):
    """When the first wheel lifts off [s] (NaN if none does)."""

    kind: Literal["lift_off"]


class OfftrackingOutput(_Output):
    """High-speed transient offtracking [m]: the last axle's overshoot of the first axle's
    final lateral offset."""

    kind: Literal["hsto"]


class SrtOutput(_Output):
    """Static rollover threshold [g] of the steady model (no time simulation)."""

    kind: Literal["srt"]


class SteadyOutput(_Output):
    """A steady turn at ``ay_g`` [g] (steady model): the largest chassis ``roll`` [rad] of
    ``unit``, its front-to-rear ``twist`` [rad], or its axles' largest ``ltr``."""

    kind: Literal["steady"]
    ay_g: Annotated[Number, Field(gt=0, lt=1)]
    unit: Name
    quantity: Literal["roll", "twist", "ltr"]


class PbsOutput(_Output):
    """A Performance-Based Standards measure of the PBS report (it runs its own shipped
    manoeuvres): ``srt`` [g], ``ra``, ``hsto`` [m], ``lssp`` [m] or ``ydc``."""

    kind: Literal["pbs"]
    measure: Literal["srt", "ra", "hsto", "lssp", "ydc"]


OUTPUTS, Output = kinds(
    ChannelOutput,
    RearwardAmplificationOutput,
    LoadTransferOutput,
    LiftOffOutput,
    OfftrackingOutput,
    SrtOutput,
    SteadyOutput,
    PbsOutput,
)

#: output kinds read from a time simulation of the study's manoeuvres
RUN_OUTPUTS = ("channel", "rearward_amplification", "ltr", "lift_off", "hsto")


class Study(Spec):
    """A study file (see the module docstring)."""

    schema_version: SchemaVersion
    name: Name
    description: str = ""
    vehicle: Annotated[str, Field(min_length=1)]
    chassis: Literal["rigid", "lumped", "beam"] | None = None
    manoeuvres: list[Annotated[str, Field(min_length=1)]] = Field(default_factory=list)
    dt: Annotated[Number, Field(gt=0, le=0.05)] | None = Field(None, description="s")
    parameters: Annotated[list[Parameter], Field(min_length=1)]
    sampling: Sampling = Grid(kind="grid")
    outputs: Annotated[list[Output], Field(min_length=1)]
    keep_results: bool = False
    _source: Path | None = PrivateAttr(None)

    @property
    def source(self) -> str:
        """The file this study was loaded from (for messages)."""
        return str(self._source) if self._source is not None else "(study)"

    @model_validator(mode="after")
    def _consistent(self) -> Study:
        needs_run = [o.name for o in self.outputs if o.kind in RUN_OUTPUTS]
        if needs_run and not self.manoeuvres:
            raise ValueError(f"outputs {', '.join(needs_run)} are read from a run: give manoeuvres")
        if any(p.file == "manoeuvre" for p in self.parameters) and not self.manoeuvres:
            raise ValueError("a parameter of file manoeuvre needs manoeuvres")
        columns = [p.column for p in self.parameters]
        names = [o.name for o in self.outputs]
        for what, items in (("parameter", columns), ("output", names)):
            twice = sorted({c for c in items if items.count(c) > 1})
            if twice:
                raise ValueError(f"{what} {', '.join(twice)} given twice")
        clash = sorted((set(columns) & set(names)) | (set(columns + names) & set(RESERVED)))
        if clash:
            raise ValueError(
                f"{', '.join(clash)}: a column name taken twice (summary columns are "
                f"{', '.join(RESERVED)}, the parameters' paths and the outputs' names)"
            )
        random = self.sampling.kind in ("latin_hypercube", "monte_carlo")
        drawn = [p.path for p in self.parameters if p.distribution is not None]
        if random and not drawn:
            raise ValueError(f"sampling {self.sampling.kind} needs a parameter with a distribution")
        if not random and drawn:
            raise ValueError(
                f"parameters {', '.join(drawn)} have a distribution: use sampling "
                "latin_hypercube or monte_carlo"
            )
        if self.sampling.kind == "list":
            lengths = {len(_listed(p)) for p in self.parameters}
            if len(lengths) > 1:
                raise ValueError(
                    f"sampling list takes the parameters' i-th values together, but their "
                    f"lists have {sorted(lengths)} values"
                )
        return self


def _listed(p: Parameter) -> list:
    return p.values if p.values is not None else [None] * p.range.num


# -------------------------------------------------------------------------------- files


def studies_dir() -> Path:
    """The folder of the study files shipped with truckdyn."""
    return Path(str(resources.files("truckdyn") / "data" / "studies"))


def shipped_studies() -> list[str]:
    """Names of the shipped studies."""
    return sorted(p.stem for p in studies_dir().glob("*.yaml"))


def find_study(name_or_path: str | Path) -> Path:
    """A study file given as a path, else as a shipped study's name (the error lists them)."""
    path = Path(name_or_path)
    if path.suffix in (".yaml", ".yml") or path.is_file():
        return path
    shipped = studies_dir() / f"{name_or_path}.yaml"
    if not shipped.is_file():
        raise SpecError(
            f"{name_or_path}: no such study file, and no shipped study of that name; "
            f"shipped studies are: {', '.join(shipped_studies())}"
        )
    return shipped


def _relative(name: str, study: Path, find) -> Path:
    """A file named in the study: a path relative to the study file, else a shipped name."""
    here = study.parent / name
    return here.resolve() if here.is_file() else find(name).resolve()


def load_study(name_or_path: str | Path) -> Study:
    """Read and validate a study file (a path or a shipped study's name); its vehicle and
    manoeuvres resolved to files, and every parameter's key path checked against them with
    a value it takes. A :class:`SpecError` names the study file and key path."""
    path = find_study(name_or_path)
    study = validate_tree(Study, path)
    try:
        vehicle = str(_relative(study.vehicle, path, find_vehicle))
        manoeuvres = [str(_relative(m, path, find_manoeuvre)) for m in study.manoeuvres]
    except SpecError as err:
        raise SpecError(f"{path}: {err}") from None
    study = study.model_copy(update={"vehicle": vehicle, "manoeuvres": manoeuvres})
    study._source = path
    for i, p in enumerate(study.parameters):
        edit = {p.path: p.sample_value()}
        try:
            if p.file == "vehicle":
                load_vehicle(vehicle, edit)
            else:
                for m in manoeuvres:
                    load_manoeuvre(m, edit)
        except SpecError as err:
            raise SpecError(
                f"{path}: parameters[{i}].path: {p.path}: in the {p.file} file: {err}"
            ) from None
    return study
