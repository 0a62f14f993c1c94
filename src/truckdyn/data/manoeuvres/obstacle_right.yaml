# Validation manoeuvre (docs/validation.md): a trapezium obstacle under the right wheels only, at a
# nearly constant speed. 30 km/h is a guess (the reference speed is not known to us). The run
# stops when the front axle is 50 m past the bump: the last trailer axle (about 14 m behind the
# front axle on the shipped tractor-semitrailers) has crossed it and the response has decayed.
schema_version: 1
name: obstacle_right
description: Right-side trapezium bump (5 cm) at about 30 km/h, held by the speed controller.
duration: 12.0               # s (upper bound; the stop condition ends it)
initial_speed: 8.3333        # m/s (30 km/h)
road: {include: roads/obstacle_right.yaml}
driver:
  pedals: {kind: speed_controller, speed: [[0.0, 8.3333]]}
stop: {x_above: 80.0}        # m, front-axle x
output_rate_hz: 250.0
