# Rigid 6x2 truck + 2-axle drawbar trailer (turntable), 18.75 m, 40 t (docs/vehicle-data.md §3.2;
# source key and confidence on each line). Same cabin, engine and axle modules as the
# tractors. The drawbar trailer is two units: its turntable front axle (a dolly on a hinged
# drawbar) and its body, which sits on the turntable and the rear axle.
# Static axle loads 7 461 / 13 539 (tandem) / 9 749 / 9 251 kg (§4).
schema_version: 1
name: truck_full_trailer
description: 6x2 rigid truck with box body + 2-axle turntable drawbar trailer, 40 t
units:
  - name: truck
    kind: rigid_truck
    description: 6x2 rigid, drive + tag axle, box body, 9.5 t payload
    # stations from the front bumper: front axle 1.44 m (the tractors' cab, guess), drive
    # 1.44 + 5.00 = 6.44, tag 1.44 + 6.40 = 7.84 m (found, LHV), drawbar hitch 9.79 m
    chassis:
      kind: lumped
      length: 9.95                # frame end 0.16 m behind the hitch (guess)
      EI_vertical: 1.38e7         # tractor rails (guess: same section, §1.7)
      EI_lateral: 2.0e7           # (guess, §1.7)
      GJ: 8.0e5                   # (guess, §1.7)
      mass_per_length: 52.0       # (derived, §1.7)
      neutral_axis_height: 0.95   # (guess, §1.2)
      lumped: {split_stations: [3.94]}   # mid-way front axle - drive axle (guess)
      beam: {segments: 100}
    masses:
      # curb 11 500 kg at x 2.58 behind the front axle (guess, §3.2) less axles, cab, engine
      # and rails (derived here); box body on the frame, size guessed for the inertia
      - {name: frame_and_body, mass: 5932.6, cg: [4.5737, 0.0, 1.60], box: [8.0, 2.55, 2.5]}
    payload:
      # 9 500 kg at x 5.00 behind the front axle (guess, §3.2); at 350 kg/m³ (LHV) on a
      # 1.30 m deck a block 7.02 x 2.48 x 1.56 m (derived here)
      - {name: cargo, mass: 9500.0, cg: [6.44, 0.0, 2.08], box: [7.02, 2.48, 1.56]}
    cabin: {include: modules/sleeper_cab.yaml, mount: [0.21, 0.0, 1.20]}  # cab CG kept 0.40 m ahead of the front axle (derived)
    driveline:
      include: modules/driveline_325kw_amt12.yaml
      mount: [1.44, 0.0, 0.85]
      driven_axles: [drive]
    axles:
      - {name: steer, x: 1.44, include: modules/steer_axle.yaml}
      - {name: drive, x: 6.44, include: modules/drive_axle.yaml}
      - {name: tag, x: 7.84, include: modules/trailer_axle.yaml}   # non-driven tag axle
    axle_groups:
      - {name: tandem, axles: [drive, tag]}
  - name: turntable
    kind: dolly
    description: the trailer's front axle on its turntable, drawbar hinged on it
    # stations from the drawbar eye: axle 2.70 m (found, LHV), turntable over the axle
    chassis: {kind: rigid, length: 3.0}   # (guess)
    masses:
      # turntable ring and drawbar, part of the 4 500 kg tare (guess, not in the sheet)
      - {name: turntable_frame, mass: 300.0, cg: [2.70, 0.0, 0.80], box: [2.0, 2.0, 0.3]}
    axles:
      - {name: front, x: 2.70, include: modules/trailer_axle.yaml,
         unsprung_mass: 400.0}    # (found, LHV: 2 x 400 kg axles)
  - name: trailer
    kind: full_trailer
    description: 7.82 m box body on the turntable and the rear axle, 14.5 t payload
    # stations from the body front, 1.20 m behind the drawbar eye (found, LHV): turntable
    # 2.70 - 1.20 = 1.50, rear axle 8.12 - 1.20 = 6.92 m (found, LHV)
    chassis: {kind: rigid, length: 7.82}   # body length (found, LHV)
    masses:
      # tare 4 500 kg at 5.11 m behind the eye (found / guess, §3.2) less the two axles and
      # the turntable frame: 3 400 kg at 5.252 m behind the eye (derived here)
      - {name: frame_and_body, mass: 3400.0, cg: [4.052, 0.0, 1.60], box: [7.82, 2.55, 2.5]}
    payload:
      # 14 500 kg midway between the axles, 5.41 m behind the eye (guess, §3.2); at 350
      # kg/m³ (LHV) on a 1.30 m deck a block 7.22 x 2.48 x 2.31 m (derived here)
      - {name: cargo, mass: 14500.0, cg: [4.21, 0.0, 2.46], box: [7.22, 2.48, 2.31]}
    axles:
      - {name: rear, x: 6.92, include: modules/trailer_axle.yaml,
         unsprung_mass: 400.0}    # (found, LHV)
couplings:
  - kind: drawbar
    towing: truck
    towed: turntable
    x_towing: 9.79        # 1.44 + 8.35 m (found, LHV)
    x_towed: 0.0          # the drawbar eye
    height: 0.90          # (found, LHV)
    hinged_at_towed: true
  - kind: turntable
    towing: turntable
    towed: trailer
    x_towing: 2.70
    x_towed: 1.50
    height: 1.00          # turntable plane (guess, not in the sheet)
