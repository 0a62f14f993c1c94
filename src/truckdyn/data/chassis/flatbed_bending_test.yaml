# Bending test of the flatbed chassis (flatbed.yaml) -- SYNTHETIC, NOT MEASURED.
# The readings were generated from flatbed.yaml's properties (EI_vertical
# [[0, 1.98e7], [2.0, 9.3e7]] N m^2) by truckdyn's own beam solver: chassis on rigid
# supports at the kingpin (1.60 m) and the middle tridem axle centre (9.23 m), readings
# rounded to a dial gauge's 0.01 mm. tests/chassis/test_identify.py regenerates them and
# checks that `truckdyn chassis identify` gives flatbed.yaml's EI back within that rounding.
#
# Stations x in m from the chassis front end; ISO z up: loads fz in N (negative = down),
# deflection in m (the z displacement each gauge reads, negative where the chassis sags).
# The gauges over the two suspension centres set the reference line (here they read 0).
schema_version: 1
test: bending
name: flatbed bending test
description: >-
  13.6 m flatbed semi-trailer chassis resting on its kingpin and middle tridem axle
  centres; a 50 kN test load at mid-span, then on the front overhang (the rear is held down
  by the trailer's own weight on the axle stand); six dial gauges plus one over each
  suspension centre.
chassis_length: 13.6
supports: [1.6, 9.23]
sections: [0.0, 2.0]           # the gooseneck (first 2.0 m) and the main beams
load_cases:
  - name: 50 kN at 5.0 m (mid-span)
    loads:
      - {x: 5.0, fz: -50000.0}
    gauges:
      - {x: 0.0, deflection: 0.00334}
      - {x: 1.0, deflection: 0.00125}
      - {x: 1.6, deflection: 0.0}
      - {x: 3.5, deflection: -0.00348}
      - {x: 5.5, deflection: -0.00489}
      - {x: 7.5, deflection: -0.00302}
      - {x: 9.23, deflection: 0.0}
      - {x: 13.6, deflection: 0.00815}
  - name: 50 kN at 0.3 m (front overhang)
    loads:
      - {x: 0.3, fz: -50000.0}
    gauges:
      - {x: 0.0, deflection: -0.00690}
      - {x: 1.0, deflection: -0.00215}
      - {x: 1.6, deflection: 0.0}
      - {x: 3.5, deflection: 0.00237}
      - {x: 5.5, deflection: 0.00262}
      - {x: 7.5, deflection: 0.00150}
      - {x: 9.23, deflection: 0.0}
      - {x: 13.6, deflection: -0.00400}
