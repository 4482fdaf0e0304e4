"""The wind-model interface: what the simulation asks of the air around the base, one sample per
step (docs/model.md, "Wind"; the registry: uam_sim.disturbances.registry), and the world axes every
disturbance acts in.

World axes. A model's world is the axes of its end-effector's coordinates (Dimensions.task): the
planar model's ('x', 'z'), the spatial model's ('x', 'y', 'z'). A disturbance is defined in space,
x, y, z, z up; a model sees the components of its own axes (`world_indices`), so the planar world
is the spatial one's x-z plane with nothing lost in it.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

SPACE = ('x', 'y', 'z')


def world_indices(axes: tuple[str, ...]) -> tuple[int, ...]:
    """The positions of a model's world axes in SPACE: (0, 2) for ('x', 'z'), (0, 1, 2) for space."""
    unknown = [axis for axis in axes if axis not in SPACE]
    if unknown or len(set(axes)) != len(axes):
        raise ValueError(f'world axes must be distinct names of {SPACE}, got {axes}')
    return tuple(SPACE.index(axis) for axis in axes)


def in_space(values: np.ndarray, axes: tuple[int, ...]) -> np.ndarray:
    """Points or vectors (..., len(axes)) along a model's world `axes` (world_indices) as (x, y, z) (..., 3),
    0 on an axis the model lacks (the planar model's y)."""
    values = np.asarray(values, dtype=float)
    space = np.zeros((*values.shape[:-1], 3))
    space[..., list(axes)] = values
    return space


class Wind(Protocol):
    """One realization of a wind model: the air's velocity at the base over time, and the force
    that velocity exerts on the base CoG, in the model's world axes (planar: x, z).

    A realization is built for one step dt [s] and asked at t = k dt, k = 0, 1, 2, ... in order
    (a stateful model may rely on it); its samples are a function of t alone."""

    def velocity(self, t: float) -> np.ndarray:
        """The wind velocity at simulated time t [s] [m/s]; zero when the wind is disabled."""

    def force(self, velocity: np.ndarray) -> np.ndarray:
        """The force of `velocity` on the base CoG [N]."""
