"""What the two CLIK algorithms share: their parameters and their output (paper Sec 3)."""

from __future__ import annotations

import dataclasses

import numpy as np

from uam_clik.momentum import MomentumPropagation, known_wrench
from uam_sim.model.snapshot import Snapshot, snapshot
from uam_sim.params import ParameterError, UamParams, check_number

ALGORITHMS = ('velocity', 'acceleration')
GRAVITY_MASSES = ('true', 'model')
BASE_VELOCITY = ('measured', 'momentum')
# About 2 % of the manipulability at the paper's start posture: 0.045 for J_gen, 0.72 for Eq 23's matrix.
DEFAULT_THRESHOLD = {'velocity': 1e-3, 'acceleration': 1e-2}


@dataclasses.dataclass(frozen=True)
class ClikParams:
    """The scenario's `clik` section (docs/controllers.md)."""

    algorithm: str = 'acceleration'
    kp: float = 100.0                    # K_P = kp I [1/s] (velocity) or [1/s^2] (acceleration)
    kd: float = 20.0                     # K_D = kd I [1/s], acceleration level only
    gravity_masses: str = 'true'         # masses of the known gravity force (Eqs 15, 16)
    base_velocity: str = 'measured'      # acceleration level: measured, or Eq 26 from the momentum
    momentum_gain: float = 0.0           # [1/s] pull of the propagated momentum toward Eq 6 with the
                                         # measured base velocity; 0 is the paper's pure propagation
    singular_threshold: float = 0.0      # manipulability below which damped least squares takes over;
                                         # 0: the algorithm's default (DEFAULT_THRESHOLD)
    damping: float = 0.01                # lambda of damped least squares

    def __post_init__(self) -> None:
        if self.algorithm not in ALGORITHMS:
            raise ParameterError(f"clik.algorithm: {self.algorithm!r} is not one of {', '.join(ALGORITHMS)}")
        if self.gravity_masses not in GRAVITY_MASSES:
            raise ParameterError(
                f"clik.gravity_masses: {self.gravity_masses!r} is not one of {', '.join(GRAVITY_MASSES)}")
        if self.base_velocity not in BASE_VELOCITY:
            raise ParameterError(
                f"clik.base_velocity: {self.base_velocity!r} is not one of {', '.join(BASE_VELOCITY)}")
        check_number('clik.kp', self.kp, 0.0, 1e6)
        check_number('clik.kd', self.kd, 0.0, 1e6)
        check_number('clik.momentum_gain', self.momentum_gain, 0.0, 1e3)
        check_number('clik.singular_threshold', self.singular_threshold, 0.0, 1e3)
        check_number('clik.damping', self.damping, 0.0, 1e3, low_open=True)

    @property
    def threshold(self) -> float:
        """The singularity threshold in force."""
        return self.singular_threshold or DEFAULT_THRESHOLD[self.algorithm]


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


class ClikController:
    """State and momentum bookkeeping common to both algorithms.

    The controller keeps its own joint angles and rates (starting at rest at q0) and the
    momentum of Eq 14, advanced each step with the known wrench of the previous one.
    """

    algorithm = ''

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

    def _begin_step(self, base_pose: np.ndarray, base_twist: np.ndarray) -> Snapshot:
        """Advance the momentum by Eq 14 (and the optional correction); the model terms at q."""
        if self._last_wrench is not None:
            self.momentum.advance(*self._last_wrench, self.dt)
        terms = snapshot(self.model, base_pose, self.q)
        if self.params.momentum_gain > 0.0:
            self.momentum.correct(terms.momentum_rows @ np.concatenate([base_twist, self.dq]),
                                  self.params.momentum_gain, self.dt)
        return terms

    def _known_wrench(self, base_pose: np.ndarray, terms: Snapshot, u1: float, u2: float,
                      base_velocity: np.ndarray) -> tuple[np.ndarray, float]:
        """This step's known wrench (Eqs 15, 16), also kept for the next step's Eq 14."""
        force, moment = known_wrench(self.gravity_model, base_pose, terms.cogs, u1, u2)
        self._last_wrench = (force, moment, np.asarray(base_velocity[:2], dtype=float))
        return force, moment
