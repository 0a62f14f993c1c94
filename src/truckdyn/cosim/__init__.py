"""Co-simulation: the vehicle stepped from a host's loop (:class:`Cosim`) and exported as an
FMI 2.0 co-simulation FMU (:func:`truckdyn.cosim.fmu.build_fmu`, needs the ``fmu`` extra)."""

from truckdyn.lazy import lazy_exports

__getattr__, __dir__ = lazy_exports(
    __name__, {"Cosim": "truckdyn.cosim.step", "CosimError": "truckdyn.cosim.step"}
)

__all__ = ["Cosim", "CosimError"]
