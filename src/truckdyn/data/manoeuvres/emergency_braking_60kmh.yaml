# Validation manoeuvre (docs/validation.md): emergency braking from 60 km/h to standstill with a
# constant pedal, as the validation test ran it: it brought the truck to rest in 4-5 s. Half
# pedal (the brakes' torques are linear in it; full pedal stops the reference 4x2 in 3.0 s at
# 7.3 m/s²) does so 4.5 s after the pedal is applied, at 4.2 m/s² peak (derived). The pedal
# is reached 0.2 s after the start at t = 1 s, the clutch disengaged with it (times are
# guesses). The run goes on after the stop so that the pitch motion settles.
schema_version: 1
name: emergency_braking_60kmh
description: Constant half brake pedal from 60 km/h to standstill (4-5 s), clutch disengaged.
duration: 8.0                # s
initial_speed: 16.6667       # m/s (60 km/h)
driver:
  pedals:
    kind: tables
    throttle: [[0.0, 0.0]]
    brake: [[0.0, 0.0], [1.0, 0.0], [1.2, 0.5]]
  clutch: [[0.0, 1.0], [1.0, 1.0], [1.2, 0.0]]
output_rate_hz: 250.0
