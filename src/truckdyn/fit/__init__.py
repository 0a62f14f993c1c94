"""Parameter identification: vehicle-file values fitted to measured time histories
(:func:`truckdyn.fit.identify.fit`, ``truckdyn fit``; docs/fit.md)."""
