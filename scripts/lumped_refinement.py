"""The beam checked by refinement (docs/physics.md, lumped against beam): a lumped trailer
chassis on the beam's frame data in a steady 0.2 g turn, its error against the beam
against the mean span, for spans centred on the mounts (cut in three each time) and for
equal spans. Writes docs/lumped_refinement.png and prints the table:

    python scripts/lumped_refinement.py
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import truckdyn.steady.model as steady_model
from truckdyn.constants import G
from truckdyn.describe.refinement import lumped_of, mount_stations
from truckdyn.describe.vehicle import load_vehicle, with_chassis
from truckdyn.io.files import write_atomic
from truckdyn.steady.model import steady_state

OUT = Path(__file__).resolve().parents[1] / "docs" / "lumped_refinement.png"
VEHICLES = ("tractor_semitrailer_4x2", "flatbed")
PIECE = 0.125  # m, the beam's roll-feedback pieces, fine enough to be the reference


def _equal(c, n: int):
    u = c.unit("trailer")
    splits = list(np.linspace(0.0, u.chassis.length, n + 1)[1:-1])
    lumped = u.chassis.lumped.model_copy(update={"split_stations": splits})
    chassis = u.chassis.model_copy(update={"kind": "lumped", "lumped": lumped})
    out = c.model_copy(
        update={
            "units": [u.model_copy(update={"chassis": chassis}) if x is u else x for x in c.units]
        }
    )
    out._source = c._source
    return out


def errors(name: str) -> list[tuple[str, int, float, float]]:
    """(layout, spans, largest roll error at the mounts, twist error), both relative."""
    c = with_chassis(load_vehicle(name), {"tractor": "rigid"})
    beam = with_chassis(c, {"trailer": "beam"})
    stations = mount_stations(beam, "trailer")
    length = beam.unit("trailer").chassis.length
    ref = steady_state(beam, 0.2 * G)
    roll, twist = ref.roll("trailer", stations), ref.unit("trailer").twist
    cases = [("centred", lumped_of(c, "trailer", length / 3, r)) for r in (1, 3, 9, 27)]
    cases += [("equal", _equal(c, n)) for n in (3, 6, 12, 24, 48)]
    out = []
    for layout, lc in cases:
        s = steady_state(lc, 0.2 * G)
        spans = len(lc.unit("trailer").chassis.lumped.split_stations) + 1
        e_roll = float(np.max(np.abs(s.roll("trailer", stations) / roll - 1.0)))
        out.append((layout, spans, e_roll, abs(s.unit("trailer").twist / twist - 1.0)))
    return out


def main() -> None:
    steady_model.PIECE = PIECE
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, name in zip(axes, VEHICLES, strict=True):
        rows = errors(name)
        print(f"{name}: layout, spans, roll error at the mounts %, twist error %")
        for layout, n, e_roll, e_twist in rows:
            print(f"  {layout:8s} {n:4d} {100 * e_roll:9.4f} {100 * e_twist:9.4f}")
        for layout, marker in (("centred", "o-"), ("equal", "s--")):
            h = [13.6 / n for lay, n, *_ in rows if lay == layout]
            for k, label in ((2, "roll at mounts"), (3, "twist")):
                e = [100 * r[k] for r in rows if r[0] == layout]
                ax.loglog(h, e, marker, label=f"{label}, {layout} spans")
        hh = np.array([0.1, 3.0])
        ax.loglog(hh, 0.3 * hh**2, "k:", label="∝ h²")
        ax.set_title(f"{name}, trailer, 0.2 g")
        ax.set_xlabel("mean span h [m]")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("error against the beam [%]")
    axes[1].legend(fontsize=7)
    fig.tight_layout()
    write_atomic(OUT, lambda tmp: fig.savefig(tmp, format="png", dpi=110))
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
