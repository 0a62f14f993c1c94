# 4x2 tractor (DAF-type, 7.7 t curb), the reference tractor of docs/physics.md, modular vehicle.
# Numbers from docs/vehicle-data.md §1.1-§1.8 (source key and confidence on each line:
# found / derived / guess). Stations x from the front bumper: front axle 1.44 m (derived,
# §1.1), drive axle 1.44 + 3.80 = 5.24 m (wheelbase found, LHV), fifth wheel 4.50 m (in the
# combination file). Curb 7 700 kg with CG 1.196 m behind the front axle, as in §1.2.
schema_version: 1
kind: tractor
description: 4x2 tractor, 3.80 m wheelbase, 325 kW, 12-speed AMT, air-sprung drive axle
chassis:
  kind: lumped                  # two masses and a torsion joint, the classic tractor model
  length: 6.24                  # bumper to frame end, 1.00 m behind the drive axle (guess)
  EI_vertical: 1.38e7           # two C 270 x 80 x 8 rails (derived, §1.7)
  EI_lateral: 2.0e7             # (guess within derived bounds, §1.7)
  GJ: 8.0e5                     # effective, with cross-members (guess, §1.7)
  mass_per_length: 52.0         # the two rails (derived, §1.7)
  neutral_axis_height: 0.95     # frame height (guess: the frame-mass CG height of §1.2)
  # torsion joint at mid-wheelbase (guess, §1.7): the frame between the spans' midpoints
  # (1.67, 4.79 m; docs/physics.md, chassis kinds) is 256 kN m/rad (§1.7: 210 over the 3.80 m wheelbase)
  lumped: {split_stations: [3.34]}
  beam: {segments: 62}
masses:
  # frame, fuel, tanks, fifth wheel, air, electrics, exhaust: 3 200 kg at x 1.50 behind the
  # front axle, z 0.95 (derived, §1.2) less the rails above (324.5 kg at the frame centre);
  # inertia: §1.3 chassis body less the engine, the rails and parallel-axis terms (derived here)
  - name: frame_equipment
    mass: 2875.52
    cg: [2.9197, 0.0, 0.95]
    inertia: [1230.0, 8684.0, 9614.0]
cabin: {include: ../modules/sleeper_cab.yaml, mount: [0.21, 0.0, 1.20]}  # cab CG kept 0.40 m ahead of the front axle (derived)
driveline:
  include: ../modules/driveline_325kw_amt12.yaml
  mount: [1.44, 0.0, 0.85]
  driven_axles: [drive]
axles:
  - {name: steer, x: 1.44, include: ../modules/steer_axle.yaml}
  - {name: drive, x: 5.24, include: ../modules/drive_axle.yaml}
