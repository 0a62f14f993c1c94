# Reference 4x2 tractor + 3-axle curtain-sider semi-trailer, 40 t, air-sprung: the 44-DOF
# vehicle of docs/physics.md, modular vehicle (lumped chassis: tractor 2 masses, trailer 3 masses).
# Numbers from docs/vehicle-data.md §1 (each part file names its sources: found /
# derived / guess). Static axle loads 7 152 / 10 182 / 3 x 7 555 kg (§4).
schema_version: 1
name: tractor_semitrailer_4x2
description: 4x2 tractor + 13.6 m curtain-sider tridem semi-trailer, 40 t
units:
  - {name: tractor, include: parts/tractor_4x2.yaml}
  - {name: trailer, include: parts/semitrailer_curtainsider.yaml}
couplings:
  - kind: fifth_wheel
    towing: tractor
    towed: trailer
    x_towing: 4.50        # 1.44 + 3.06 m behind the front axle (found, LHV)
    x_towed: 1.60         # kingpin behind the body front (found, LHV)
    height: 1.15          # laden (found, LHV; KRO)
    roll_stiffness: 3.55e6  # (found, GOPS)
    lash_deg: 0.5         # (guess, §1.10)
    pitch_limit_deg: 15.0 # (guess, §1.10)
