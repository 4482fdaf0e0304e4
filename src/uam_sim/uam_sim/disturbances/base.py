"""The wind-model interface: what the simulation asks of the air around the base, one sample per
step (docs/model.md, "Wind"; the registry: uam_sim.disturbances.registry)."""

from __future__ import annotations

from typing import Protocol

import numpy as np


class Wind(Protocol):
    """One realization of a wind model: the air's velocity at the base over time, and the force
    that velocity exerts on the base CoG, in the model's world axes (planar: x, z)."""

    def velocity(self, t: float) -> np.ndarray:
        """The wind velocity at simulated time t [s] [m/s]; zero when the wind is disabled."""

    def force(self, velocity: np.ndarray) -> np.ndarray:
        """The force of `velocity` on the base CoG [N]."""
