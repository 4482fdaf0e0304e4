"""The controller's model of the plant: the true inertial parameters perturbed (Table 5).

Only the inertial parameters the paper lists change (m_B, m_i, I_B, I_Gi);
geometry is known exactly.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from uam_sim.params import ArmParams, ModelErrorParams, UamParams


def controller_model(true: UamParams, error: ModelErrorParams, seed: int | None = None) -> UamParams:
    """The parameters the controller believes in.

    'max': every parameter at +variation (the paper's runs); 'sampled': each
    factor uniform in [-variation, +variation], one draw per parameter from
    `seed`; 'none': the true parameters.
    """
    if error.mode == 'none':
        return true
    n = true.arm.n
    variation = {'uav_mass': np.array([error.uav_mass]), 'uav_inertia': np.array([error.uav_inertia]),
                 'link_mass': np.full(n, error.link_mass), 'link_inertia': np.full(n, error.link_inertia)}
    if error.mode == 'sampled':
        if seed is None:
            raise ValueError("model_error.mode 'sampled' needs a seed")
        rng = np.random.default_rng(seed)
        variation = {key: value * rng.uniform(-1.0, 1.0, size=value.shape) for key, value in variation.items()}
    uav = dataclasses.replace(true.uav, mass=true.uav.mass * (1 + variation['uav_mass'][0]),
                              inertia=true.uav.inertia * (1 + variation['uav_inertia'][0]))
    arm = ArmParams(tuple(np.asarray(true.arm.masses) * (1 + variation['link_mass'])),
                    tuple(np.asarray(true.arm.inertias) * (1 + variation['link_inertia'])),
                    true.arm.lengths, true.arm.com_distances)
    return dataclasses.replace(true, uav=uav, arm=arm)
