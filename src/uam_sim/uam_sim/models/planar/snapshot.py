"""The kinematic and inertial terms of one configuration that the CLIK algorithms
use, from the chain's positions (paper Eqs 3, 5, 6).

    J_b = [I | perp(p_e - r_B)],  J column j = perp(p_e - p_j)               (Eq 3)
    H_b = [[M I, M perp(d)], [M perp(d)^T, I_B + sum I_i + m_i |c_i - r_B|^2]]
    H_bm column j = (perp(sum_{i>=j} m_i (c_i - p_j)),
                     sum_{i>=j} I_i + m_i (c_i - r_B) . (c_i - p_j))        (Eq 5, 6)

with d = r_G - r_B. The rows (H_b, H_bm) map xi_dot to the momentum (p, K about
the base CoG). The arithmetic is kernels.snapshot; the oracle's mass_matrix builds the
same from Jacobians in the tests, which compare them.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from uam_sim.models.planar import kernels
from uam_sim.models.planar.newton_euler import chain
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
    """The model terms of the configuration (base_pose, q) (kernels.snapshot)."""
    c = chain(params)
    return Snapshot(*kernels.snapshot(c.base, c.links, np.asarray(base_pose, dtype=np.float64),
                                      np.asarray(q, dtype=np.float64)))
