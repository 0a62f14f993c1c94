# Validation manoeuvre (docs/validation.md): emergency braking from 60 km/h to standstill with a
# constant pedal. Full pedal reached 0.2 s after the start at t = 1 s, clutch disengaged with it
# (times are guesses). The run goes on after the stop so that the pitch motion settles.
schema_version: 1
name: emergency_braking_60kmh
description: Full constant brake pedal from 60 km/h to standstill, clutch disengaged.
duration: 8.0                # s
initial_speed: 16.6667       # m/s (60 km/h)
driver:
  pedals:
    kind: tables
    throttle: [[0.0, 0.0]]
    brake: [[0.0, 0.0], [1.0, 0.0], [1.2, 1.0]]
  clutch: [[0.0, 1.0], [1.0, 1.0], [1.2, 0.0]]
output_rate_hz: 250.0
