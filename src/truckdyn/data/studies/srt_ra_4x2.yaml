# Static rollover threshold and rearward amplification of the reference 4x2 tractor
# semi-trailer (lumped chassis, as shipped) over a 3 x 3 x 3 grid: the trailer payload's CG
# height, the trailer frame's torsional rigidity GJ and the fifth wheel's roll lash.
# 27 runs, each the steady model's SRT and the SAE J2179 single lane change; about a minute
# on a two-core laptop: `truckdyn study srt_ra_4x2 -o results/srt_ra_4x2`.
schema_version: 1
name: srt_ra_4x2
description: SRT and rearward amplification of the 4x2 over payload CG height x trailer GJ x fifth-wheel lash
vehicle: tractor_semitrailer_4x2
manoeuvres: [sae_j2179_single_lane_change]
parameters:
  # the shipped 2.39 m (derived from a 350 kg/m³ load on the 1.30 m deck) and a load
  # 0.3 m lower or 0.2 m higher (guess: a denser or a lighter load of the same mass)
  - path: units[trailer].payload[cargo].cg[2]
    values: [2.09, 2.39, 2.59]
  # the shipped effective 1.0e6 N m²/rad (guess) and a factor of 3 either side (guess:
  # the spread of open-section trailer frames)
  - path: units[trailer].chassis.GJ
    values: [3.3e5, 1.0e6, 3.0e6]
  # no lash, the shipped 0.5 deg (guess) and a worn coupling's 1.5 deg (guess)
  - path: couplings[0].lash_deg
    values: [0.0, 0.5, 1.5]
outputs:
  - {name: srt_g, kind: srt}
  - {name: rearward_amplification, kind: rearward_amplification}
  - {name: trailer_ltr_max, kind: ltr, unit: trailer}
  - {name: trailer_roll_peak, kind: channel, channel: trailer.chassis.cg.roll, stat: abs_max}
