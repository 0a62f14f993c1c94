"""Co-simulation: the vehicle stepped from a host's loop (:class:`Cosim`) and exported as an
FMI 2.0 co-simulation FMU (:func:`truckdyn.cosim.fmu.build_fmu`, needs the ``fmu`` extra)."""

from .step import Cosim, CosimError

__all__ = ["Cosim", "CosimError"]
