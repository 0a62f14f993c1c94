# 3-axle curtain-sider semi-trailer, 13.6 m, air-sprung tridem, 25.8 t payload (40 t
# combination). Numbers from docs/vehicle-data.md §1.9, §1.10, §2 (source key and
# confidence on each line). Stations x from the front of the body: kingpin 1.60 m (found,
# LHV), tridem 1.60 + 6.32 / 7.63 / 8.94 = 7.92 / 9.23 / 10.54 m (found, CHK).
# Tare 6 500 kg (guess, in range): 3 axles of 550 kg + chassis and body 4 850 kg at 5.40 m
# behind the kingpin, z 1.40 (guess), split below into the main beams and the rest.
schema_version: 1
kind: semitrailer
description: 13.6 m curtain-sider, air-sprung tridem 1.31 m, 25.8 t payload
chassis:
  kind: lumped                  # three masses, two torsion joints (docs/physics.md, modular vehicle)
  length: 13.6                  # (found, EU1)
  EI_vertical: [[0.0, 1.98e7], [2.0, 9.3e7]]  # light H500 beams, 0.25 m gooseneck over 2 m (derived / guess, §2)
  EI_lateral: 1.5e8             # frame with deck and outriggers (guess, §2)
  GJ: 1.0e6                     # effective (guess, §1.10, §2)
  mass_per_length: 84.0         # two light main beams (derived, §2)
  neutral_axis_height: 1.05     # deck 1.30 m (LHV) less half the 0.50 m beam depth
  # three equal spans of the frame (derived: 4, 6, 8 and 12 equal spans, the beam too, are
  # statically stable; joints at the thirds of kingpin -> tridem centre, 4.143 and 6.687 m,
  # left a 2.5 m middle span with no suspension whose payload, above its joints, leaned
  # onto the fifth wheel's lash at rest: a divergence of 0.60 1/s). Each joint is the frame
  # between its spans' midpoints: 221 kN m/rad each (assemble.statics.lumped_joint_stiffness).
  lumped: {bodies: 3}
  beam: {segments: 136}
masses:
  # chassis + body 4 850 kg at x 7.00, z 1.40 less the main beams (1 142.4 kg at 6.80, z
  # 1.05) (derived here); inertia: §1.9 laden sprung inertia less the payload box, the
  # beams and parallel-axis terms (derived here)
  - name: body
    mass: 3707.6
    cg: [7.0616, 0.0, 1.5078]
    inertia: [3981.0, 58509.0, 59581.0]
payload:
  # 25 800 kg at 350 kg/m³ on the 1.30 m deck: block 13.6 x 2.48 x 2.19 m, CG 5.20 m behind
  # the kingpin, z 2.39 (derived, §1.9 from LHV)
  - {name: cargo, mass: 25800.0, cg: [6.80, 0.0, 2.39], box: [13.6, 2.48, 2.19]}
axles:
  - {name: axle1, x: 7.92, include: ../modules/trailer_axle.yaml}
  - {name: axle2, x: 9.23, include: ../modules/trailer_axle.yaml}
  - {name: axle3, x: 10.54, include: ../modules/trailer_axle.yaml}
axle_groups:
  - {name: tridem, axles: [axle1, axle2, axle3]}
