# Trailer axle module: 9 t air-sprung trailer axle (BPW-type), single wide tyres.
# Numbers from docs/vehicle-data.md (§1.8, §1.9, §1.10); source key and confidence on
# each line (found / derived / guess). Station x and name: where it is mounted.
schema_version: 1
kind: trailer
z: 0.452                # loaded radius of the shipped tyre file at 37.1 kN (derived here, truckdyn.tyres.radii)
track: 2.065            # (found, CHK)
tyres: single
# The sheet's 385/65 R22.5 (guess, §1.9) is not shipped; the closest shipped truck tyre:
# The file has no rolling resistance (QSY1 = 0: trailer axles would carry no Fx). C_rr 0.0055
# (found): the EU VECTO declaration's standard trailer tyre (385/65 R22.5, 37.5 kN test load;
# Regulation (EU) 2017/2400), mid-band of EU tyre-label class C for C3 tyres (5.1-6.0 kg/t,
# Regulation (EC) 1222/2009 Annex I Part A), the class of most 385/65 R22.5 trailer tyres on
# the EU EPREL register (Nokian E-Truck Trailer, Dunlop SP282, Fulda Variotonn, Kumho KLT03).
tyre: {file: 335_65R22_5_G275MSA_95psi.tir, rolling_resistance: 0.0055}   # (TIR; VECT, EUL, EPREL)
unsprung_mass: 550.0    # per axle (guess, §1.9)
roll_inertia: 586.3     # 550 kg at half-track 1.0325 m (derived here)
wheel_spin_inertia: 16.3  # tyre + rim (found, CHK)
suspension:
  spring: {kind: linear, rate: 3.94e5}   # air spring per side (found, LHV)
  spring_spacing: 1.30                   # (guess, §1.10)
  damper: {kind: linear, rate: 2.0e4}    # per side (found, LHV)
  damper_spacing: 1.00                   # all axles (found, LHV, §1.1)
  bump_stops: {bump: 0.08, rebound: 0.08, rate: 2.0e6}  # travel (found, CHK); rate (guess, not in the sheet)
  # axle roll stiffness 1.5 MN m/rad (found, GHZ) less the springs' 3.94e5 x 1.30^2 / 2:
  anti_roll_stiffness: 1.167e6           # (derived here)
  roll_centre_height: 0.70               # (derived, §1.10)
  levelling: {time_constant: 7.5}        # (guess: the 5-10 s of §1.5)
brake:
  gain: 3.0e4          # N m per axle at full pedal (derived, §1.8)
  dead_time: 0.25      # trailer (guess, §1.8: 0.20-0.30 s)
  time_constant: 0.25  # (guess, §1.8)
