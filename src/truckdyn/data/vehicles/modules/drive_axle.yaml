# Drive axle module: 11.5 t air-sprung drive axle with twin tyres.
# Numbers from docs/vehicle-data.md (§1.1, §1.2, §1.4, §1.8); source key and
# confidence on each line (found / derived / guess). Station x and name: where it is mounted.
schema_version: 1
kind: drive
z: 0.523                # loaded radius of the shipped tyre file at 25.0 kN per tyre (derived here, truckdyn.tyres.radii)
track: 1.82             # between twin-pair centres (derived, §1.1 from LHV)
tyres: twin
twin_spacing: 0.35      # twin tyres centre to centre (guess, §1.1)
tyre: {file: CityBus_Pac02Tire.tir}   # 315/80 R22.5 (guess, §1.4; TIR)
unsprung_mass: 1100.0   # incl. 4 wheels (guess, §1.2)
roll_inertia: 910.9     # 1 100 kg at half-track 0.91 m (derived here)
wheel_spin_inertia: 14.9  # per tyre + rim (found, VEC)
suspension:
  spring: {kind: linear, rate: 3.2e5}    # air spring per side (found, LHV)
  spring_spacing: 0.85                   # (guess, §1.1)
  damper: {kind: linear, rate: 1.5e4}    # per side (found, LHV)
  damper_spacing: 1.00                   # (found, LHV)
  bump_stops: {bump: 0.08, rebound: 0.08, rate: 2.0e6}  # travel (found, CHK); rate (guess, not in the sheet)
  anti_roll_stiffness: 5.0e5             # auxiliary (found, LHV)
  roll_centre_height: 0.80               # (derived, §1.1)
  levelling: {time_constant: 7.5}        # levelling valve (guess: the 5-10 s of §1.5)
brake:
  gain: 4.0e4          # N m per axle at full pedal (derived, §1.8)
  dead_time: 0.10      # (guess, §1.8)
  time_constant: 0.25  # (guess, §1.8)
