"""The kinematic and inertial terms of one configuration that the CLIK algorithms
use, from the chain's positions (paper Eqs 3, 5, 6).

    J_b = [I | perp(p_e - r_B)],  J column j = perp(p_e - p_j)               (Eq 3)
    H_b = [[M I, M perp(d)], [M perp(d)^T, I_B + sum I_i + m_i |c_i - r_B|^2]]
    H_bm column j = (perp(sum_{i>=j} m_i (c_i - p_j)),
                     sum_{i>=j} I_i + m_i (c_i - r_B) . (c_i - p_j))        (Eq 5, 6)

with d = r_G - r_B. The rows (H_b, H_bm) map xi_dot to the momentum (p, K about
the base CoG). The arithmetic is kernels.snapshot, the terms a ModelTerms (the model
interface's, which PlanarModel.terms returns); the oracle's mass_matrix builds the
same from Jacobians in the tests, which compare them.
"""

from __future__ import annotations

import numpy as np

from uam_sim.models.compiled import ModelTerms
from uam_sim.models.planar import kernels
from uam_sim.models.planar.newton_euler import chain
from uam_sim.params import UamParams
from uam_sim.vectors import Vector


def snapshot(params: UamParams, base_pose: Vector, q: Vector) -> ModelTerms:
    """The model terms of the configuration (base_pose, q) (kernels.snapshot)."""
    c = chain(params)
    return ModelTerms(*kernels.snapshot(c.base, c.links, np.asarray(base_pose, dtype=np.float64),
                                        np.asarray(q, dtype=np.float64)))
