"""The controller's model of the plant: the true inertial parameters perturbed (Table 5).

Only the inertial parameters the paper lists change (m_B, I_B, m_i, I_Gi); geometry is known
exactly. The factors are drawn here, for any model; each model applies them to its own parameters
(PlantModel.believed): the planar model to m_B, I_B, m_i, I_Gi, the spatial one to the base's mass
and inertia tensor and to each link's mass and inertia tensor. Beyond the paper, a full 3x3 error of
the base's tensor: its principal axes turned (model_error.inertia_axes), for the spatial model.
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
    uav_axes: np.ndarray        # (3,) [rad] the rotation vector that turns the base inertia's axes (0: not turned)


def inertial_factors(error: ModelErrorParams, joints: int, seed: int | None = None) -> InertialFactors | None:
    """The factors of model_error for an arm of `joints` joints; None for the true model ('none').

    'max': every parameter at +variation (the paper's runs); 'sampled': each factor uniform in
    [-variation, +variation], one draw per parameter from `seed`, in the order of InertialFactors. The turn
    of the base's axes (model_error.inertia_axes, drawn last and only when it is not 0, so the paper's
    factors are the same draws with it or without): 'max' the whole angle about (1, 1, 1)/sqrt(3);
    'sampled' an angle uniform in [0, inertia_axes] about a uniformly random axis.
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
    axes = np.zeros(3)
    if error.inertia_axes:
        if error.mode == 'max':
            axes = np.full(3, error.inertia_axes / np.sqrt(3.0))
        else:
            direction = rng.standard_normal(3)
            axes = direction / np.linalg.norm(direction) * rng.uniform(0.0, error.inertia_axes)
    return InertialFactors(variation['uav_mass'][0], variation['uav_inertia'][0], variation['link_mass'],
                           variation['link_inertia'], axes)
