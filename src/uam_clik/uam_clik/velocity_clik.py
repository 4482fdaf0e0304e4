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

from uam_clik import kernels
from uam_clik.controller import ClikController


class VelocityClik(ClikController):
    algorithm = 'velocity'
    command_level = 'rate'
    kernel = staticmethod(kernels.velocity_step)
