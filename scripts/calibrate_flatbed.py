"""Calibrates the flatbed's payload height (the seed study of docs/physics.md, steady-state
turning) and writes it into src/truckdyn/data/vehicles/parts/semitrailer_flatbed.yaml and
the chassis case of the same trailer, src/truckdyn/data/chassis/flatbed.yaml.

The study gives the vehicle's static rollover threshold, 0.31 g, and its chassis' vertical
deflection under the load, below 70 mm (the study's own model figure), not the payload's
height. The two blocks keep their masses and stations (guess, 10 t each; 1 m and 11 m from
the rear end, the study's); their common CG height is root-found on the steady model's SRT
(truckdyn.steady.calibrate), each a block standing on the 1.30 m deck. The deflection is
checked against 70 mm. Rerun after changing anything the SRT depends on:

    python scripts/calibrate_flatbed.py
"""

import re
from pathlib import Path

from truckdyn.describe.vehicle import load_vehicle, shipped_vehicle
from truckdyn.steady.calibrate import payload_height_for_srt

SRT_G = 0.31  # the study's static rollover threshold
DEFLECTION_MAX = 0.070  # m, the study's chassis deflection under the load, an upper bound
DECK = 1.30  # m, the deck height (found, LHV)
PART = Path(shipped_vehicle("flatbed")).parent / "parts" / "semitrailer_flatbed.yaml"
CASE = PART.parents[2] / "chassis" / "flatbed.yaml"  # the chassis case of the same trailer


def main() -> None:
    cal = payload_height_for_srt(load_vehicle(shipped_vehicle("flatbed")), "trailer", SRT_G, DECK)
    if cal.deflection >= DEFLECTION_MAX:
        raise SystemExit(
            f"deflection {1e3 * cal.deflection:.1f} mm is not below "
            f"{1e3 * DEFLECTION_MAX:.0f} mm: the payload's masses or the chassis' "
            "EI do not fit the study"
        )
    text = PART.read_text()
    height = 2.0 * (cal.z - DECK)
    text, n = re.subn(
        r"(cg: \[[0-9.]+, 0\.0, )[0-9.]+(\], box: \[1\.0, 2\.4, )[0-9.]+\]",
        rf"\g<1>{cal.z:.3f}\g<2>{height:.3f}]",
        text,
    )
    if n != 2:
        raise SystemExit(f"{PART}: expected the two payload blocks' lines, found {n}")
    text = re.sub(r"  # calibrated: .*\n(  #  .*\n)*", "", text)
    note = (
        f"  # calibrated: CG height {cal.z:.3f} m (blocks {height:.3f} m tall on the deck) "
        f"gives the study's SRT\n  #  {SRT_G} g (steady model: {cal.srt_g:.4f} g); "
        f"static deflection {1e3 * cal.deflection:.1f} mm < 70 mm\n"
        "  #  (scripts/calibrate_flatbed.py)\n"
    )
    first = text.index("  - {name: block_front")  # the note goes above the blocks
    text = text[:first] + note + text[first:]
    PART.write_text(text)
    case, n = re.subn(r"(fy: -?[0-9.]+, z: )[0-9.]+\}", rf"\g<1>{cal.z:.3f}}}", CASE.read_text())
    if n != 2:
        raise SystemExit(f"{CASE}: expected the two payload loads' lines, found {n}")
    CASE.write_text(case)
    print(
        f"payload CG height {cal.z:.3f} m, SRT {cal.srt_g:.4f} g, deflection "
        f"{1e3 * cal.deflection:.1f} mm; wrote {PART} and {CASE}"
    )


if __name__ == "__main__":
    main()
