# Flatbed semi-trailer chassis, 13.6 m, kingpin + air-sprung tridem, two lumped payloads,
# in a steady 0.2 g left turn (the study of docs/physics.md, steady-state turning, below the jounce-bumper range).
#
# Where the numbers come from (docs/vehicle-data.md §1.9, §1.10, §2; "found" =
# stated by a source, "derived" = computed from found values, "guess" = typical value):
# - length 13.6 m, kingpin 1.60 m behind the front, tridem 6.32 / 7.63 / 8.94 m behind the
#   kingpin (found: EU limits, LHV, Krone via Chrono) -> stations 7.92 / 9.23 / 10.54 m.
# - EI_vertical: two welded H500 main beams, flanges 146 x 10, web 5 mm, E = 210 GPa ->
#   93 MN m^2 (derived). Over the first 2.0 m the beams drop to 0.25 m at the gooseneck
#   (guess): the same flanges on a 230 mm web give I = 4.71e-5 m^4 per beam -> 19.8 MN m^2
#   (derived here by the same section formulas).
# - EI_lateral 150 MN m^2: frame with deck and outriggers (guess within the derived bounds
#   2.2 (beams alone) to 561 MN m^2 (fully composite)).
# - GJ 1.0 MN m^2/rad: effective torsion stiffness with cross members, deck and warping
#   restraint (guess; plausible 0.5-2; Saint-Venant alone is 19 kN m^2).
# - mass_per_length 305 kg/m: flatbed tare 5 800 kg less 3 axles of 550 kg (guess) = 4 150 kg
#   spread evenly over 13.6 m (a simplification: landing legs and gear are lumped in).
# - neutral axis 1.05 m above ground: deck at 1.30 m (LHV) less half the 0.50 m beam depth.
# - payloads: two 10 t blocks (guess: 2 x 10 t keeps the tridem at 18.6 t and the kingpin at
#   5.6 t, within 24 t and 12 t), centred 1 m and 11 m from the rear end (docs/physics.md,
#   steady-state turning) ->
#   stations 12.6 and 2.6 m; CG height calibrated to the study's SRT of 0.31 g, as in
#   data/vehicles/parts/semitrailer_flatbed.yaml (scripts/calibrate_flatbed.py writes both).
#   In a 0.2 g left turn each carries its weight and an inertia load of -0.2 m g along y.
# - kingpin support: vertical and lateral rigid (the tractor is not part of this case); roll
#   3.55 MN m/rad, the fifth wheel's roll stiffness (found: GOPS; its lash is left out).
# - each tridem axle: vertical 573 kN/m = two air springs of 394 kN/m (found: LHV) in series
#   with two tyres of 1.05 MN/m (guess); lateral rigid; roll 0.90 MN m/rad = axle roll
#   stiffness 1.5 MN m/rad (found: GHZ) in series with the tyres' 1.05e6 x 2.065^2 / 2 =
#   2.24 MN m/rad (track 2.065 m, found: Chrono).
# Not tuned to any published result.
schema_version: 1
name: flatbed
description: 13.6 m flatbed semi-trailer chassis, kingpin + tridem, two 10 t blocks, 0.2 g turn
chassis:
  length: 13.6
  segments: 136
  EI_vertical: [[0.0, 1.98e7], [2.0, 9.3e7]]
  EI_lateral: 1.5e8
  GJ: 1.0e6
  mass_per_length: 305.0
  neutral_axis_height: 1.05
gravity: 9.81
lateral_acceleration: 1.962
loads:
  - {kind: point, x: 2.6, fz: -98100.0, fy: -19620.0, z: 2.558}
  - {kind: point, x: 12.6, fz: -98100.0, fy: -19620.0, z: 2.558}
supports:
  - {x: 1.60, kz: rigid, ky: rigid, k_roll: 3.55e6}
  - {x: 7.92, kz: 5.73e5, ky: rigid, k_roll: 9.0e5}
  - {x: 9.23, kz: 5.73e5, ky: rigid, k_roll: 9.0e5}
  - {x: 10.54, kz: 5.73e5, ky: rigid, k_roll: 9.0e5}
