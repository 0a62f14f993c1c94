# A two-axle truck for closed forms (truckdyn validate): one sprung box on springs, anti-roll
# bars and tyres far stiffer than any real ones, so it rolls over as a rigid body at
# a_y / g = T / (2 h). Every value is chosen for the check, not taken from a vehicle.
schema_version: 1
name: rigid_truck
units:
  - name: truck
    kind: rigid_truck
    chassis: {kind: rigid, length: 8.0, neutral_axis_height: 0.9}
    masses:
      - {name: body, mass: 10000.0, cg: [4.0, 0.0, 1.6], inertia: [1.0e4, 1.0e5, 1.0e5]}
    axles:
      - name: front
        kind: trailer
        x: 2.0
        z: 0.5
        track: 2.0
        tyre: {file: rigid_tyre.tir}
        unsprung_mass: 1.0
        roll_inertia: 1.0
        wheel_spin_inertia: 1.0
        suspension:
          spring: {kind: linear, rate: 1.0e10}
          spring_spacing: 1.0
          damper: {kind: linear, rate: 1.0e4}
          damper_spacing: 1.0
          bump_stops: {bump: 1.0, rebound: 1.0, rate: 1.0e6}
          anti_roll_stiffness: 1.0e12
          roll_centre_height: 0.6
      - name: rear
        kind: trailer
        x: 6.0
        z: 0.5
        track: 2.0
        tyre: {file: rigid_tyre.tir}
        unsprung_mass: 1.0
        roll_inertia: 1.0
        wheel_spin_inertia: 1.0
        suspension:
          spring: {kind: linear, rate: 1.0e10}
          spring_spacing: 1.0
          damper: {kind: linear, rate: 1.0e4}
          damper_spacing: 1.0
          bump_stops: {bump: 1.0, rebound: 1.0, rate: 1.0e6}
          anti_roll_stiffness: 1.0e12
          roll_centre_height: 0.6
