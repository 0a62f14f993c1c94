"""Compiled multibody core: rigid-body dynamics of tree-structured vehicle combinations."""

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

__all__ = [
    "JOINT_KINDS",
    "Data",
    "Equilibrium",
    "Kinematics",
    "Model",
    "Modes",
    "State",
    "Trajectory",
    "TreeBuilder",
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
