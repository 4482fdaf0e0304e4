"""Gaussian measurement noise on the base state (paper Sec 4.2, Table 4).

Each measured quantity (the coordinates of a small displacement of the model's base pose, then
the base's rates: planar x, z, pitch, vx, vz, pitch_rate; spatial x, y, z, the rotation vector
rx, ry, rz, vx, vy, vz, wx, wy, wz) has its own random stream, spawned from one seed in that order,
so that changing one sigma leaves the others' noise sequences unchanged. A coordinate's sigma is
noise.angle or noise.position, by whether the model names it angular; a rate's noise.angular_rate
or noise.velocity. The pose's noise is a displacement the model applies (PlantModel.displaced):
added where the pose is a vector space (planar), a small rotation of the base where the attitude
is a quaternion (spatial), so the measured attitude stays a rotation.

Biases (not in the paper; off by default). With noise.gyro_bias_walk sigma_g > 0 each angular rate
carries a bias b that walks, b_k+1 = b_k + sigma_g sqrt(dt) xi_k (b_0 = 0): a gyro's rate random walk.
With noise.accel_bias_walk sigma_a > 0 an acceleration bias b_a walks likewise on each linear velocity
and the velocity measured carries its integral, e_k+1 = e_k + b_a,k dt: what a velocity estimate
built on an accelerometer drifts by. Their streams are spawned after the white noise's, so turning
them on leaves every other sequence as it was, and with both 0 nothing is drawn for them.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from uam_sim.models.base import PlantModel
from uam_sim.params import NoiseParams
from uam_sim.vectors import Vector


class BaseState(NamedTuple):
    """The base's pose and twist in the model's coordinates: the fields of uam_sim.topics.MEASURED."""

    base_pose: np.ndarray
    base_twist: np.ndarray

BLOCK = 1024   # samples drawn from each stream at once


class BaseSensor:
    """Adds zero-mean Gaussian noise to (base_pose, base_twist), one sample per call."""

    def __init__(self, params: NoiseParams, seed: int, model: PlantModel, dt: float) -> None:
        """The sensor of `model`'s base, measuring every dt [s] (the biases walk with the step)."""
        self.params = params
        dimensions = model.dimensions
        angular = dimensions.angular
        self._displaced = model.displaced
        self._pose = len(dimensions.pose_tangent)
        self.sigma = np.array([params.angle if name in angular else params.position for name in dimensions.pose_tangent]
                              + [params.angular_rate if name in angular else params.velocity
                                 for name in dimensions.base_twist])
        sequence = np.random.SeedSequence(seed)
        self._streams = [np.random.default_rng(s) for s in sequence.spawn(len(self.sigma))]
        self._block = np.empty((0, len(self.sigma)))
        self._next = 0
        rotational = np.array([name in angular for name in dimensions.base_twist])
        walk = np.where(rotational, params.gyro_bias_walk, params.accel_bias_walk) * np.sqrt(dt)
        self._biases = BiasWalk(walk, rotational, dt, sequence) if walk.any() else None

    def measure(self, base_pose: Vector, base_twist: Vector) -> BaseState:
        """The noisy base state; exact copies when noise is disabled."""
        if not self.params.enabled:
            return BaseState(np.array(base_pose, float), np.array(base_twist, float))
        noise = self.sigma * self._draw()
        rates = np.asarray(base_twist) + noise[self._pose:]
        if self._biases is not None:
            rates = rates + self._biases.error()
        return BaseState(self._displaced(base_pose, noise[:self._pose]), rates)

    def _draw(self) -> np.ndarray:
        """One standard normal sample per stream. Drawn BLOCK at a time: a Generator yields the
        same sequence in blocks as one value at a time (tests/unit/test_noise_and_model_error.py)."""
        if self._next == len(self._block):
            self._refill()
        self._next += 1
        return self._block[self._next - 1]

    def presample(self, count: int) -> np.ndarray:
        """The standard normal samples of the next `count` calls of `measure` (count, streams), drawn as those
        calls would draw them (BLOCK at a time), and the sensor advanced past them: what a compiled loop
        (uam_bringup.batch) multiplies by `sigma` and hands to the model's `displaced`, call by call."""
        rows = []
        needed = count
        while needed > 0:
            if self._next == len(self._block):
                self._refill()
            take = min(len(self._block) - self._next, needed)
            rows.append(self._block[self._next:self._next + take])
            self._next += take
            needed -= take
        return np.concatenate(rows) if rows else np.empty((0, len(self.sigma)))

    def _refill(self) -> None:
        self._block = np.column_stack([stream.standard_normal(BLOCK) for stream in self._streams])
        self._next = 0

class BiasWalk:
    """The biases' errors on the twist, one step at a time (the module docstring, "Biases"): the
    angular rates carry their bias, the linear velocities the integral of theirs."""

    def __init__(self, walk: np.ndarray, rotational: np.ndarray, dt: float, sequence: np.random.SeedSequence) -> None:
        self._walk, self._rotational, self._dt = walk, rotational, dt
        self._streams = [np.random.default_rng(s) for s in sequence.spawn(len(walk))]
        self._bias = np.zeros(len(walk))
        self._drift = np.zeros(len(walk))

    def error(self) -> np.ndarray:
        """This step's error on each twist coordinate, then the walk's step to the next."""
        error = np.where(self._rotational, self._bias, self._drift)
        self._drift = self._drift + self._bias * self._dt
        self._bias = self._bias + self._walk * np.array([stream.standard_normal() for stream in self._streams])
        return error
