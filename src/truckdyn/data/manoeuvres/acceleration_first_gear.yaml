# Validation manoeuvre (docs/validation.md): from standstill in first gear to about 9 km/h, then the
# clutch is disengaged (pedal pressed), so that the drive torque that twists the
# chassis drops away. The reference test's pedal histories are not known to us: the times and
# the 0.5 throttle below are guesses; in first gear the engine's speed limit holds the truck near
# 9-10 km/h (first gear 14.93 x final drive 2.64 on the shipped 4x2 tractor).
schema_version: 1
name: acceleration_first_gear
description: Standstill to about 9 km/h in first gear at half throttle, then clutch disengaged.
duration: 9.0                # s
initial_speed: 0.0           # m/s
driver:
  pedals:
    kind: tables
    throttle: [[0.0, 0.0], [0.5, 0.0], [1.0, 0.5], [6.0, 0.5], [6.2, 0.0]]
    brake: [[0.0, 0.0]]
  gear: [[0.0, 1]]                                   # first gear throughout
  clutch: [[0.0, 0.0], [0.5, 0.0], [2.0, 1.0], [6.0, 1.0], [6.2, 0.0]]   # 1 = engaged
output_rate_hz: 250.0
