"""Compiled multibody core: rigid-body dynamics of tree-structured vehicle combinations.

Build a tree, freeze it, run it::

    b = TreeBuilder()                                  # gravity (0, 0, −G) m/s², ISO 8855
    b.add_body("frame", "world", "free", mass=6000.0, inertia=(3e3, 2e4, 2e4),
               translation=(0.0, 0.0, 1.0))
    for k, (x, y) in enumerate([(2.0, 0.9), (2.0, -0.9), (-2.0, 0.9), (-2.0, -0.9)]):
        b.add_bushing(f"mount_{k}", "world", (x, y, 1.0), "frame", (x, y, 0.0),
                      stiffness=(1e5, 1e5, 3e5), damping=(2e3, 2e3, 6e3))
    b.add_body("cabin", "frame", "free", mass=1400.0, inertia=(1.2e3, 1.1e3, 1.0e3),
               translation=(1.5, 0.0, 0.8), stiffness=(2e5, 2e5, 4e5, 3e5, 3e5, 2e5),
               damping=3e3)
    model = b.build()                                  # immutable flat arrays + names
    q = static_equilibrium(model).q                    # preloaded start
    run = simulate(model, q, np.zeros(model.nv), t_end=10.0, dt=1e-3)   # one compiled loop
    print(modes(model, q).labels)

Layers: :mod:`.model` (builder, Model, Data workspace, State), :mod:`.joints` (joint types and
their compiled branches), :mod:`.dynamics` (kinematics, CRBA, RNEA, ABA, force elements,
energies, momentum), :mod:`.integrate`, :mod:`.equilibrium`, :mod:`.modes`, :mod:`.examples`
(the reference 44-DOF tractor + semi-trailer and random trees). Compiled force elements added
later use :func:`.dynamics.body_point` and :func:`.dynamics.add_point_force` after
:func:`.dynamics.kinematics`, then :func:`.dynamics.aba_passes`; sensors read
:func:`.dynamics.body_point_acceleration` after it.

Development note: Numba's disk cache (``cache=True``) checks only the source file of the function
it caches, not the files of the kernels compiled into it. After editing a kernel module, delete
``src/truckdyn/multibody/__pycache__`` (or point ``NUMBA_CACHE_DIR`` at a fresh directory).
"""

from .dynamics import (
    Kinematics,
    aba,
    bias_forces,
    element_wrenches,
    energy,
    forward_dynamics,
    forward_kinematics,
    inverse_dynamics,
    mass_matrix,
    momentum,
    point_wrench,
)
from .equilibrium import Equilibrium, static_equilibrium
from .integrate import Trajectory, simulate, simulate_reference
from .joints import JOINT_KINDS
from .model import Data, Model, State, TreeBuilder
from .modes import Modes, linearise, modes
from .system import Dynamics, TreeDynamics

__all__ = [
    "JOINT_KINDS",
    "Data",
    "Dynamics",
    "Equilibrium",
    "Kinematics",
    "Model",
    "Modes",
    "State",
    "Trajectory",
    "TreeBuilder",
    "TreeDynamics",
    "aba",
    "bias_forces",
    "element_wrenches",
    "energy",
    "forward_dynamics",
    "forward_kinematics",
    "inverse_dynamics",
    "linearise",
    "mass_matrix",
    "modes",
    "momentum",
    "point_wrench",
    "simulate",
    "simulate_reference",
    "static_equilibrium",
]
