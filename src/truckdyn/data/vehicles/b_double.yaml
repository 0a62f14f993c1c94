# B-double, 25.25 m, 60 t: 6x4 tractor + link trailer (tridem, rear fifth wheel) + 3-axle
# semi-trailer (docs/vehicle-data.md §3.3; source key and confidence on each line). The tractor is
# the part of tractor_semitrailer_6x4; the axles are the same modules throughout.
# Static axle loads 6 743 / 13 447 / 20 894 / 18 916 kg, kingpins 10.9 / 5.8 t (§4).
schema_version: 1
name: b_double
description: 6x4 tractor + tridem link trailer + tridem semi-trailer, 25.25 m, 60 t
units:
  - {name: tractor, include: parts/tractor_6x4.yaml}
  - name: link
    kind: semitrailer
    description: link trailer with a rear fifth wheel
    # stations from the front: kingpin 1.60 m (found, LHV), axles 1.60 + 7.075 / 8.475 /
    # 9.875 m (found, LHV), rear fifth wheel 1.60 + 8.79 = 10.39 m (found, LHV)
    chassis: {kind: rigid, length: 12.0}   # (found, LHV); frame data not in the sheet
    masses:
      # sprung tare 5 350 kg at 5.0 m behind the kingpin (guess, §3.3); height as the
      # curtain-sider's body (guess, §1.9); box for the inertia (guess)
      - {name: frame_and_body, mass: 5350.0, cg: [6.60, 0.0, 1.40], box: [12.0, 2.55, 1.5]}
    payload:
      # 19 000 kg at 4.5 m behind the kingpin (guess, §3.3); at 350 kg/m³ (LHV) on a
      # 1.30 m deck a block 11.8 x 2.48 x 1.86 m (derived here)
      - {name: cargo, mass: 19000.0, cg: [6.10, 0.0, 2.23], box: [11.8, 2.48, 1.86]}
    axles:
      - {name: axle1, x: 8.675, include: modules/trailer_axle.yaml}
      - {name: axle2, x: 10.075, include: modules/trailer_axle.yaml}
      - {name: axle3, x: 11.475, include: modules/trailer_axle.yaml}
    axle_groups:
      - {name: tridem, axles: [axle1, axle2, axle3]}
  - name: semitrailer
    kind: semitrailer
    description: rear semi-trailer
    # stations from the front: kingpin 1.60 m (guess: as §1.9), tridem centre 1.60 + 7.00 m
    # (guess, §3.3), axles +-1.31 m (found, CHK; KRO) -> 7.29 / 8.60 / 9.91 m
    chassis: {kind: rigid, length: 13.2}   # kingpin to rear 11.6 m (derived, §3.3)
    masses:
      # sprung tare 4 350 kg at 5.0 m behind the kingpin (guess, §3.3)
      - {name: frame_and_body, mass: 4350.0, cg: [6.60, 0.0, 1.40], box: [13.2, 2.55, 1.5]}
    payload:
      # 18 700 kg at 5.3 m behind the kingpin (guess, §3.3); block 12.6 x 2.48 x 1.71 m at
      # 350 kg/m³ (LHV) on a 1.30 m deck (derived here)
      - {name: cargo, mass: 18700.0, cg: [6.90, 0.0, 2.16], box: [12.6, 2.48, 1.71]}
    axles:
      - {name: axle1, x: 7.29, include: modules/trailer_axle.yaml}
      - {name: axle2, x: 8.60, include: modules/trailer_axle.yaml}
      - {name: axle3, x: 9.91, include: modules/trailer_axle.yaml}
    axle_groups:
      - {name: tridem, axles: [axle1, axle2, axle3]}
couplings:
  - kind: fifth_wheel
    towing: tractor
    towed: link
    x_towing: 4.84        # (found, PBS)
    x_towed: 1.60         # (found, LHV)
    height: 1.15          # (found, LHV)
    roll_stiffness: 3.55e6  # (found, GOPS)
    lash_deg: 0.5         # (guess, §1.10)
    pitch_limit_deg: 15.0 # (guess, §1.10)
  - kind: fifth_wheel
    towing: link
    towed: semitrailer
    x_towing: 10.39       # (found, LHV)
    x_towed: 1.60         # (guess, as §1.9)
    height: 1.15          # (found, LHV)
    roll_stiffness: 3.55e6  # (guess: the tractor's fifth wheel, GOPS)
    lash_deg: 0.5         # (guess, §1.10)
    pitch_limit_deg: 15.0 # (guess, §1.10)
