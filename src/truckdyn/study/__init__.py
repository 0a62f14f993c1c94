"""Studies: many runs of a study file (:mod:`truckdyn.describe.study`) spread over a Dask
cluster, each written atomically under its id, their summary table and figures.

The highest layer below the command line: it drives the run and analysis layers. A local
cluster by default, any Dask scheduler's address for a real one (``docs/studies.md``).
"""
