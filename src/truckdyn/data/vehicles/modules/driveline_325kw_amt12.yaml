# Drive-line: 12.7 L 325 kW engine with a 12-speed AMT, as one mass on four bushings.
# Numbers from docs/vehicle-data.md §1.2, §1.3, §1.6, §1.8 (VECTO generic 4x2
# tractor, VEC). Positions relative to the mount, which the unit gives: the centre of the
# front bushing pair (§1.6: at the front axle, z 0.85; rear pair 1.30 m behind, z 0.95).
# The unit gives driven_axles.
schema_version: 1
mass: 1500.0                    # engine + clutch + gearbox (guess, §1.2)
cg: [0.50, 0.0, 0.10]           # x 0.50 behind the front axle, z 0.95 (guess, §1.2)
inertia: [230.0, 630.0, 600.0]  # box 2.0 x 0.9 x 1.0 m (derived, §1.3)
# Mount rates: no published heavy-truck values were found. vertical: derived, bounce 10 Hz
# on the four mounts, inside the isolating range: below 21 Hz, the 30 Hz idle firing of a
# six-cylinder four-stroke at 600 rpm (VECTO's idle) over sqrt 2, and under the 19.1 Hz a
# medium-duty truck's engine showed on rubber mounts (JSME Kanto conference 2010, air-spring
# engine mount). lateral, longitudinal: guess, a third of the vertical. damping: derived,
# zeta 0.07 of the bounce (guess: a rubber mount's).
front_mounts: {x: 0.0, y: 0.40, z: 0.0, vertical: 1.5e6, lateral: 5.0e5, longitudinal: 5.0e5,
               damping: 3.3e3}
rear_mounts: {x: 1.30, y: 0.45, z: 0.10, vertical: 1.5e6, lateral: 5.0e5, longitudinal: 5.0e5,
              damping: 3.3e3}
torque:
  # engine speed, rad/s = rpm x pi/30 of 600, 800, 1000, 1400, 1600, 1800, 2000, 2100, 2200 rpm
  speed: [62.832, 83.776, 104.720, 146.608, 167.552, 188.496, 209.440, 219.911, 230.383]
  throttle: [0.0, 1.0]
  torque:
    # throttle 0: motoring (drag) torque (found, VEC at 600/1000/1400/1800/2200 rpm; the
    # other speeds linearly interpolated, derived here)
    - [-138.0, -145.0, -152.0, -187.0, -215.5, -244.0, -278.0, -295.0, -312.0]
    # throttle 1: full-load torque (found, VEC 325kW.vfld)
    - [1188.0, 1661.0, 2134.0, 2134.0, 1928.0, 1722.0, 1253.0, 1003.0, 0.0]
gearbox:
  kind: gears
  ratios: [14.93, 11.64, 9.02, 7.04, 5.64, 4.40, 3.39, 2.65, 2.05, 1.60, 1.28, 1.00]  # (found, VEC)
  shift_time: 1.0               # traction interruption (found, VEC)
final_drive: 2.64               # (found, VEC)
