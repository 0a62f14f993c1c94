# Sleeper cabin of a cab-over tractor, mounted as EU cab-overs are: four sprung corners with
# dampers and a levelling valve (ContiTech cab air springs; A. Gross, R. Van Wynsberghe,
# SAE 2001-01-2708), located at the front by pivots on the arms of a U-shaped anti-roll
# tube and at the rear by two lateral links (MANC). Positions relative to the mount, which
# the unit gives: the centre of the front corner pair.
# MANC: M. Gentner (e:fs TechHub), "MAN Cabin Model V1.0 - only concept", 2022, file
#   Scripts_Data/Cabin Coupling/MAN_Cabin.m of github.com/KoueKoffie-MW/
#   Simscape-Vehicle-Template---EU-Truck-Model @de4b927: a MAN heavy-truck cab's mass,
#   inertias, strut and link positions, spring and damper tables; their own origin is not
#   stated (medium confidence). Its spring tables do not say which way is compression, so
#   two-way values below are the mean of the two ways.
schema_version: 1
mass: 1300.0                    # guess: MANC 1 242.6 kg; 1 300 keeps the tractor's curb mass and axle loads
cg: [0.83, 0.0, 1.00]           # x found (MANC: 0.83 m behind the front struts, 0.97 ahead of the rear);
                                # z derived (MANC: 1.02 / 1.08 m above the front / rear strut tops)
inertia: [1559.0, 1332.0, 1545.0]  # derived: MANC 1 490 / 1 273 / 1 476 kg m² scaled to 1 300 kg
front:
  x: 0.0
  y: 0.655                      # found (MANC)
  spring: {kind: linear, rate: 2.7e4}   # derived: MANC table 13.5 kN/m one way, 40 the other (first 10 mm)
  damper:                       # derived: MANC table, the two ways' mean (250, 910, 1 855, 3 010 N)
    kind: table
    table: [[-0.39, -3010.0], [-0.26, -1855.0], [-0.13, -910.0], [-0.052, -250.0], [0.0, 0.0],
            [0.052, 250.0], [0.13, 910.0], [0.26, 1855.0], [0.39, 3010.0]]
  # found (MANC): the table stiffens to 240-660 kN/m between 25 and 35 mm one way and
  # reaches a hard stop at 37 mm the other; rate: its 30-35 mm slope
  bump_stops: {bump: 0.035, rebound: 0.035, rate: 6.6e5}
rear:
  x: 1.80                       # found (MANC: struts 1.80 m apart fore-aft)
  y: 0.525                      # found (MANC, frame side; 0.600 at the cab: the struts' lean is left out)
  z: -0.06                      # found (MANC: rear strut tops 59 mm below the front ones)
  spring: {kind: linear, rate: 1.7e4}   # derived: MANC table 12.5-13.8 kN/m one way, 20-21 the other
  damper:                       # derived: MANC table, the two ways' mean (120, 445, 1 120, 1 500 N)
    kind: table
    table: [[-0.39, -1500.0], [-0.26, -1120.0], [-0.13, -445.0], [-0.052, -120.0], [0.0, 0.0],
            [0.052, 120.0], [0.13, 445.0], [0.26, 1120.0], [0.39, 1500.0]]
  # found (MANC): 85 -> 380 kN/m between 30 and 40 mm one way, a hard stop at 30-40 mm the
  # other; rate: its 35-40 mm slope
  bump_stops: {bump: 0.035, rebound: 0.035, rate: 3.8e5}
# Front pivots (MANC: the anti-roll tube's two fore-aft arms locate the cab; no rates given,
# only concept tuning springs of 20-50 kN/m). Guess: a rubber pivot bushing, 2 MN/m radially,
# loss factor 0.1 at the cab's ~9 Hz lateral mode (c = 0.1 k / omega)
front_pivots: {longitudinal: 2.0e6, lateral: 2.0e6, damping: 3.5e3}
# Rear lateral links, per side (MANC: two links 0.25 m long; its 25 kN/m springs stand in
# for guide links, "to be changed to guide elements"). Guess: a steel link between two
# rubber bushings as the pivots' in series, 1 MN/m; damping as the pivots' (same loss factor)
rear_lateral: {rate: 1.0e6, damping: 1.75e3}
# derived: MANC's anti-roll tube (steel, 55 mm OD, 45 mm ID, G 79 GPa: GJ 39.2 kN m²)
# twisted over the 1.15 m between its arms by 0.35 m arms at +-0.576 m: GJ/L (2y/l)²;
# arms and bushings rigid, so an upper bound
roll_stiffness: 3.7e5
levelling: {time_constant: 7.5} # guess: a levelling valve, 5-10 s (SAE 2001-01-2708: valves hold the design height)
