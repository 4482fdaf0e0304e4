"""The contract every CLIK algorithm fulfils, and the bookkeeping they share (paper Sec 3).

A controller is built at rest at q0 and called once per step with that step's measured
base state, thrust command and reference; it returns the joint command and its
diagnostics. It keeps its own joint angles and rates and the momentum of Eq 14,
advanced each step with the known wrench of the previous one.
"""

from __future__ import annotations

import abc
import dataclasses
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from uam_clik.momentum import MomentumPropagation
from uam_clik.trajectory import Reference
from uam_sim.control.pid_hover import Thrust
from uam_sim.model.snapshot import Snapshot, snapshot
from uam_sim.params import UamParams
from uam_sim.sensors.noise import BaseState

if TYPE_CHECKING:
    from uam_clik.params import ClikParams


@dataclasses.dataclass(frozen=True)
class ClikOutput:
    """One step of a CLIK: the joint command and the diagnostics of ClikStatus."""

    q: np.ndarray                 # joint angles reached at the end of the step [rad]
    dq: np.ndarray                # joint rates reached at the end of the step [rad/s]
    ddq: np.ndarray               # joint accelerations over the step [rad/s^2]
    error: np.ndarray             # x_e,des - x_e as the controller sees it [m]
    manipulability: float         # of the matrix it inverts
    singular: bool                # damped least squares was used

    @property
    def error_norm(self) -> float:
        return float(np.linalg.norm(self.error))


class ClikController(abc.ABC):
    """A CLIK algorithm: `step` once per control step, in step order."""

    algorithm: ClassVar[str]              # its name in clik.algorithm
    default_threshold: ClassVar[float]    # manipulability of its inverted matrix below which it is singular

    def __init__(self, params: ClikParams, model: UamParams, gravity_model: UamParams, q0: np.ndarray,
                 dt: float) -> None:
        self.params = params
        self.model = model
        self.gravity_model = gravity_model
        self.dt = dt
        self.q = q0.copy()
        self.dq = np.zeros_like(q0)
        self.momentum = MomentumPropagation()
        self._last_wrench: tuple[np.ndarray, float, np.ndarray] | None = None

    @abc.abstractmethod
    def step(self, measured: BaseState, thrust: Thrust, reference: Reference) -> ClikOutput:
        """The joint command of this step from the measured base state, the step's thrust
        command and the desired end-effector position, velocity and acceleration."""

    def _begin_step(self, measured: BaseState) -> Snapshot:
        """Advance the momentum by Eq 14 (and the optional correction); the model terms at q."""
        base_pose, base_twist = measured
        if self._last_wrench is not None:
            self.momentum.advance(*self._last_wrench, self.dt)
        terms = snapshot(self.model, base_pose, self.q)
        if self.params.momentum_gain > 0.0:
            self.momentum.correct(terms.momentum_rows @ np.concatenate([base_twist, self.dq]),
                                  self.params.momentum_gain, self.dt)
        return terms

    def _keep_wrench(self, force: np.ndarray, moment: float, base_velocity: np.ndarray) -> None:
        """This step's known wrench and base velocity, for the next step's Eq 14."""
        self._last_wrench = (force, moment, np.asarray(base_velocity[:2], dtype=float))
