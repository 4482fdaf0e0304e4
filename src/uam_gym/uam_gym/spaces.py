"""The environment's parameters, its action modes and its spaces, element by element (docs/learning.md).

An action a is one value in [-1, 1] per arm joint, held over the env step (`EnvParams.policy_rate`); it
commands a times the action's bound (UamEnv.action_scale), as:

    residual_rate          [rad/s]   added to the CLIK's joint rate command, integrated as the velocity
                                     level integrates its own (ramped over each physics step)
    residual_acceleration  [rad/s^2] added to the CLIK's joint acceleration command, held over each step
    joint                  [rad/s^2] the joint accelerations themselves, in place of the CLIK's command
                                     (the CLIK still solves each step: its error estimate is observed)

The base hover PID acts in every mode. Bounds: the scenario's joint limit of the action's level where it
sets one (plant.joint_limits.velocity for a rate, .acceleration for an acceleration), else the
EnvParams bound of that level; an action outside [-1, 1] is clipped.
"""

from __future__ import annotations

import dataclasses
import math
from typing import NamedTuple

import numpy as np

from uam_sim.models.base import Dimensions
from uam_sim.params import JointLimits


class ActionMode(NamedTuple):
    level: str        # the command level it acts on (uam_clik.controller.COMMAND_LEVELS)
    residual: bool    # added to the CLIK's command (True) or in its place


ACTIONS = {'residual_rate': ActionMode('rate', True),
           'residual_acceleration': ActionMode('acceleration', True),
           'joint': ActionMode('acceleration', False)}


@dataclasses.dataclass(frozen=True)
class EnvParams:
    """How an environment wraps a scenario (the scenario itself is the plant, disturbances and CLIK)."""

    action: str = 'residual_rate'       # one of ACTIONS
    policy_rate: float = 100.0          # [Hz] env steps per simulated second; 1 / (rate dt) physics steps each
    privileged: bool = False            # append the true state to the observation (privileged_names)
    rate_bound: float = 1.0             # [rad/s] a rate action's bound where the scenario limits no joint rate
    acceleration_bound: float = 100.0   # [rad/s^2] an acceleration action's, likewise

    def __post_init__(self) -> None:
        if self.action not in ACTIONS:
            raise ValueError(f'action: {self.action!r} is not one of {", ".join(ACTIONS)}')
        for name in ('policy_rate', 'rate_bound', 'acceleration_bound'):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 < value < math.inf:
                raise ValueError(f'{name}: expected a finite number > 0, got {value!r}')

    def substeps(self, dt: float) -> int:
        """Physics steps of dt [s] per env step; a ValueError unless 1 / policy_rate is a whole number of them."""
        steps = 1.0 / (self.policy_rate * dt)
        if steps < 1 - 1e-9 or abs(steps - round(steps)) > 1e-9:
            raise ValueError(f'policy_rate: {self.policy_rate:g} Hz is not the physics rate {1 / dt:g} Hz over a '
                             f'whole number; allowed {1 / dt:g} Hz / k for k = 1, 2, ... (e.g. 100 Hz: 10 steps)')
        return int(round(steps))

    def action_bound(self, limits: JointLimits, joints: int) -> np.ndarray:
        """(joints,) the action's bound: the scenario's limit of its level, else this level's own bound."""
        level = ACTIONS[self.action].level
        own, limit = ((self.rate_bound, limits.velocity) if level == 'rate'
                      else (self.acceleration_bound, limits.acceleration))
        bound = np.full(joints, float(own))
        if limit:
            bound = np.where(np.isfinite(limit), np.asarray(limit, dtype=np.float64), bound)
        return bound


def _named(prefix: str, names: tuple[str, ...]) -> tuple[str, ...]:
    return tuple(f'{prefix}.{name}' for name in names)


def observation_names(dimensions: Dimensions, privileged: bool) -> tuple[str, ...]:
    """The name of each element of the observation, in order (docs/learning.md): what the controllers
    measure, then with `privileged` the true state. Units: m, rad, m/s, rad/s, m/s^2, s, N."""
    joints = tuple(f'q{i + 1}' for i in range(dimensions.joints))
    task = dimensions.task
    names = (_named('measured.base_pose', dimensions.base_pose)          # the sensor's noisy pose
             + _named('measured.base_twist', dimensions.base_twist)      # and twist
             + _named('joint.q', joints) + _named('joint.dq', joints)    # the joint encoders (exact)
             + _named('reference.position', task) + _named('reference.velocity', task)
             + _named('reference.acceleration', task)
             + _named('clik.error', task)                                # x_e,des - x_e as the CLIK estimates it
             + ('time',))                                                # t [s]
    if privileged:
        names += privileged_names(dimensions)
    return names


def privileged_names(dimensions: Dimensions) -> tuple[str, ...]:
    """The true state's elements: base pose and twist, the true end-effector error (what scoring
    reads), the wind force on the base and the impulse on the end-effector of the step [N]."""
    task = dimensions.task
    return (_named('true.base_pose', dimensions.base_pose) + _named('true.base_twist', dimensions.base_twist)
            + _named('true.ee_error', task) + _named('true.wind_force', task) + _named('true.ee_force', task))
