"""The CLIK algorithms by name: each name of clik.algorithm (uam_clik.params.ALGORITHMS) and
the class that runs it. Swapping the controller is a parameter change."""

from __future__ import annotations

import numpy as np

from uam_clik.acceleration_clik import AccelerationClik
from uam_clik.baselines import FixedBaseClik, FrozenArm
from uam_clik.controller import ClikController
from uam_clik.params import ClikParams
from uam_clik.velocity_clik import VelocityClik
from uam_sim.params import UamParams
from uam_sim.vectors import Vector

CONTROLLERS: dict[str, type[ClikController]] = {
    cls.algorithm: cls for cls in (VelocityClik, AccelerationClik, FixedBaseClik, FrozenArm)}


def make_clik(params: ClikParams, model: UamParams, gravity_model: UamParams, q0: Vector,
              dt: float) -> ClikController:
    """The controller named by params.algorithm, starting at rest at q0.

    `model` holds the controller's (perturbed) inertial parameters; `gravity_model`
    the masses of its known gravity force (the true ones by default).
    """
    return CONTROLLERS[params.algorithm](params, model, gravity_model, np.asarray(q0, dtype=float), dt)
