"""Physical constants shared by every layer (SI units)."""

G = 9.81
"""m/s², the acceleration of gravity, along −z (ISO 8855). The model runs with it and the
metrics normalise by it (a_y in g), so that a threshold in g is the model's own; the standard
value 9.80665 m/s² (ISO 80000-3) differs by 0.035 %."""
