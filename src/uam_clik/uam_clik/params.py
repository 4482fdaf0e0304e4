"""The `clik` section of a scenario: which algorithm runs, its gains and its options
(docs/controllers.md)."""

from __future__ import annotations

import dataclasses

import numpy as np

from uam_clik.kernels import NULL_SPACE
from uam_sim.params import ParameterError, check_number, quoted

# The values of clik.algorithm: each names a controller of the registry (uam_clik.algorithms.CONTROLLERS,
# which a test holds to these), so that the parameters need not import the controllers that take them.
ALGORITHMS = ('velocity', 'acceleration', 'fixed_base', 'frozen')
GRAVITY_MASSES = ('true', 'model')
BASE_VELOCITY = ('measured', 'momentum')
NULL_SPACE_ALGORITHMS = ('velocity', 'acceleration')   # the paper's two; the baselines have no secondary task


def _one_of(key: str, value: object, allowed: tuple[str, ...]) -> None:
    if value not in allowed:
        raise ParameterError(f"{key}: {value!r} is not one of {', '.join(allowed)}")


@dataclasses.dataclass(frozen=True)
class ClikParams:
    algorithm: str = 'acceleration'
    kp: float = 100.0                    # K_P = kp I [1/s] (velocity) or [1/s^2] (acceleration)
    kd: float = 20.0                     # K_D = kd I [1/s], acceleration level only
    gravity_masses: str = 'true'         # masses of the known gravity force (Eqs 15, 16)
    base_velocity: str = 'measured'      # acceleration level: measured, or Eq 26 from the momentum
    momentum_gain: float = 0.0           # [1/s] pull of the propagated momentum toward Eq 6 with the
                                         # measured base velocity; 0 is the paper's pure propagation
    singular_threshold: float = 0.05     # the arm is singular below this share of (L/2)^2 in its own
                                         # manipulability sqrt(det(J J^T)) (controller.arm_threshold)
    damping: float = 0.01                # lambda of damped least squares
    null_space: str = 'none'             # the secondary task of a redundant arm (docs/controllers.md)
    null_space_gain: float = 100.0       # k of the task's joint rate q_dot_0 = k grad [rad/s per m^2/rad; rad^2/s
                                         # for joint_limits]
    respect_limits: bool = True          # keep the commands inside plant.joint_limits (position, velocity,
                                         # acceleration; uam_sim.models.servo); false leaves it to the servo
    task_axes: tuple[str, ...] = ()      # the end-effector coordinates it tracks, of the model's world
                                         # axes (e.g. x, z for a planar arm in space); empty: all of them

    def __post_init__(self) -> None:
        _one_of('clik.algorithm', self.algorithm, ALGORITHMS)
        _one_of('clik.gravity_masses', self.gravity_masses, GRAVITY_MASSES)
        _one_of('clik.base_velocity', self.base_velocity, BASE_VELOCITY)
        check_number('clik.kp', self.kp, 0.0, 1e6)
        check_number('clik.kd', self.kd, 0.0, 1e6)
        check_number('clik.momentum_gain', self.momentum_gain, 0.0, 1e3)
        check_number('clik.singular_threshold', self.singular_threshold, 0.0, 1.0)
        check_number('clik.damping', self.damping, 0.0, 1e3, low_open=True)
        _one_of('clik.null_space', self.null_space, NULL_SPACE)
        if self.null_space != 'none' and self.algorithm not in NULL_SPACE_ALGORITHMS:
            raise ParameterError(f"clik.null_space: {self.null_space!r} needs clik.algorithm "
                                 f"{' or '.join(NULL_SPACE_ALGORITHMS)}, got {self.algorithm!r}")
        check_number('clik.null_space_gain', self.null_space_gain, 0.0, 1e4)
        if not isinstance(self.respect_limits, bool):
            raise ParameterError(f'clik.respect_limits: expected true or false, got {self.respect_limits!r}')
        axes = self.task_axes
        if isinstance(axes, str) or not isinstance(axes, (list, tuple)) or not all(isinstance(a, str) for a in axes):
            raise ParameterError(f'clik.task_axes: expected a list of axis names, got {quoted(axes)}')
        if len(set(axes)) != len(axes):
            raise ParameterError(f'clik.task_axes: each axis once, got {quoted(list(axes))}')
        object.__setattr__(self, 'task_axes', tuple(axes))

    def task_rows(self, world: tuple[str, ...]) -> np.ndarray:
        """The rows of the model's task (its world axes `world`) the CLIK tracks, in the world's order; a
        ParameterError naming clik.task_axes for an axis the model does not have."""
        unknown = [axis for axis in self.task_axes if axis not in world]
        if unknown:
            raise ParameterError(f"clik.task_axes: {quoted(unknown)} not among the model's axes {', '.join(world)}")
        return np.array([i for i, axis in enumerate(world) if not self.task_axes or axis in self.task_axes],
                        dtype=np.int64)
