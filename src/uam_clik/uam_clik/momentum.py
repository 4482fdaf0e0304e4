"""The momentum the CLIK believes in: known external forces and their integral
(paper Eqs 12-16).

Known forces are gravity and the propellers' U1, U2 (Eq 15, 16):

    f_ext = R(pitch) (0, U1) + (0, -m_UAM g) = (-U1 sin pitch, U1 cos pitch - m_UAM g)
    m_ext = U2 + (r_G - r_B) x (0, -m_UAM g)        (about the base CoG)

The momentum h = (p, K about the base CoG) is propagated by Eq 14 (explicit
Euler, forces of the previous step; kernels.advance_momentum, in each step of the CLIK):

    p_k = p_{k-1} + f_ext,k-1 dt
    K_k = K_{k-1} + (-v_B,k-1 x p_{k-1} + m_ext,k-1) dt

Which masses the gravity terms use is a choice (docs/conventions.md): by default the true
ones (gravity "can be predicted with good accuracy"); the controller's perturbed
ones are the option, which leaves a phantom net force (thrust balances the true
weight) that the propagation integrates. Not in the paper, and off by default
(`clik.momentum_gain`): each step pulls h toward Eq 6 with the measured base velocity
(kernels.correct_momentum), which recovers from an unknown impulse at the price of
letting the measurement noise in with that bandwidth (docs/controllers.md).
"""

from __future__ import annotations

import numpy as np

from uam_clik import kernels
from uam_sim.models.registry import make_model
from uam_sim.params import UamParams
from uam_sim.vectors import Vector


def known_wrench(params: UamParams, base_pose: Vector, cogs: np.ndarray, actuation: Vector) -> np.ndarray:
    """The known wrench (f_ext [N], m_ext [N m] about the base CoG) of Eqs 15-16 with the masses of
    `params` (the model's compiled known_wrench) under `actuation` (U1 [N], U2 [N m]); `cogs` are
    the link CoG positions (n, t)."""
    return kernels.known_wrench_of(make_model(params).chain, np.asarray(base_pose, dtype=np.float64),
                                   np.asarray(cogs, dtype=np.float64), np.asarray(actuation, dtype=np.float64))
