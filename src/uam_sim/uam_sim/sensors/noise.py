"""Gaussian measurement noise on the base state (paper Sec 4.2, Table 4).

Each measured quantity (x, z, pitch, vx, vz, pitch_rate) has its own random
stream, spawned from one seed, so that adding or removing a quantity, or
changing one sigma, leaves the others' noise sequences unchanged.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from uam_sim.params import NoiseParams
from uam_sim.vectors import Vector


class BaseState(NamedTuple):
    """The base's pose (x, z, pitch) and twist (vx, vz, pitch_rate): the fields of uam_sim.topics.MEASURED."""

    base_pose: np.ndarray
    base_twist: np.ndarray

QUANTITIES = ('x', 'z', 'pitch', 'vx', 'vz', 'pitch_rate')
BLOCK = 1024   # samples drawn from each stream at once


class BaseSensor:
    """Adds zero-mean Gaussian noise to (base_pose, base_twist), one sample per call."""

    def __init__(self, params: NoiseParams, seed: int) -> None:
        self.params = params
        self.sigma = np.array([params.position, params.position, params.angle,
                               params.velocity, params.velocity, params.angular_rate])
        self._streams = [np.random.default_rng(s)
                         for s in np.random.SeedSequence(seed).spawn(len(QUANTITIES))]
        self._block = np.empty((0, len(QUANTITIES)))
        self._next = 0

    def measure(self, base_pose: Vector, base_twist: Vector) -> BaseState:
        """The noisy base state; exact copies when noise is disabled."""
        if not self.params.enabled:
            return BaseState(np.array(base_pose, float), np.array(base_twist, float))
        noise = self.sigma * self._draw()
        return BaseState(np.asarray(base_pose) + noise[:3], np.asarray(base_twist) + noise[3:])

    def _draw(self) -> np.ndarray:
        """One standard normal sample per stream. Drawn BLOCK at a time: a Generator yields the
        same sequence in blocks as one value at a time (tests/unit/test_noise_and_model_error.py)."""
        if self._next == len(self._block):
            self._block = np.column_stack([stream.standard_normal(BLOCK) for stream in self._streams])
            self._next = 0
        self._next += 1
        return self._block[self._next - 1]
