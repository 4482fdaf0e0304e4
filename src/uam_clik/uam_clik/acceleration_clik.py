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

from uam_clik import kernels
from uam_clik.controller import ClikController


class AccelerationClik(ClikController):
    algorithm = 'acceleration'
    command_level = 'acceleration'
    kernel = staticmethod(kernels.acceleration_step)
