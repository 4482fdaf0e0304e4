"""The plant over time: its state, the disturbances acting on it, and the step.

This is what the plant node runs, and what the in-process runner runs: the same
object, so both produce the same numbers. Step k: `sample()` gives the state at
t_k = k dt with its observation and the disturbances of [t_k, t_k+1); `advance()`
applies the commands of step k and moves to k+1.

The observation of state k (joint accelerations, torques, base acceleration) is
that of the last interval [t_k-1, t_k) at its end, since the commands of step k
are not known when state k is published; at k = 0 it is the initial hover.

`end` is None while the run goes on; `advance` sets it (uam_sim.termination) at the state that
ends the run, its last step or the one where it failed, which is then sampled and answered like
any other.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np

from uam_sim.disturbances.base import world_indices
from uam_sim.disturbances.impulse import Impulse, ee_force, in_world
from uam_sim.disturbances.registry import make_wind
from uam_sim.models import servo
from uam_sim.models.base import Observation, PlantInputs, PlantState
from uam_sim.models.registry import make_model
from uam_sim.params import UamParams, WindParams
from uam_sim.termination import RunEnd, end_of_step
from uam_sim.vectors import Vector


@dataclasses.dataclass(slots=True)
class DisturbanceSample:
    wind_velocity: np.ndarray   # in the model's world axes (uam_sim.disturbances.base) [m/s]
    wind_force: np.ndarray      # on the base CoG [N], world axes
    ee_force: np.ndarray        # on the end-effector [N], world axes


@dataclasses.dataclass(slots=True)
class PlantSample:
    step: int
    time: float
    state: PlantState
    inputs: PlantInputs          # those of the last interval (hover at k = 0)
    observation: Observation
    disturbance: DisturbanceSample
    saturation: np.ndarray       # (n,) uint8: the servo's limits that shaped inputs.ddq (servo.py bits)


class PlantSimulation:
    def __init__(self, params: UamParams, wind: WindParams, wind_seed: int, impulses: Sequence[Impulse],
                 start: tuple[Vector, Vector], hover: Vector, dt: float, steps: int) -> None:
        """The plant of `params` at rest at `start` = (base pose, q), under the actuation `hover`
        (the model's, Dimensions.actuation) until the first commands, for `steps` steps of dt [s]."""
        self.plant = make_model(params)
        world = self.plant.dimensions.task
        self.axes = world_indices(world)
        self.wind = make_wind(wind, wind_seed, world, dt)
        self.impulses = tuple(in_world(f'impulses[{i}]', impulse, self.axes) for i, impulse in enumerate(impulses))
        self.dt = dt
        self.steps = steps
        self.step = 0
        self.end: RunEnd | None = None
        self.state = self.plant.at_rest(*start, hover)
        joints, limits = self.plant.dimensions.joints, self.plant.joint_limits
        self._last_inputs = PlantInputs(np.asarray(hover, dtype=float), np.zeros(joints), np.zeros(len(world)),
                                        np.zeros(len(world)))
        self._saturation = np.zeros(joints, np.uint8)
        self._limits = servo.limits_array(limits, joints) if limits.any else None
        self._disturbance = self._disturbance_at(0.0)

    @property
    def time(self) -> float:
        return self.step * self.dt

    def _disturbance_at(self, t: float) -> DisturbanceSample:
        # Finished impulses retired (time only advances): a step costs what the impulses acting
        # then cost, not every impulse of the run. A retired one added exactly 0 to the force.
        self.impulses = tuple(impulse for impulse in self.impulses if not impulse.finished(t))
        velocity = self.wind.velocity(t)
        return DisturbanceSample(velocity, self.wind.force(velocity), ee_force(self.impulses, t, self.axes))

    def sample(self) -> PlantSample:
        """State k, its observation, and the disturbances that act over step k."""
        observation = self.plant.observe(self.state, self._last_inputs)
        return PlantSample(self.step, self.time, self.state, self._last_inputs, observation, self._disturbance,
                           self._saturation)

    def advance(self, actuation: np.ndarray, ddq: np.ndarray) -> None:
        """Apply the commands of step k over [t_k, t_k+1), through the joint servos when the
        plant has joint limits, and move to step k+1; `end` says whether that state ends the run."""
        if self.end is not None:
            raise RuntimeError(f'the run has ended at step {self.end.step}: {self.end.reason}')
        d = self._disturbance
        inputs = PlantInputs(np.asarray(actuation, dtype=float), np.asarray(ddq, dtype=float), d.wind_force, d.ee_force)
        if self._limits is not None:
            inputs, self._saturation = servo.apply(self.plant, self._limits, self.state, inputs, self.dt)
        self.state = self.plant.step(self.state, inputs, self.dt)
        self._last_inputs = inputs
        self.step += 1
        self._disturbance = self._disturbance_at(self.time)
        state = self.state
        self.end = end_of_step(self.plant.base_position(state), (state.base_pose, state.base_twist, state.q, state.dq),
                               (inputs.actuation, inputs.ddq), self.step, self.steps, self.dt)
