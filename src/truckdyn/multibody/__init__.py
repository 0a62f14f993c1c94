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
from .joints import JOINT_KINDS
from .model import Data, Model, State, TreeBuilder

__all__ = [
    "JOINT_KINDS",
    "Data",
    "Kinematics",
    "Model",
    "State",
    "TreeBuilder",
    "aba",
    "bias_forces",
    "element_wrenches",
    "energy",
    "forward_dynamics",
    "forward_kinematics",
    "inverse_dynamics",
    "mass_matrix",
    "momentum",
    "point_wrench",
]
