# Monte Carlo of the 4x2 tractor semi-trailer's static rollover threshold over the trailer
# payload's placement and mass: a Latin hypercube of 24 draws (seed 17), the steady model only
# (no time simulation), so each run takes about a second.
schema_version: 1
name: payload_monte_carlo_4x2
description: SRT of the 4x2 over uncertain payload mass, CG height and CG station (Latin hypercube)
vehicle: tractor_semitrailer_4x2
parameters:
  # the shipped 25.8 t (derived, a 40 t combination) give or take a pallet row (guess)
  - path: units[trailer].payload[cargo].mass
    distribution: {kind: normal, mean: 25800.0, std: 1000.0}
  # the shipped 2.39 m (derived) within a load 0.3 m lower or higher (guess)
  - path: units[trailer].payload[cargo].cg[2]
    distribution: {kind: uniform, low: 2.09, high: 2.69}
  # the shipped 6.80 m station (derived, the load centred on the deck) most likely, a
  # load pushed forward or rearward by up to 0.4 m (guess)
  - path: units[trailer].payload[cargo].cg[0]
    distribution: {kind: triangular, low: 6.40, mode: 6.80, high: 7.20}
sampling: {kind: latin_hypercube, draws: 24, seed: 17}
outputs:
  - {name: srt_g, kind: srt}
  - {name: trailer_roll_at_0_3g, kind: steady, ay_g: 0.3, unit: trailer, quantity: roll}
