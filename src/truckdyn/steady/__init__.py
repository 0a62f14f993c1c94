"""Steady turning and the static rollover threshold: :mod:`.vehicle` compiles a combination
(from :mod:`truckdyn.assemble.statics`), :mod:`.solve` finds its equilibrium, :mod:`.results`
reads it, :mod:`.rollover` ramps it to the SRT."""
