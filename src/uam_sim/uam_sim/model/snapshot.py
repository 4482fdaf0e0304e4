"""The kinematic and inertial terms of one configuration that the CLIK algorithms
use, from the chain's positions (paper Eqs 3, 5, 6).

    J_b = [I | perp(p_e - r_B)],  J column j = perp(p_e - p_j)               (Eq 3)
    H_b = [[M I, M perp(d)], [M perp(d)^T, I_B + sum I_i + m_i |c_i - r_B|^2]]
    H_bm column j = (perp(sum_{i>=j} m_i (c_i - p_j)),
                     sum_{i>=j} I_i + m_i (c_i - r_B) . (c_i - p_j))        (Eq 5, 6)

with d = r_G - r_B. The rows (H_b, H_bm) map xi_dot to the momentum (p, K about
the base CoG). Written over floats for speed; the oracle's mass_matrix builds the
same from Jacobians in the tests, which compare them.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from uam_sim.model.newton_euler import composite_base, positions
from uam_sim.params import UamParams
from uam_sim.vectors import Vector


@dataclasses.dataclass(frozen=True)
class Snapshot:
    ee: np.ndarray       # end-effector position (2,) [m]
    jb: np.ndarray       # J_b (2, 3)
    jm: np.ndarray       # J (2, n)
    hb: np.ndarray       # H_b (3, 3)
    hbm: np.ndarray      # H_bm (3, n)
    cogs: np.ndarray     # link CoGs (n, 2) [m]

    @property
    def momentum_rows(self) -> np.ndarray:
        """[H_b H_bm] (3, 3+n)."""
        return np.hstack([self.hb, self.hbm])

    @property
    def ee_jacobian(self) -> np.ndarray:
        """[J_b J] (2, 3+n)."""
        return np.hstack([self.jb, self.jm])


def snapshot(params: UamParams, base_pose: Vector, q: Vector) -> Snapshot:
    """The model terms of the configuration (base_pose, q), from the chain's positions."""
    arm = params.arm
    n = arm.n
    chain = positions(params, base_pose, q)
    bx, bz = chain.base
    ex, ez = chain.ee
    kx, kz, inertia = composite_base(params, chain)
    hbm = np.empty((3, n))
    jm = np.empty((2, n))
    # Suffix sums over links i >= j: mass, first moment sum m c, and the pieces of
    # sum m (c - r_B).(c - p_j) = sum m (c - r_B).c - p_j . sum m (c - r_B).
    mass = mom_x = mom_z = rel_x = rel_z = rel_c = rot = 0.0
    for j in range(n - 1, -1, -1):
        m = arm.masses[j]
        cx, cz = chain.cogs[j]
        rx, rz = cx - bx, cz - bz
        mass += m
        mom_x += m * cx
        mom_z += m * cz
        rel_x += m * rx
        rel_z += m * rz
        rel_c += m * (rx * cx + rz * cz)
        rot += arm.inertias[j]
        jx, jz = chain.joints[j]
        hbm[0, j] = -(mom_z - mass * jz)
        hbm[1, j] = mom_x - mass * jx
        hbm[2, j] = rot + rel_c - (jx * rel_x + jz * rel_z)
        jm[0, j] = -(ez - jz)
        jm[1, j] = ex - jx
    total = params.total_mass
    hb = np.array([[total, 0.0, kx], [0.0, total, kz], [kx, kz, inertia]])
    jb = np.array([[1.0, 0.0, -(ez - bz)], [0.0, 1.0, ex - bx]])
    return Snapshot(np.array([ex, ez]), jb, jm, hb, hbm, np.array(chain.cogs))
