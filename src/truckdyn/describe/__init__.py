"""Describe: the input files' schemas (vehicle, manoeuvre, road, driver, chassis case, field
test), their validation with file-and-key errors, and the shipped files' locations.

The lowest layer of describe → compile (:mod:`truckdyn.assemble`) → run → look: it imports
nothing of truckdyn above it. Formats: ``docs/file-formats.md``.
"""
