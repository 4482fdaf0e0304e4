"""Velocity-level CLIK with the Generalized Jacobian (paper Sec 3.1, Eqs 8-20).

Each step k, with the measured base pose and the controller's own joint angles q_k:

    J_gen = J - J_b H_b^-1 H_bm                                   (Eq 10)
    q_dot_k = J_gen^+ (x_dot_e,des - J_b H_b^-1 h_k + K_P e_k)     (Eq 20)

with h_k propagated from the known forces (Eq 14, momentum.py), e_k = x_e,des - x_e
and x_e from forward kinematics of the measured base pose and q_k. The pseudo-
inverse is the minimum-norm one (redundant arm); near a singularity, damped least
squares (singularity.py).

The plant turns the velocity command into q_ddot = (q_dot_k - q_dot_k-1) / dt over
the step, so the joint rate ramps linearly; the controller integrates its q with
the same trapezoid, q_k+1 = q_k + dt (q_dot_k-1 + q_dot_k) / 2, which keeps its q
equal to the plant's.
"""

from __future__ import annotations

import numpy as np

from uam_clik.clik import ClikOutput, ClikParams
from uam_clik.momentum import MomentumPropagation, known_wrench
from uam_clik.singularity import robust_solve
from uam_sim.model.plant import joint_acceleration_from_velocity
from uam_sim.model.snapshot import snapshot
from uam_sim.params import UamParams


class VelocityClik:
    algorithm = 'velocity'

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

    def step(self, base_pose: np.ndarray, base_twist: np.ndarray, u1: float, u2: float,
             reference: tuple[np.ndarray, np.ndarray, np.ndarray]) -> ClikOutput:
        """One control step with the measured base state and the current thrust command."""
        if self._last_wrench is not None:
            self.momentum.advance(*self._last_wrench, self.dt)
        x_des, v_des, _ = reference
        n = len(self.q)
        terms = snapshot(self.model, base_pose, self.q)
        if self.params.momentum_gain > 0.0:
            self.momentum.correct(terms.momentum_rows @ np.concatenate([base_twist, self.dq]),
                                  self.params.momentum_gain, self.dt)
        hb_inv = np.linalg.solve(terms.hb, np.column_stack([terms.hbm, self.momentum.h]))
        j_gen = terms.jm - terms.jb @ hb_inv[:, :n]
        error = x_des - terms.ee
        rhs = v_des - terms.jb @ hb_inv[:, n] + self.params.kp * error
        solution = robust_solve(j_gen, rhs, self.params.threshold, self.params.damping)
        dq = solution.x
        ddq = joint_acceleration_from_velocity(dq, self.dq, self.dt)
        force, moment = known_wrench(self.gravity_model, base_pose, terms.cogs, u1, u2)
        self._last_wrench = (force, moment, np.asarray(base_twist[:2], dtype=float))
        self.q = self.q + 0.5 * self.dt * (self.dq + dq)
        self.dq = dq
        return ClikOutput(self.q, dq, ddq, error, solution.manipulability, solution.singular)
