"""The FMU's Python side (pythonfmu's ``Fmi2Slave``): a :class:`~truckdyn.cosim.Cosim` behind
the FMI 2.0 co-simulation interface. The FMU's script subclasses :class:`Base`; its resources
hold ``truckdyn_fmu.pickle`` (:func:`truckdyn.cosim.fmu.build_fmu` writes it): the vehicle, its
``.tir`` files, the road, the internal step and the chosen inputs and outputs.

The vehicle is built (and the compiled loop loaded from Numba's cache) when the host leaves
initialization mode, after it set the parameters: ``payload_mass`` [kg] (every payload item
of the combination scaled alike), ``payload_cg_height`` [m] (every item moved up or down
alike, so the payload's CG is there) and ``initial_speed`` [m/s]. A bad input value, a value
reference the FMU has not, a communication step that is not a whole number of internal
steps, a run that ended: the (next) doStep returns ``fmi2Discard`` and is not taken, and the
log says why; never a crash of the host.
"""

from __future__ import annotations

import math
import pickle
from pathlib import Path
from xml.etree.ElementTree import Element, SubElement

from pythonfmu import Fmi2Causality, Fmi2Initial, Fmi2Slave, Fmi2Variability, Real
from pythonfmu.enums import Fmi2Status

CONFIG = "truckdyn_fmu.pickle"
BASE_UNITS = {
    "1": {},
    "m": {"m": "1"},
    "m/s": {"m": "1", "s": "-1"},
    "m/s^2": {"m": "1", "s": "-2"},
    "rad": {"rad": "1"},
    "rad/s": {"rad": "1", "s": "-1"},
    "N": {"kg": "1", "m": "1", "s": "-2"},
    "N m": {"kg": "1", "m": "2", "s": "-2"},
    "kg": {"kg": "1"},
}
"""The units the FMU's variables use, in SI base units (FMI 2.0 UnitDefinitions)."""


class UnitReal(Real):
    """A Real with its unit (pythonfmu writes none)."""

    def __init__(self, name: str, unit: str, **kwargs):
        super().__init__(name, **kwargs)
        self.unit = unit

    def to_xml(self) -> Element:
        node = super().to_xml()
        node.find("Real").set("unit", self.unit)
        return node


class Base(Fmi2Slave):
    """A truckdyn vehicle as an FMI 2.0 co-simulation slave (see the module docstring)."""

    author = "truckdyn"
    license = "BSD-3-Clause"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        config = pickle.loads((Path(self.resources) / CONFIG).read_bytes())
        self.modelName = config["model_name"]
        self.description = config["description"]
        self._config = config
        self._values = {}
        self.cosim = None
        self._refused = None
        for p in config["parameters"]:
            self._values[p["name"]] = p["start"]
            self._variable(p, Fmi2Causality.parameter, Fmi2Variability.fixed, Fmi2Initial.exact)
        for v in config["inputs"]:
            self._values[v["name"]] = v["start"]
            self._variable(v, Fmi2Causality.input, Fmi2Variability.continuous, None)
        for v in config["outputs"]:
            self._values[v["name"]] = 0.0
            self._variable(v, Fmi2Causality.output, Fmi2Variability.continuous, None)

    def _variable(self, spec: dict, causality, variability, initial) -> None:
        name = spec["name"]
        setter = None
        if causality != Fmi2Causality.output:

            def setter(value, name=name):
                self._values[name] = value

        self.register_variable(
            UnitReal(
                name,
                spec["unit"],
                causality=causality,
                variability=variability,
                initial=initial,
                description=spec["description"],
                getter=lambda: self._values[name],
                setter=setter,
            )
        )

    def to_xml(self, model_options: dict | None = None) -> Element:
        """pythonfmu's model description with the unit definitions and the initial unknowns
        (every output: computed at the end of initialization) that FMI 2.0 asks for."""
        options = {"canGetAndSetFMUstate": True, "canHandleVariableCommunicationStepSize": True}
        root = super().to_xml(options | (model_options or {}))
        units = Element("UnitDefinitions")
        used = sorted(
            {v["unit"] for k in ("parameters", "inputs", "outputs") for v in self._config[k]}
        )
        for name in used:
            unit = SubElement(units, "Unit", {"name": name})
            if BASE_UNITS.get(name):
                SubElement(unit, "BaseUnit", BASE_UNITS[name])
        cosim = list(root).index(root.find("CoSimulation"))
        root.insert(cosim + 1, units)  # the schema's order
        structure = root.find("ModelStructure")
        outputs = structure.find("Outputs")
        if outputs is not None:
            initial = SubElement(structure, "InitialUnknowns")
            for unknown in outputs:
                SubElement(initial, "Unknown", {"index": unknown.get("index")})
        return root

    # ------------------------------------------------------------------ FMI calls

    def _known(self, call: str, vrs) -> bool:
        """False (and the reason logged, and kept for the next doStep) for a value reference
        this FMU has not: pythonfmu turns an exception into fmi2Fatal and then releases the
        instance's Python objects, so that any later call on it, even fmi2FreeInstance,
        crashes the host."""
        unknown = [vr for vr in vrs if vr not in self.vars]
        if unknown:
            self._refused = (
                f"{call}: no variable with value reference {unknown[0]} (this FMU's are "
                f"0..{len(self.vars) - 1})"
            )
            self.log(self._refused, Fmi2Status.error)
        return not unknown

    def set_real(self, vrs, values):
        if self._known("setReal", vrs):
            super().set_real(vrs, values)

    def get_real(self, vrs):
        if self._known("getReal", vrs):
            return super().get_real(vrs)
        return [float(self.vars[vr].getter()) if vr in self.vars else math.nan for vr in vrs]

    def exit_initialization_mode(self):
        from truckdyn.cosim.fmu import start_cosim

        try:
            self.cosim = start_cosim(self._config, self._values, Path(self.resources))
            self._apply_inputs()
            self.cosim.evaluate()  # the outputs at the start, with the inputs' start values
            self._read_outputs()
        except Exception as e:  # the host gets fmi2Error and the reason, not a traceback
            self.log(f"exitInitializationMode: {e}", Fmi2Status.error)
            raise

    def do_step(self, current_time: float, step_size: float) -> bool:
        c = self.cosim
        try:
            if c is None:
                raise RuntimeError("doStep before exitInitializationMode")
            if self._refused is not None:
                refused, self._refused = self._refused, None
                raise ValueError(f"{refused}: the step is not taken")
            if abs(current_time - c.time) > 1e-9 * max(1.0, abs(current_time)):
                raise ValueError(
                    f"doStep at t = {current_time!r} s, but the FMU is at {c.time!r} s "
                    "(set a saved FMU state to go back)"
                )
            self._apply_inputs()
            c.step(step_size)
            if c.status != "running":
                raise RuntimeError(f"the vehicle's run ended at {c.time:.3f} s: {c.status}")
            self._read_outputs()
        except Exception as e:
            self.log(f"doStep: {e}", Fmi2Status.error)
            return False
        return True

    def _apply_inputs(self) -> None:
        for v in self._config["inputs"]:
            value = self._values[v["name"]]
            if not math.isfinite(value):
                raise ValueError(f"input {v['name']}: not finite ({value!r})")
        self.cosim.set_inputs(**_inputs(self._config["inputs"], self._values))

    def _read_outputs(self) -> None:
        names = [v["channel"] for v in self._config["outputs"]]
        for v, value in zip(self._config["outputs"], self.cosim.get(names), strict=True):
            self._values[v["name"]] = float(value)

    def _get_fmu_state(self):
        return {"values": dict(self._values), "cosim": self.cosim.state()}

    def _set_fmu_state(self, state):
        self._values.update(state["values"])
        self.cosim.restore(state["cosim"])


def _inputs(specs: list[dict], values: dict) -> dict:
    """The :meth:`Cosim.set_inputs` keywords of the FMU's input variables."""
    out: dict = {}
    for v in specs:
        key, value = v["input"], values[v["name"]]
        if v.get("item") is None:
            out[key] = value
        else:
            out.setdefault(key, {})[v["item"]] = value
    return out
