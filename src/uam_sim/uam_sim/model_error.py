"""The controller's model of the plant: the true inertial parameters perturbed (Table 5).

Only the inertial parameters the paper lists change (m_B, I_B, m_i, I_Gi); geometry is known
exactly. The factors are drawn here, for any model; each model applies them to its own parameters
(PlantModel.believed): the planar model to m_B, I_B, m_i, I_Gi, the spatial one to the base's mass
and inertia tensor and to each link's mass and inertia tensor.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from uam_sim.params import ModelErrorParams


class InertialFactors(NamedTuple):
    """Relative errors of the believed inertial parameters: each believed value is the true one times (1 + factor)."""

    uav_mass: float
    uav_inertia: float
    link_mass: np.ndarray       # (n,)
    link_inertia: np.ndarray    # (n,)


def inertial_factors(error: ModelErrorParams, joints: int, seed: int | None = None) -> InertialFactors | None:
    """The factors of model_error for an arm of `joints` joints; None for the true model ('none').

    'max': every parameter at +variation (the paper's runs); 'sampled': each factor uniform in
    [-variation, +variation], one draw per parameter from `seed`, in the order of InertialFactors.
    """
    if error.mode == 'none':
        return None
    variation = {'uav_mass': np.array([error.uav_mass]), 'uav_inertia': np.array([error.uav_inertia]),
                 'link_mass': np.full(joints, error.link_mass), 'link_inertia': np.full(joints, error.link_inertia)}
    if error.mode == 'sampled':
        if seed is None:
            raise ValueError("model_error.mode 'sampled' needs a seed")
        rng = np.random.default_rng(seed)
        variation = {key: value * rng.uniform(-1.0, 1.0, size=value.shape) for key, value in variation.items()}
    return InertialFactors(variation['uav_mass'][0], variation['uav_inertia'][0], variation['link_mass'],
                           variation['link_inertia'])
