"""The flat coefficient vector of a Magic Formula tyre: names, defaults and indices.

``P.NAME`` is the index of parameter ``NAME`` in a tyre's ``params`` vector (an ``IntEnum``,
usable as a constant inside Numba kernels). Values are SI (after the file's ``[UNITS]``).
A parameter a file does not give takes its default: scale factors 1, ``PKY4`` 2 (MF 5.2),
``Q_RE0`` 1, wide input ranges, everything else 0. The ``SIMPLE_*`` entries hold the
parameters of the linear and Fiala models (:mod:`truckdyn.tyres.simple`), which share the
vector's layout so that the vertical and transient kernels read every model alike.
"""

from __future__ import annotations

import math
from enum import IntEnum

KIND_MF = 0
KIND_LINEAR = 1
KIND_FIALA = 2

_SCALING = (
    "LFZO LCX LMUX LEX LKX LHX LVX LCY LMUY LEY LKY LHY LVY LTR LRES LXAL LYKA LVYKA LS LKYC "
    "LKZC LVMX LMX LMY LMP LGAX LGAY LGAZ LSGKP LSGAL"
).split()

# parameters of the simple models (linear, Fiala); never read from a .tir file
SIMPLE_NAMES: tuple[str, ...] = tuple(
    "SIMPLE_KX SIMPLE_KY SIMPLE_MUX SIMPLE_MUY SIMPLE_SLIDE SIMPLE_TRAIL SIMPLE_RR "
    "SIMPLE_SIGMA_X SIMPLE_SIGMA_Y".split()
)

PARAM_NAMES: tuple[str, ...] = tuple(
    (
        # model, dimension, operating conditions, vertical, structural
        "LONGVL VXLOW UNLOADED_RADIUS WIDTH RIM_RADIUS INFLPRES NOMPRES "
        "FNOMIN VERTICAL_STIFFNESS VERTICAL_DAMPING BREFF DREFF FREFF Q_RE0 Q_V1 Q_V2 Q_FZ1 "
        "Q_FZ2 Q_FCX Q_FCY Q_CAM PFZ1 BOTTOM_OFFST BOTTOM_STIFF "
        "LONGITUDINAL_STIFFNESS LATERAL_STIFFNESS PCFX1 PCFX2 PCFX3 PCFY1 PCFY2 PCFY3 "
        # ranges
        "PRESMIN PRESMAX FZMIN FZMAX KPUMIN KPUMAX ALPMIN ALPMAX CAMMIN CAMMAX "
        # longitudinal
        "PCX1 PDX1 PDX2 PDX3 PEX1 PEX2 PEX3 PEX4 PKX1 PKX2 PKX3 PHX1 PHX2 PVX1 PVX2 "
        "PPX1 PPX2 PPX3 PPX4 RBX1 RBX2 RBX3 RCX1 REX1 REX2 RHX1 PTX1 PTX2 PTX3 "
        # overturning
        "QSX1 QSX2 QSX3 QSX4 QSX5 QSX6 QSX7 QSX8 QSX9 QSX10 QSX11 QSX12 QSX13 QSX14 PPMX1 "
        # lateral
        "PCY1 PDY1 PDY2 PDY3 PEY1 PEY2 PEY3 PEY4 PEY5 PKY1 PKY2 PKY3 PKY4 PKY5 PKY6 PKY7 "
        "PHY1 PHY2 PHY3 PVY1 PVY2 PVY3 PVY4 PPY1 PPY2 PPY3 PPY4 PPY5 "
        "RBY1 RBY2 RBY3 RBY4 RCY1 REY1 REY2 RHY1 RHY2 RVY1 RVY2 RVY3 RVY4 RVY5 RVY6 PTY1 PTY2 "
        # rolling
        "QSY1 QSY2 QSY3 QSY4 QSY5 QSY6 QSY7 QSY8 "
        # aligning
        "QBZ1 QBZ2 QBZ3 QBZ4 QBZ5 QBZ9 QBZ10 QCZ1 QDZ1 QDZ2 QDZ3 QDZ4 QDZ6 QDZ7 QDZ8 QDZ9 "
        "QDZ10 QDZ11 QEZ1 QEZ2 QEZ3 QEZ4 QEZ5 QHZ1 QHZ2 QHZ3 QHZ4 PPZ1 PPZ2 SSZ1 SSZ2 SSZ3 SSZ4 "
    ).split()
    + _SCALING
    + list(SIMPLE_NAMES)
)

P = IntEnum("P", PARAM_NAMES, start=0)
P.__doc__ = "Index of each Magic Formula parameter in a tyre's flat ``params`` vector."
N_PARAMS = len(PARAM_NAMES)

DEFAULTS: dict[str, float] = {
    **dict.fromkeys(PARAM_NAMES, 0.0),
    **dict.fromkeys(_SCALING, 1.0),
    "PKY4": 2.0,
    "SIMPLE_SLIDE": 1.0,
    "Q_RE0": 1.0,
    "VXLOW": 1.0,
    "FZMAX": math.inf,
    "PRESMAX": math.inf,
    "KPUMIN": -1.5,
    "KPUMAX": 1.5,
    "ALPMIN": -math.pi / 2,
    "ALPMAX": math.pi / 2,
    "CAMMIN": -math.pi / 2,
    "CAMMAX": math.pi / 2,
}

REQUIRED: dict[str, str] = {  # parameter: the section it belongs in
    "UNLOADED_RADIUS": "DIMENSION",
    "FNOMIN": "VERTICAL",
    "VERTICAL_STIFFNESS": "VERTICAL",
    "LONGVL": "MODEL",
    "PCX1": "LONGITUDINAL_COEFFICIENTS",
    "PDX1": "LONGITUDINAL_COEFFICIENTS",
    "PKX1": "LONGITUDINAL_COEFFICIENTS",
    "PCY1": "LATERAL_COEFFICIENTS",
    "PDY1": "LATERAL_COEFFICIENTS",
    "PKY1": "LATERAL_COEFFICIENTS",
    "QCZ1": "ALIGNING_COEFFICIENTS",
}
