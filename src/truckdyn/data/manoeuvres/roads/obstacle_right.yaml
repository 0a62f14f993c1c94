# A trapezium bump under the right track only (docs/validation.md). The reference obstacle's size is
# not known to us: 5 cm high, 0.5 m ramps and a 0.5 m plateau are guesses of a typical test bump.
schema_version: 1
name: obstacle_right
description: Flat road with a 5 cm trapezium bump under the right wheels at x = 30 m.
profiles:
  - {kind: trapezium, side: right, x_start: 30.0, ramp_up: 0.5, plateau: 0.5, ramp_down: 0.5,
     height: 0.05}
