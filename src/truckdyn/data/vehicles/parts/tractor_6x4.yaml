# 6x4 tractor, 9.3 t curb, tandem drive (docs/vehicle-data.md §3.1, numbers restated from PBS;
# source key and confidence on each line). Same cabin, engine and axle modules as the 4x2.
# Stations from the front bumper: front axle 1.44 m (as the 4x2, guess), drive axles
# 1.44 + 3.00 = 4.44 and 1.44 + 4.37 = 5.81 m (found, PBS), fifth wheel 4.84 m (combination).
# Curb 9 300 kg at x 1.347 behind the front axle (guess, §3.1): the frame item below is the
# rest (derived here), its yaw inertia set so the curb tractor has Izz 29 900 kg m² (found, PBS).
schema_version: 1
kind: tractor
description: 6x4 tractor, tandem drive 1.37 m, 325 kW, 12-speed AMT
chassis:
  kind: lumped
  length: 6.81                  # frame end 1.00 m behind the rear drive axle (guess)
  EI_vertical: 1.38e7           # as the 4x2 frame (derived, §1.7; same rails, guess)
  EI_lateral: 2.0e7             # (guess, §1.7)
  GJ: 8.0e5                     # (guess, §1.7)
  mass_per_length: 52.0         # (derived, §1.7)
  neutral_axis_height: 0.95     # (guess, §1.2)
  lumped: {split_stations: [3.64]}   # torsion joint mid-way front axle - tandem centre (guess)
  beam: {segments: 68}
masses:
  # 9 300 - axles 650 + 2 x 1 100 - cab 1 300 - engine 1 500 - rails 354.1 (derived here);
  # roll and pitch inertia: the 4x2 frame's roll, pitch taken equal to yaw (guess)
  - name: frame_equipment
    mass: 3295.88
    cg: [2.5002, 0.0, 0.95]
    inertia: [1230.0, 4489.0, 4489.0]
cabin: {include: ../modules/sleeper_cab.yaml, mount: [0.21, 0.0, 1.20]}  # cab CG kept 0.40 m ahead of the front axle (derived)
driveline:
  include: ../modules/driveline_325kw_amt12.yaml
  mount: [1.44, 0.0, 0.85]
  driven_axles: [drive1, drive2]
axles:
  - {name: steer, x: 1.44, include: ../modules/steer_axle.yaml,
     unsprung_mass: 650.0}      # front axle 650 kg (guess, §3.1)
  - {name: drive1, x: 4.44, include: ../modules/drive_axle.yaml}
  - {name: drive2, x: 5.81, include: ../modules/drive_axle.yaml}
axle_groups:
  - {name: tandem, axles: [drive1, drive2]}
