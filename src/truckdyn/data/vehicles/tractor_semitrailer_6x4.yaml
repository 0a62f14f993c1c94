# 6x4 tractor + the same 3-axle curtain-sider, 44 t in combined transport: payload 28.2 t
# 5.0 m behind the kingpin (docs/vehicle-data.md §3.1 and §4; numbers of the parts: their files).
# The trailer part is the 4x2 combination's, with only its payload replaced here.
schema_version: 1
name: tractor_semitrailer_6x4
description: 6x4 tractor + 13.6 m curtain-sider tridem semi-trailer, 44 t
units:
  - {name: tractor, include: parts/tractor_6x4.yaml}
  - name: trailer
    include: parts/semitrailer_curtainsider.yaml
    payload:
      # 28 200 kg at 5.0 m behind the kingpin (guess, §4); at 350 kg/m³ (LHV) on the 1.30 m
      # deck a block 13.2 x 2.48 x 2.46 m from the body front: CG z 2.53 (derived here)
      - {name: cargo, mass: 28200.0, cg: [6.60, 0.0, 2.53], box: [13.2, 2.48, 2.46]}
couplings:
  - kind: fifth_wheel
    towing: tractor
    towed: trailer
    x_towing: 4.84        # 1.44 + 3.40 m behind the front axle (found, PBS)
    x_towed: 1.60         # (found, LHV)
    height: 1.15          # (found, LHV; KRO)
    roll_stiffness: 3.55e6  # (found, GOPS)
    lash_deg: 0.5         # (guess, §1.10)
    pitch_limit_deg: 15.0 # (guess, §1.10)
