# Flatbed semi-trailer, 13.6 m, tridem, two 10 t blocks: the trailer of the chassis case
# src/truckdyn/data/chassis/flatbed.yaml, with the same chassis numbers (keep them equal; see
# the sources there and docs/vehicle-data.md §2). Stations x from the front end: kingpin 1.60 m,
# tridem 7.92 / 9.23 / 10.54 m (found: EU1, LHV, CHK).
# Tare 5 798 kg: main beams, deck and gear spread as 305 kg/m (guess, as the case file) and
# three trailer axles of 550 kg (guess, §1.9).
schema_version: 1
kind: semitrailer
description: 13.6 m flatbed, beam chassis, tridem, two tall 10 t blocks 1 m and 11 m from the rear
chassis:
  kind: beam
  length: 13.6
  EI_vertical: [[0.0, 1.98e7], [2.0, 9.3e7]]   # H500 beams, gooseneck (derived / guess, §2)
  EI_lateral: 1.5e8             # (guess, §2)
  GJ: 1.0e6                     # (guess, §2)
  mass_per_length: 305.0        # tare less axles, spread evenly (guess, as the case file)
  neutral_axis_height: 1.05     # deck 1.30 m less half the beam depth
  lumped: {split_stations: [4.143, 6.687]}   # as the curtain-sider (guess, §1.10)
  beam: {segments: 136}
payload:
  # two 10 t blocks standing on the 1.30 m deck, centres 1 m and 11 m from the rear end
  # (stations: the study of docs/physics.md, steady-state turning; masses guess, as the
  # case file; the study's deflection under the load, < 70 mm, bounds them); footprint 1.0 x 2.4 m (guess, not in the sheet);
  # CG height and block height calibrated to the study's SRT (below)
  # calibrated: CG height 2.558 m (blocks 2.516 m tall on the deck) gives the study's SRT
  #  0.31 g (steady model: 0.3100 g); static deflection 8.3 mm < 70 mm
  #  (scripts/calibrate_flatbed.py)
  - {name: block_front, mass: 10000.0, cg: [2.6, 0.0, 2.558], box: [1.0, 2.4, 2.516]}
  - {name: block_rear, mass: 10000.0, cg: [12.6, 0.0, 2.558], box: [1.0, 2.4, 2.516]}
axles:
  - {name: axle1, x: 7.92, include: ../modules/trailer_axle.yaml}
  - {name: axle2, x: 9.23, include: ../modules/trailer_axle.yaml}
  - {name: axle3, x: 10.54, include: ../modules/trailer_axle.yaml}
axle_groups:
  - {name: tridem, axles: [axle1, axle2, axle3]}
