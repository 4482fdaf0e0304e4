"""Acceleration-level CLIK (paper Sec 3.2, Eqs 21-28).

Each step k solves the stacked system of Eq 23 for (x_b_ddot, q_ddot):

    [H_b  H_bm] [x_b_ddot]   [z1]     z1 = h_dot - h_dot_0                         (Eq 21, 28)
    [J_b  J   ] [q_ddot  ] = [z2]     z2 = x_ddot_e,des - x_ddot_e,0 + K_P e + K_D e_dot  (Eq 25, 27)

h_dot = (f_ext, m_ext - v_B x p) from the known forces (momentum.py) with the
moving-point term of K about the base CoG; x_ddot_e,0 and h_dot_0 come from the
Newton-Euler forward recursion at zero generalized acceleration. The base velocity
is measured, or (base_velocity: momentum) computed by Eq 26 from the propagated
momentum. The inverse is the minimum-norm one for a redundant arm, damped least
squares near a singularity.

The joint rates and angles are the controller's own, integrated exactly over the
step with the constant q_ddot the plant applies, so they equal the plant's.
"""

from __future__ import annotations

import numpy as np

from uam_clik.controller import ClikController, ClikOutput
from uam_clik.momentum import known_wrench
from uam_clik.singularity import robust_solve
from uam_clik.trajectory import Reference
from uam_sim.control.pid_hover import Thrust
from uam_sim.model.newton_euler import cross, zero_acceleration_terms
from uam_sim.sensors.noise import BaseState


class AccelerationClik(ClikController):
    algorithm = 'acceleration'
    default_threshold = 1e-2     # about 2 % of w(Eq 23's matrix) = 0.72 at the paper's start posture

    def step(self, measured: BaseState, thrust: Thrust, reference: Reference) -> ClikOutput:
        terms = self._begin_step(measured)
        base_pose, base_twist = measured
        x_des, v_des, a_des = reference
        hb, hbm = terms.hb, terms.hbm
        if self.params.base_velocity == 'measured':
            base_velocity = np.asarray(base_twist, dtype=float)
        else:
            base_velocity = np.linalg.solve(hb, self.momentum.h - hbm @ self.dq)    # Eq 26
        p = (hb @ base_velocity + hbm @ self.dq)[:2]
        force, moment = known_wrench(self.gravity_model, base_pose, terms.cogs, *thrust)
        self._keep_wrench(force, moment, base_velocity)
        h_dot = np.array([force[0], force[1], moment - cross(base_velocity[:2], p)])
        ee_acc0, h_dot0 = zero_acceleration_terms(self.model, base_pose, base_velocity, self.q, self.dq)

        error = x_des - terms.ee
        error_rate = v_des - terms.jb @ base_velocity - terms.jm @ self.dq
        z2 = a_des - ee_acc0 + self.params.kp * error + self.params.kd * error_rate
        stacked = np.vstack([terms.momentum_rows, terms.ee_jacobian])
        solution = robust_solve(stacked, np.concatenate([h_dot - h_dot0, z2]),
                                self.params.threshold, self.params.damping)
        ddq = solution.x[3:]
        self.q = self.q + self.dt * self.dq + 0.5 * self.dt ** 2 * ddq
        self.dq = self.dq + self.dt * ddq
        return ClikOutput(self.q, self.dq, ddq, error, solution.manipulability, solution.singular)
