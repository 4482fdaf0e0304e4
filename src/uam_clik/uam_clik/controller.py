"""The contract every CLIK algorithm fulfils, and the bookkeeping they share (paper Sec 3).

A controller is built at rest at q0 and called once per step with that step's measured
base state, thrust command and reference; it returns the joint command and its
diagnostics. It keeps its own joint angles and rates and the momentum of Eq 14,
advanced each step with the known wrench of the previous one. The arithmetic of a
step is one compiled kernel per algorithm (uam_clik.kernels).
"""

from __future__ import annotations

import abc
import dataclasses
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from uam_clik.kernels import NULL_SPACE
from uam_clik.trajectory import Reference
from uam_sim.control.pid_hover import Thrust
from uam_sim.model import servo
from uam_sim.model.newton_euler import chain
from uam_sim.params import UamParams
from uam_sim.sensors.noise import BaseState

if TYPE_CHECKING:
    from uam_clik.params import ClikParams


@dataclasses.dataclass(slots=True)
class ClikOutput:
    """One step of a CLIK: the joint command and the diagnostics of ClikStatus."""

    q: np.ndarray                 # joint angles reached at the end of the step [rad]
    dq: np.ndarray                # joint rates reached at the end of the step [rad/s]
    ddq: np.ndarray               # joint accelerations over the step [rad/s^2]
    error: np.ndarray             # x_e,des - x_e as the controller sees it [m]
    error_norm: float             # ||error|| [m]
    manipulability: float         # sqrt(det(A A^T)) of the matrix A it inverts
    arm_manipulability: float     # sqrt(det(J J^T)) of the arm's own Jacobian [m^2]: the singularity measure
    singular: bool                # arm_manipulability below the threshold: damped least squares used
    saturation: np.ndarray        # (n,) uint8: the joint limits that shaped the command (servo.py bits)


def arm_threshold(params: ClikParams, model: UamParams) -> float:
    """The arm's manipulability [m^2] below which it is singular: clik.singular_threshold of
    (L/2)^2, L the arm's reach. For two links of L/2, w = (L/2)^2 |sin q2|, so the default 0.05
    flags the elbow within 2.9 degrees of straight or folded (docs/controllers.md)."""
    return params.singular_threshold * (sum(model.arm.lengths) / 2) ** 2


class ClikController(abc.ABC):
    """A CLIK algorithm: `step` once per control step, in step order."""

    algorithm: ClassVar[str]              # its name in clik.algorithm

    def __init__(self, params: ClikParams, model: UamParams, gravity_model: UamParams, q0: np.ndarray,
                 dt: float) -> None:
        self.params = params
        self.dt = dt
        self.q = np.array(q0, dtype=np.float64)
        self.dq = np.zeros_like(self.q)
        self.h = np.zeros(3)                  # the momentum of Eq 14: (p_x, p_z, K about the base CoG)
        self._model, self._gravity = chain(model), chain(gravity_model)
        self._gains = np.array([params.kp, params.kd, params.momentum_gain, arm_threshold(params, model),
                                params.damping, params.null_space_gain])
        self._null_space = NULL_SPACE.index(params.null_space)
        # The known wrench and base velocity of the last step, for this step's Eq 14.
        self._last: tuple[np.ndarray, float, np.ndarray] | None = None
        limited = params.respect_limits and model.joint_limits.any
        self._limits = servo.limits_array(model.joint_limits, len(self.q)) if limited else None
        self._unlimited = np.zeros(len(self.q), np.uint8)

    @abc.abstractmethod
    def step(self, measured: BaseState, thrust: Thrust, reference: Reference) -> ClikOutput:
        """The joint command of this step from the measured base state, the step's thrust
        command and the desired end-effector position, velocity and acceleration."""

    def _run(self, kernel: Callable[..., tuple[Any, ...]], measured: BaseState, thrust: Thrust,
             reference: Reference) -> ClikOutput:
        """One step of the algorithm's compiled `kernel` (uam_clik.kernels); keeps its state."""
        floats = np.float64
        force, moment, velocity = self._last or (np.zeros(2), 0.0, np.zeros(2))
        q, dq, ddq, error, error_norm, w, w_arm, singular, h, force, moment, velocity = kernel(
            self._model.base, self._model.links, self._gravity.base, self._gravity.links,
            np.asarray(measured[0], floats), np.asarray(measured[1], floats), float(thrust[0]), float(thrust[1]),
            np.asarray(reference[0], floats), np.asarray(reference[1], floats), np.asarray(reference[2], floats),
            self.q, self.dq, self.h, self._last is not None, force, moment, velocity, self._gains,
            self.params.base_velocity == 'momentum', self._null_space, self.dt)
        saturation = self._unlimited
        if self._limits is not None:
            limited, saturation = servo.kinematic(self._limits, self.q, self.dq, ddq, self.dt, True)
            if saturation.any():
                # The joints then move as the servo will move them, so q stays the plant's.
                ddq = limited
                q, dq = self.q + self.dt * self.dq + 0.5 * self.dt ** 2 * ddq, self.dq + self.dt * ddq
        self.q, self.dq, self.h, self._last = q, dq, h, (force, float(moment), velocity)
        return ClikOutput(q, dq, ddq, error, error_norm, float(w), float(w_arm), bool(singular), saturation)
