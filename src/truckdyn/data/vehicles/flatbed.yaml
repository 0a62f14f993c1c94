# The flatbed semi-trailer of src/truckdyn/data/chassis/flatbed.yaml (beam chassis, two 10 t
# blocks) behind the reference 4x2 tractor. Numbers: docs/vehicle-data.md §1 (tractor, fifth
# wheel) and §2 (flatbed); each part file names its sources (found / derived / guess).
schema_version: 1
name: flatbed
description: 4x2 tractor + 13.6 m flatbed semi-trailer (beam chassis), two 10 t blocks
units:
  - {name: tractor, include: parts/tractor_4x2.yaml}
  - {name: trailer, include: parts/semitrailer_flatbed.yaml}
couplings:
  - kind: fifth_wheel
    towing: tractor
    towed: trailer
    x_towing: 4.50        # (found, LHV)
    x_towed: 1.60         # (found, LHV)
    height: 1.15          # (found, LHV; KRO)
    roll_stiffness: 3.55e6  # (found, GOPS)
    lash_deg: 0.5         # (guess, §1.10)
    pitch_limit_deg: 15.0 # (guess, §1.10)
