# Ramp steer to rollover: at a constant 60 km/h the steering wheel turns left at 5 deg/s (slow
# enough to be nearly steady) from t = 2 s until the vehicle rolls over (the run then stops with
# that status) or 150 deg. Speed and rate are choices, not from a standard.
schema_version: 1
name: ramp_steer_rollover
description: Steering-wheel ramp of 5 deg/s at 60 km/h until rollover.
duration: 34.0               # s
initial_speed: 16.6667       # m/s (60 km/h)
driver:
  steering:
    kind: table
    angle_deg: [[0.0, 0.0], [2.0, 0.0], [32.0, 150.0]]
  pedals: {kind: speed_controller, speed: [[0.0, 16.6667]]}
output_rate_hz: 200.0
