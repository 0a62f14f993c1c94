"""A lumped chassis of n spans on a beam's frame data: the refinement check of the beam
(docs/physics.md, lumped against beam).

A lumped chassis is the cell-centred finite-difference form of the frame's torsion,
GJ φ'' = −t: each body is a cell whose roll stands for its centre's, the joint between two
bodies is the frame between their centres (1 / ∫ ds / GJ), and a load acts on the body of
the span it falls in. A distributed load is then exact to O(h²) (h the span), but a
concentrated one — a mount's spring or force: an axle, a coupling — is moved to its span's
centre, an O(h) error whose size depends on where the mount falls in its span, so equal
spans converge to the beam at first order and not monotonically. With every mount at the
centre of its span (:func:`centred_splits`) and the spans subdivided in odd numbers, the
mounts stay centred and the lumped chassis converges at second order.
"""

from __future__ import annotations

import itertools

import numpy as np

from truckdyn.describe.files import SpecError
from truckdyn.describe.vehicle import Combination, LumpedOptions, with_chassis


def mount_stations(c: Combination, unit: str) -> list[float]:
    """Stations [m] where the unit's chassis carries concentrated loads: its axles and
    its couplings (the kingpin or eye it is towed by, the fifth wheel or hitch it tows)."""
    u = c.unit(unit)
    out = [a.x for a in u.axles]
    out += [cp.x_towed for cp in c.couplings if cp.towed == unit]
    out += [cp.x_towing for cp in c.couplings if cp.towing == unit]
    return sorted(out)


def centred_splits(
    length: float, centres: list[float], span: float, refine: int = 1
) -> list[float]:
    """Split stations [m] of a chassis of ``length`` with each of ``centres`` at the centre
    of its span: a centre's span is ``span`` long unless its neighbours or an end are
    closer (then it reaches half way to them), the stretches between are cut into equal
    spans near ``span``; each span is then cut into ``refine`` (odd) equal parts, which
    keeps the centres centred."""
    if refine < 1 or refine % 2 == 0:
        raise ValueError(f"refine: an odd count ≥ 1 keeps the mounts centred, got {refine}")
    if span <= 0.0:
        raise ValueError(f"span: must be positive, got {span:g} m")
    xs = sorted(set(centres))
    if any(not 0.0 < x < length for x in xs):
        raise ValueError(f"centres: every station must lie inside (0, {length:g}) m, got {xs}")
    cells = []
    for j, x in enumerate(xs):
        half = [0.5 * span, x, length - x]
        half += [0.5 * (x - xs[j - 1])] if j > 0 else []
        half += [0.5 * (xs[j + 1] - x)] if j + 1 < len(xs) else []
        cells.append((x - min(half), x + min(half)))
    faces, at = [0.0], 0.0
    for lo, hi in [*cells, (length, length)]:
        if lo - at > 1e-9 * length:
            faces += list(np.linspace(at, lo, max(1, round((lo - at) / span)) + 1)[1:])
        if hi > lo:
            faces.append(hi)
        at = hi
    fine = [float(x) for a, b in itertools.pairwise(faces)
            for x in np.linspace(a, b, refine + 1)[1:]]  # fmt: skip
    return [x for x in fine if 1e-9 * length < x < length * (1.0 - 1e-9)]


def lumped_of(c: Combination, unit: str, span: float, refine: int = 1) -> Combination:
    """``c`` with ``unit``'s chassis lumped on spans centred on its mounts
    (:func:`centred_splits` of :func:`mount_stations`), on the same frame data (GJ, line
    mass, masses, neutral axis) as its beam; a :class:`SpecError` if the chassis has no GJ."""
    u = with_chassis(c, {unit: "lumped"}).unit(unit)
    splits = centred_splits(u.chassis.length, mount_stations(c, unit), span, refine)
    try:
        options = LumpedOptions(split_stations=splits)
    except ValueError as e:
        raise SpecError(f"unit {unit}: the lumped spans are not valid: {e}") from e
    chassis = u.chassis.model_copy(update={"lumped": options})
    units = [u.model_copy(update={"chassis": chassis}) if x.name == unit else x for x in c.units]
    out = c.model_copy(update={"units": units})
    out._source = c._source
    return out
