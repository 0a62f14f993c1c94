# Steer axle module: 7.5 t rigid beam on parabolic leaf springs, single tyres.
# Numbers from docs/vehicle-data.md (§1.1, §1.2, §1.4, §1.8); each line says its source
# key and confidence: found = stated by the source, derived = computed from found values,
# guess = typical value. The axle's station x and name are given where it is mounted.
schema_version: 1
kind: steer
z: 0.513                # loaded radius of the shipped tyre file at 35.1 kN (derived here, truckdyn.tyres.radii)
track: 2.05             # wheel centres (guess, §1.1)
tyres: single
tyre: {file: CityBus_Pac02Tire.tir}   # 315/80 R22.5, the sheet's fitment (guess, §1.4; TIR)
unsprung_mass: 600.0    # beam, hubs, brakes, 2 wheels (guess, §1.2)
roll_inertia: 630.4     # 600 kg at half-track 1.025 m, an upper bound (derived here)
wheel_spin_inertia: 14.9  # tyre + rim (found, VEC)
suspension:
  spring: {kind: linear, rate: 3.0e5}    # per side (found, LHV)
  spring_spacing: 0.85                   # (found, LHV)
  damper: {kind: linear, rate: 1.5e4}    # linear equivalent per side (found, LHV)
  damper_spacing: 1.00                   # (found, LHV)
  bump_stops: {bump: 0.08, rebound: 0.08, rate: 2.0e6}  # travel (found, CHK); rate (guess, not in the sheet)
  anti_roll_stiffness: 2.0e5             # auxiliary, bar + bushings (found, LHV)
  roll_centre_height: 0.60               # (guess, §1.1)
steering:
  ratio: 20.0                            # steering wheel : road wheel (guess, §1.8; STR 15-25)
  max_angle_deg: 45.0                    # inner wheel (guess, §1.8)
brake:
  gain: 2.8e4          # N m per axle at full pedal: 0.8 g with static load shares (derived, §1.8)
  dead_time: 0.10      # pneumatic dead time, tractor (guess, §1.8)
  time_constant: 0.25  # first-order build-up (guess, §1.8)
