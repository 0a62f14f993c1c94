"""The points of a study: every parameter's value at each run, from the study's sampling.

Values and ranges are lists; a grid takes their product, ``list`` takes them side by side.
Latin hypercube and Monte Carlo draw unit-interval points from the seed (scipy's
``LatinHypercube``; NumPy's PCG64 generator) and map them through each distribution's
inverse CDF, so the same seed gives the same points on any machine; parameters with values
are crossed with the draws.
"""

from __future__ import annotations

import itertools
import math

import numpy as np

from truckdyn.describe.study import Parameter, Study


def values(p: Parameter) -> list:
    """The values a parameter with ``values`` or a ``range`` takes, in order."""
    if p.values is not None:
        return list(p.values)
    r = p.range
    space = np.geomspace if r.spacing == "log" else np.linspace
    return [float(v) for v in space(r.start, r.stop, r.num)]


def inverse_cdf(p: Parameter, u: np.ndarray) -> list:
    """The values of a parameter's distribution at the probabilities ``u`` (0 < u < 1)."""
    from scipy import stats

    d = p.distribution
    if d.kind == "choice":
        return [d.values[min(math.floor(x * len(d.values)), len(d.values) - 1)] for x in u]
    dist = {
        "uniform": lambda: stats.uniform(d.low, d.high - d.low),
        "normal": lambda: stats.norm(d.mean, d.std),
        "triangular": lambda: stats.triang(
            (d.mode - d.low) / (d.high - d.low), d.low, d.high - d.low
        ),
    }[d.kind]()
    return [float(v) for v in dist.ppf(u)]


def unit_draws(study: Study, dims: int) -> np.ndarray:
    """(draws, dims) points in the unit cube from the study's seed."""
    from scipy.stats import qmc

    s = study.sampling
    rng = np.random.Generator(np.random.PCG64(s.seed))
    if s.kind == "latin_hypercube":
        return qmc.LatinHypercube(d=dims, rng=rng).random(s.draws)
    return rng.random((s.draws, dims))


def points(study: Study) -> list[dict]:
    """Each run's parameter values ``{column: value}``, in a fixed order."""
    params = study.parameters
    listed = [p for p in params if p.distribution is None]
    if study.sampling.kind == "list":
        return [
            dict(zip([p.column for p in params], row, strict=True))
            for row in zip(*(values(p) for p in params), strict=True)
        ]
    grid = [
        dict(zip([p.column for p in listed], row, strict=True))
        for row in itertools.product(*(values(p) for p in listed))
    ]
    drawn = [p for p in params if p.distribution is not None]
    if not drawn:
        return grid
    u = unit_draws(study, len(drawn))
    columns = list(zip(*(inverse_cdf(p, u[:, k]) for k, p in enumerate(drawn)), strict=True))
    draws = [dict(zip([p.column for p in drawn], row, strict=True)) for row in columns]
    order = [p.column for p in params]
    return [{c: (g | d)[c] for c in order} for g in grid for d in draws]
