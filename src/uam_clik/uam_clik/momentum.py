"""The momentum the CLIK believes in: known external forces and their integral
(paper Eqs 12-16).

Known forces are gravity and the propellers' U1, U2 (Eq 15, 16):

    f_ext = R(pitch) (0, U1) + (0, -m_UAM g) = (-U1 sin pitch, U1 cos pitch - m_UAM g)
    m_ext = U2 + (r_G - r_B) x (0, -m_UAM g)        (about the base CoG)

The momentum h = (p, K about the base CoG) is propagated by Eq 14 (explicit
Euler, forces of the previous step):

    p_k = p_{k-1} + f_ext,k-1 dt
    K_k = K_{k-1} + (-v_B,k-1 x p_{k-1} + m_ext,k-1) dt

Which masses the gravity terms use is a choice (docs/conventions.md): by default the true
ones (gravity "can be predicted with good accuracy"); the controller's perturbed
ones are the option, which leaves a phantom net force (thrust balances the true
weight) that the propagation integrates.
"""

from __future__ import annotations

import numpy as np

from uam_clik import kernels
from uam_sim.model.newton_euler import chain
from uam_sim.params import UamParams
from uam_sim.vectors import Vector


def known_wrench(params: UamParams, base_pose: Vector, cogs: np.ndarray, u1: float,
                 u2: float) -> tuple[np.ndarray, float]:
    """(f_ext (2,) [N], m_ext [N m]) of Eqs 15-16 with the masses of `params` (kernels.known_wrench).

    `cogs` are the link CoG positions (n, 2); m_UAM (r_G - r_B) = sum m_i (c_i - r_B).
    """
    c = chain(params)
    force, moment = kernels.known_wrench(c.base, c.links, np.asarray(base_pose, dtype=np.float64),
                                         np.asarray(cogs, dtype=np.float64), float(u1), float(u2))
    return force, float(moment)


class MomentumPropagation:
    """h = (p_x, p_z, K_B) integrated from the known forces by Eq 14."""

    def __init__(self, initial: Vector = (0.0, 0.0, 0.0)) -> None:
        self.h = np.array(initial, dtype=float)

    def advance(self, force: np.ndarray, moment: float, base_velocity: Vector, dt: float) -> None:
        """One step of Eq 14 with the forces and base velocity v_B of the previous step."""
        self.h = kernels.advance_momentum(self.h, np.asarray(force, dtype=np.float64), float(moment),
                                          np.asarray(base_velocity, dtype=np.float64), dt)

    def correct(self, measured: np.ndarray, gain: float, dt: float) -> None:
        """Pull h toward a momentum computed from measurements (Eq 6) at rate `gain` [1/s].

        Not in the paper: propagation from known forces never recovers from an
        unknown impulse (docs/controllers.md); this first-order filter does, at the
        price of letting the measurement noise in with bandwidth `gain`.
        """
        self.h = kernels.correct_momentum(self.h, np.asarray(measured, dtype=np.float64), gain, dt)
