# Validation manoeuvre (docs/validation.md): double lane change at about 60 km/h, open loop on a
# steering-wheel angle table with peaks of about +-100 deg, like the measured one.
# SYNTHETIC table, not a measurement: the curvature of the ISO 3888-1 lane-centre path
# (lanes from x = 15 m, offset 3.5 m between centre lines) at 60 km/h, times a 4 m wheelbase and
# a steering ratio of 20, read 0.3 s ahead (the driver steers before the path bends), scaled to
# a largest peak of 100 deg and sampled at 40 points. Speed held by the speed controller.
schema_version: 1
name: double_lane_change_60kmh
description: Double lane change at 60 km/h, open-loop steering-wheel table (synthetic, +-100 deg).
duration: 10.0               # s
initial_speed: 16.6667       # m/s (60 km/h)
driver:
  steering:
    kind: table
    angle_deg:               # [t s, steering-wheel angle deg], positive = left
      - [0.00, 0.0]
      - [1.30, 0.0]
      - [1.40, 0.0]
      - [1.51, 6.4]
      - [1.63, 44.6]
      - [1.74, 66.7]
      - [1.86, 75.0]
      - [1.97, 71.8]
      - [2.09, 59.6]
      - [2.20, 40.7]
      - [2.32, 17.7]
      - [2.43, -7.0]
      - [2.55, -31.1]
      - [2.66, -52.0]
      - [2.78, -67.5]
      - [2.89, -74.9]
      - [3.01, -71.9]
      - [3.12, -56.1]
      - [3.24, -25.0]
      - [3.35, 0.0]
      - [4.75, 0.0]
      - [4.85, -29.5]
      - [4.94, -73.1]
      - [5.04, -95.5]
      - [5.14, -100.0]
      - [5.24, -90.2]
      - [5.33, -69.3]
      - [5.43, -40.9]
      - [5.53, -8.2]
      - [5.62, 25.3]
      - [5.72, 56.3]
      - [5.82, 81.2]
      - [5.91, 96.8]
      - [6.01, 99.7]
      - [6.11, 86.4]
      - [6.21, 53.5]
      - [6.30, 2.8]
      - [6.40, 0.0]
      - [7.00, 0.0]
      - [10.00, 0.0]
  pedals: {kind: speed_controller, speed: [[0.0, 16.6667]]}
output_rate_hz: 250.0
