"""Vehicle assembly figures: file to compiled model, and the static equilibrium, of the
reference tractor_semitrailer_4x2 (compiled cache warm: one untimed build and equilibrium
first). Also the cost of one force-and-dynamics evaluation of the whole vehicle (44 DOF,
30 struts, 12 tyres) against real time at a 1 ms step.
"""

from __future__ import annotations

import time

import numpy as np

from truckdyn.assemble import build_vehicle
from truckdyn.assemble.kernel import accelerations
from truckdyn.describe.vehicle import shipped_vehicle

NAME = "tractor_semitrailer_4x2"


def _best(fn, repeats: int = 5) -> float:
    best = np.inf
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return best


def run() -> dict[str, float]:
    path = shipped_vehicle(NAME)
    build_vehicle(path).equilibrium()  # warm the compiled cache
    build = _best(lambda: build_vehicle(path))
    models = [build_vehicle(path) for _ in range(3)]  # a model keeps its equilibrium:
    equilibrium = min(_best(vm.equilibrium, repeats=1) for vm in models)  # time first calls
    vm = models[0]
    eq = vm.equilibrium()
    m, ea, d, x = vm.tree.arrays, vm.elements, vm.tree.new_data(), eq.work
    v, qdd = np.zeros(vm.dof), np.empty(vm.dof)
    n = 2000
    per_call = _best(lambda: [accelerations(m, ea, d, eq.q, v, x, qdd) for _ in range(n)]) / n
    return {
        f"build_s_{NAME}": build,
        f"equilibrium_s_{NAME}": equilibrium,
        f"vehicle_step_us_{NAME}": per_call * 1e6,
    }
