"""The CLIK algorithms by name: swapping the controller is a parameter change."""

from __future__ import annotations

import numpy as np

from uam_clik.acceleration_clik import AccelerationClik
from uam_clik.clik import ClikParams
from uam_clik.velocity_clik import VelocityClik
from uam_sim.params import UamParams

CONTROLLERS = {'velocity': VelocityClik, 'acceleration': AccelerationClik}


def make_clik(params: ClikParams, model: UamParams, gravity_model: UamParams, q0, dt: float):
    """The controller named by params.algorithm, starting at rest at q0.

    `model` holds the controller's (perturbed) inertial parameters; `gravity_model`
    the masses of its known gravity force (the true ones by default).
    """
    return CONTROLLERS[params.algorithm](params, model, gravity_model, np.asarray(q0, dtype=float), dt)
