# Steady-state circular test, ISO 14792 (constant radius, speed increased step by step): a
# 100 m radius turning left, closed loop on the circle; the speed rises in steps of 20 s
# (3 s ramps) through 20, 30, 40, 50, 55, 60 and 65 km/h (0.03 to 0.33 g). Read the steady
# values at the end of each step. The run ends early if the vehicle rolls over.
schema_version: 1
name: steady_circle_iso14792
description: 100 m radius left, speed steps 20 to 65 km/h, closed-loop path and speed.
duration: 140.0              # s
initial_speed: 5.5556        # m/s (20 km/h)
driver:
  steering:
    kind: path_follower
    path: {kind: circle, radius: 100.0, direction: left, entry_length: 30.0, laps: 3.5}
  pedals:
    kind: speed_controller
    speed:                   # [t s, m/s]: 20, 30, 40, 50, 55, 60, 65 km/h
      - [0.0, 5.5556]
      - [20.0, 5.5556]
      - [23.0, 8.3333]
      - [40.0, 8.3333]
      - [43.0, 11.1111]
      - [60.0, 11.1111]
      - [63.0, 13.8889]
      - [80.0, 13.8889]
      - [83.0, 15.2778]
      - [100.0, 15.2778]
      - [103.0, 16.6667]
      - [120.0, 16.6667]
      - [123.0, 18.0556]
      - [140.0, 18.0556]
output_rate_hz: 100.0
