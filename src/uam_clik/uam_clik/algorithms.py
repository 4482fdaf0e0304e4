"""The CLIK algorithms by name: each name of clik.algorithm (uam_clik.params.ALGORITHMS) and
the class that runs it. Swapping the controller is a parameter change."""

from __future__ import annotations

import numpy as np

from uam_clik.acceleration_clik import AccelerationClik
from uam_clik.baselines import FixedBaseClik, FrozenArm
from uam_clik.controller import ClikController
from uam_clik.params import ClikParams
from uam_clik.velocity_clik import VelocityClik
from uam_sim.models.registry import believed_model, make_model
from uam_sim.params import ModelErrorParams, UamParams
from uam_sim.vectors import Vector

CONTROLLERS: dict[str, type[ClikController]] = {
    cls.algorithm: cls for cls in (VelocityClik, AccelerationClik, FixedBaseClik, FrozenArm)}


def make_clik(params: ClikParams, plant: UamParams, error: ModelErrorParams, error_seed: int | None, q0: Vector,
              dt: float) -> ClikController:
    """The controller named by params.algorithm, starting at rest at q0, believing in the plant `plant` with the
    inertial error `error` drawn from `error_seed` (uam_sim.models.registry.believed_model); the masses of its
    known gravity force the true ones or the believed (clik.gravity_masses)."""
    believed = believed_model(plant, error, error_seed)
    gravity = make_model(plant) if params.gravity_masses == 'true' else believed
    return CONTROLLERS[params.algorithm](params, believed, gravity, np.asarray(q0, dtype=float), dt)
