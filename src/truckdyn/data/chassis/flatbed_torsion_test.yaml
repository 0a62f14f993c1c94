# Torsion test of the flatbed chassis (flatbed.yaml) -- SYNTHETIC, NOT MEASURED.
# The readings were generated from flatbed.yaml's properties (GJ 1.0e6 N m^2/rad, track
# 2.065 m) by truckdyn's own beam solver: chassis held in roll at the kingpin (1.60 m,
# test fifth-wheel plate locked) and at the middle tridem axle (9.23 m, suspension
# blocked), an 80 mm shim under its left wheel; the load-cell change rounded to 1 N, the
# inclinometers to 0.01 deg. tests/chassis/test_identify.py regenerates them and checks that
# `truckdyn chassis identify` gives flatbed.yaml's GJ back within that rounding.
#
# Stations x in m from the chassis front end; roll angles ISO (positive left side up),
# here in degrees (roll_deg; roll would be rad), zeroed before the shim went in.
schema_version: 1
test: torsion
name: flatbed torsion test
description: >-
  13.6 m flatbed semi-trailer chassis twisted between its kingpin and its middle tridem
  axle by an 80 mm shim under the left wheel of that axle; load cells under both wheels,
  inclinometers along the chassis.
chassis_length: 13.6
supports: [1.6, 9.23]
track: 2.065
shim_at: rear
shim_side: left
shim_height: 0.08
load_cell_change: 2459.0
inclinometers:
  - {x: 1.6, roll_deg: 0.00}
  - {x: 3.5, roll_deg: 0.55}
  - {x: 5.5, roll_deg: 1.13}
  - {x: 7.5, roll_deg: 1.72}
  - {x: 9.23, roll_deg: 2.22}
sections: [0.0, 3.5, 5.5, 7.5]
