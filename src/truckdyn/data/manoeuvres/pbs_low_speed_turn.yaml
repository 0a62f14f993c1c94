# PBS low-speed 90 deg turn (low-speed swept path, frontal and tail swing): the outer wheel of
# the steer axle runs on a 12.5 m radius, no entry spiral, 5 km/h (the PBS upper limit); 60 ft
# straight in and 105 ft out (US studies). Closed loop with a short preview (3 m) so that the
# follower does not cut the corner.
schema_version: 1
name: pbs_low_speed_turn
description: PBS 90 deg low-speed turn, outer steer wheel on 12.5 m, 5 km/h, closed loop.
duration: 52.0               # s
initial_speed: 1.3889        # m/s (5 km/h)
driver:
  steering:
    kind: path_follower
    path: {kind: pbs_turn_90, outer_wheel_radius: 12.5, entry_length: 18.288, exit_length: 32.004}
    preview_min: 3.0
  pedals: {kind: speed_controller, speed: [[0.0, 1.3889]]}
output_rate_hz: 100.0
