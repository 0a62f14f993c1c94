# Sleeper cabin on four air corners. Numbers from docs/vehicle-data.md §1.2, §1.3, §1.5
# (source key and confidence on each line). Positions relative to the mount, which the unit
# gives: the centre of the front corner pair (§1.5: front corners 1.00 m ahead of the front
# axle, rear corners 0.70 m behind it, at +-0.525 m; cab CG 1.0 m above the corners).
schema_version: 1
mass: 1300.0                    # trimmed sleeper cab (guess, §1.2)
cg: [0.60, 0.0, 1.00]           # x -0.40 behind the front axle, 1.0 m above the mounts (guess, §1.5)
inertia: [1300.0, 1200.0, 1250.0]  # box 2.3 x 2.5 x 2.5 m (derived, §1.3)
front:
  x: 0.0
  y: 0.525                      # (guess, §1.5)
  spring: {kind: linear, rate: 2.5e4}    # per corner, bounce 1.4 Hz (derived, §1.5)
  damper: {kind: linear, rate: 1.4e3}    # zeta 0.25 (derived, §1.5)
  bump_stops: {bump: 0.03, rebound: 0.03, rate: 1.0e6}  # clearance (guess, §1.5); rate (guess, not in the sheet)
rear:
  x: 1.70                       # 0.70 m behind the front axle (guess, §1.5)
  y: 0.525
  spring: {kind: linear, rate: 2.5e4}
  damper: {kind: linear, rate: 1.4e3}
  bump_stops: {bump: 0.03, rebound: 0.03, rate: 1.0e6}
front_lateral: {rate: 5.0e4, damping: 2.0e3}   # per side (guess, §1.5)
rear_lateral_damping: 2.0e3     # per side (guess: the front value; not in the sheet)
roll_stiffness: 5.0e4           # anti-roll bar / Panhard (guess, §1.5)
levelling: {time_constant: 7.5} # levelling valve 5-10 s (guess, §1.5)
