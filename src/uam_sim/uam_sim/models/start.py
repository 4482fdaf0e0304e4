"""Where a run starts: the scenario's `initial` section, and the state and hover command a model
derives from it (its `initial_condition`; the planar one: uam_sim.models.planar.initial_condition)."""

from __future__ import annotations

import dataclasses
from typing import Any, NamedTuple

import numpy as np

from uam_sim.params import ParameterError, vector


class StartCoordinates(NamedTuple):
    """The names of a start's coordinates, in the plane or in space."""

    ee_start: tuple[str, ...]
    base_pose: tuple[str, ...]


IN_PLANE = StartCoordinates(('x', 'z'), ('x', 'z', 'pitch'))
IN_SPACE = StartCoordinates(('x', 'y', 'z'), ('x', 'y', 'z', 'roll', 'pitch', 'yaw'))


def _one_of_lengths(key: str, value: Any, plane: tuple[str, ...], space: tuple[str, ...]) -> tuple[float, ...]:
    """`value` as numbers, either the plane's coordinates or the space's; else a ParameterError naming both."""
    values = vector(key, value)
    if len(values) not in (len(plane), len(space)):
        raise ParameterError(f'{key}: expected {len(plane)} values ({", ".join(plane)}) in the x-z plane or '
                             f'{len(space)} ({", ".join(space)}) in space, got {len(values)}')
    return values


@dataclasses.dataclass(frozen=True)
class InitialParams:
    """Where a run starts: a scenario's `initial` section (docs/controllers.md). In the x-z plane, which
    every model moves in (docs/architecture.md, "Plant models"): ee_start (x, z), base_pose (x, z, pitch),
    the planar model's pitch. In space (a model with a y axis: the spatial one): ee_start (x, y, z) and
    base_pose (x, y, z, roll, pitch, yaw), the angles those of the spatial model's coordinates
    (R = Rz(yaw) Ry(pitch) Rx(roll): its pitch about +y, the planar pitch's negative)."""

    ee_start: tuple[float, ...] = (-0.12941, -0.49902)     # end-effector at t = 0, the path's start:
                                                           # (x, z) or (x, y, z) [m]
    base_pose: tuple[float, ...] = (0.0, 0.0, 0.0)         # at t = 0: (x, z [m], pitch [rad]) or
                                                           # (x, y, z [m], roll, pitch, yaw [rad])
    q: tuple[float, ...] = ()                              # joint angles at t = 0 [rad]; empty: solved
                                                           # for ee_start with the CoGs aligned (Sec 4)

    def __post_init__(self) -> None:
        object.__setattr__(self, 'ee_start', _one_of_lengths('initial.ee_start', self.ee_start, IN_PLANE.ee_start,
                                                             IN_SPACE.ee_start))
        object.__setattr__(self, 'base_pose', _one_of_lengths('initial.base_pose', self.base_pose,
                                                              IN_PLANE.base_pose, IN_SPACE.base_pose))
        object.__setattr__(self, 'q', vector('initial.q', self.q))

    def in_the_plane(self, model: str) -> InitialParams:
        """Itself, checked to be given in the x-z plane's coordinates, as plant.model `model` (no y axis) needs."""
        for key, values, names in (('ee_start', self.ee_start, IN_PLANE.ee_start),
                                   ('base_pose', self.base_pose, IN_PLANE.base_pose)):
            if len(values) != len(names):
                raise ParameterError(f'initial.{key}: plant.model {model} starts in the x-z plane: {len(names)} '
                                     f'values ({", ".join(names)}), got {len(values)}')
        return self

    def ee_start_in_space(self) -> tuple[float, float, float]:
        """ee_start as (x, y, z) [m]: y = 0 for a start in the x-z plane."""
        if len(self.ee_start) == len(IN_SPACE.ee_start):
            x, y, z = self.ee_start
            return x, y, z
        return self.ee_start[0], 0.0, self.ee_start[1]


@dataclasses.dataclass(frozen=True)
class InitialCondition:
    """The state a run starts from, at rest, and the base command that holds it there."""

    base_pose: np.ndarray     # the model's base coordinates (Dimensions.base_pose)
    q: np.ndarray             # joint angles [rad]
    actuation: np.ndarray     # the hover command (Dimensions.actuation), the base controller's feed-forward
