"""The contract every CLIK algorithm fulfils, and the bookkeeping they share (paper Sec 3).

A controller is built at rest at q0 and called once per step with that step's measured
base state, base command and reference; it returns the joint command and its
diagnostics. It keeps its own joint angles and rates and the momentum of Eq 14,
advanced each step with the known wrench of the previous one. The arithmetic of a
step is one compiled kernel per algorithm (uam_clik.kernels, a class's `kernel`), on the model
it believes in (uam_sim.models: the terms of whichever plant model its parameters name).
"""

from __future__ import annotations

import abc
import dataclasses
from collections.abc import Callable
from typing import Any, ClassVar

import numpy as np

from uam_clik.kernels import NULL_SPACE, Gains, Memory, Options, Step, with_residual
from uam_clik.params import ClikParams
from uam_clik.trajectory import Reference
from uam_sim.models import servo
from uam_sim.models.base import PlantModel
from uam_sim.params import JointLimits, ParameterError
from uam_sim.sensors.noise import BaseState

COMMAND_LEVELS = ('rate', 'acceleration')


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


def arm_threshold(params: ClikParams, model: PlantModel) -> float:
    """The arm's manipulability [m^2] below which it is singular: clik.singular_threshold of
    (L/2)^2, L the arm's reach (PlantModel.reach). For two links of L/2, w = (L/2)^2 |sin q2|, so the
    default 0.05 flags the elbow within 2.9 degrees of straight or folded (docs/controllers.md)."""
    return params.singular_threshold * (model.reach / 2) ** 2


def _floats(values: object) -> np.ndarray:
    return np.asarray(values, dtype=np.float64)


class ClikController(abc.ABC):
    """A CLIK algorithm: `step` once per control step, in step order."""

    algorithm: ClassVar[str]              # its name in clik.algorithm
    command_level: ClassVar[str]          # what its kernel commands: 'rate' (a joint rate, ramped over the
                                          # step) or 'acceleration' (held over it); one of COMMAND_LEVELS

    @property
    @abc.abstractmethod
    def kernel(self) -> Callable[..., tuple[Any, ...]]:
        """Its compiled step (uam_clik.kernels), a staticmethod of the algorithm's class."""

    def __init__(self, params: ClikParams, believed: PlantModel, gravity_model: PlantModel, q0: np.ndarray,
                 dt: float) -> None:
        self.params = params
        self.dt = dt
        self.q = np.array(q0, dtype=np.float64)
        self.dq = np.zeros_like(self.q)
        self.dimensions = believed.dimensions
        self._model, self._gravity = believed.chain, gravity_model.chain
        momentum, twist = len(believed.dimensions.momentum), len(believed.dimensions.base_twist)
        # The momentum of Eq 14 (about the base CoG), and the known wrench and base twist of the
        # last step that advance it; none before the first. It, the gains and the options are kept
        # as the plain tuples the kernels take (uam_sim.compiled_tuples).
        self.memory = tuple(Memory(np.zeros(momentum), np.zeros(momentum), np.zeros(twist), False))
        self._gains = tuple(Gains(params.kp, params.kd, params.momentum_gain, arm_threshold(params, believed),
                                  params.damping, params.null_space_gain))
        rows = params.task_rows(believed.dimensions.task)
        limited = params.respect_limits and believed.joint_limits.any
        table = servo.limits_array(believed.joint_limits if limited else JointLimits(), len(self.q))
        self._limits = table if limited else None
        if params.null_space == 'joint_limits' and not np.isfinite(table[:, :2]).all(axis=1).any():
            raise ParameterError("clik.null_space: 'joint_limits' keeps the joints within the position ranges the "
                                 'CLIK respects; give plant.joint_limits.position with clik.respect_limits true')
        self._options = tuple(Options(params.base_velocity == 'momentum', NULL_SPACE.index(params.null_space), rows,
                                      table))
        # The reference's rows the CLIK tracks (clik.task_axes); None: all of them, as they come.
        self._rows = rows if len(rows) < len(believed.dimensions.task) else None
        self._unlimited = np.zeros(len(self.q), np.uint8)

    @property
    def h(self) -> np.ndarray:
        """The momentum the controller believes in (Eq 14)."""
        return Memory._make(self.memory).h

    @h.setter
    def h(self, value: np.ndarray) -> None:
        self.memory = tuple(Memory._make(self.memory)._replace(h=_floats(value)))

    def _tracked(self, reference: Reference) -> tuple[np.ndarray, ...]:
        """The reference's arrays as float64, the tracked rows only."""
        arrays = tuple(map(_floats, reference))
        return arrays if self._rows is None else tuple(np.ascontiguousarray(a[self._rows]) for a in arrays)

    def compiled_arguments(self) -> tuple[Any, Any, tuple[Any, ...], tuple[Any, ...], np.ndarray | None]:
        """What its kernel takes besides a step's signals, as `step` hands it over: (the believed model's
        chain, the gravity model's chain, Gains and Options as plain tuples, the joint limits it keeps its
        commands in (servo.limits_array) or None); a compiled loop (uam_bringup.batch) calls the kernel
        with them and `memory`."""
        return self._model, self._gravity, self._gains, self._options, self._limits

    def solve(self, measured: BaseState, actuation: np.ndarray, reference: Reference) -> Step:
        """Its kernel's step from the measured base state, the step's base command (the model's
        actuation: the planar U1, U2) and the desired end-effector position, velocity and
        acceleration; its state unchanged until `commit`."""
        # Plain tuples of float64 arrays and floats, whatever the caller's: one compiled signature.
        return Step._make(self.kernel(
            self._model, self._gravity, tuple(map(_floats, measured)), _floats(actuation),
            self._tracked(reference), self.q, self.dq, self.memory, self._gains, self._options, self.dt))

    def commit(self, out: Step, residual: np.ndarray | None = None, level: str | None = None) -> ClikOutput:
        """The joint command of the step `solve` gave, with `residual` added to it at `level` (one of
        COMMAND_LEVELS, by default the algorithm's `command_level`: [rad/s] on a rate, [rad/s^2] on an
        acceleration; a learned policy's correction; None: its own command); keeps its state, its
        joints moving as commanded."""
        q, dq, ddq = out.q, out.dq, out.ddq
        if residual is not None:
            q, dq, ddq = self._with_residual(out, _floats(residual), level or self.command_level)
        saturation = self._unlimited
        if self._limits is not None:
            limited, saturation = servo.kinematic(self._limits, self.q, self.dq, ddq, self.dt, True)
            if saturation.any():
                # The joints then move as the servo will move them, so q stays the plant's.
                ddq = limited
                q, dq = servo.held_motion(self.q, self.dq, ddq, self.dt)
        self.q, self.dq, self.memory = q, dq, out.memory
        return ClikOutput(q, dq, ddq, out.error, out.error_norm, float(out.manipulability),
                          float(out.arm_manipulability), bool(out.singular), saturation)

    def _with_residual(self, out: Step, residual: np.ndarray, level: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(q, q_dot, q_ddot) reached with `residual` added to the command of `out` at `level`
        (uam_clik.kernels.with_residual)."""
        if level not in COMMAND_LEVELS:
            raise ValueError(f'level: {level!r} is not one of {", ".join(COMMAND_LEVELS)}')
        q, dq, ddq = with_residual(self.q, self.dq, out.dq, out.ddq, residual, level == 'rate', self.dt)
        return q, dq, ddq

    def step(self, measured: BaseState, actuation: np.ndarray, reference: Reference) -> ClikOutput:
        """The joint command of this step (`solve`, then `commit` of its own command); keeps its state."""
        return self.commit(self.solve(measured, actuation, reference))
