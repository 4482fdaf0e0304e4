"""The base controllers by name: a model names the one that holds it (PlantModel.hover), which is
built from the scenario's `pid` section (the base controller's gains) and the run's start. A new
controller is a module and one line here, or a module of its own named by its import path
(uam_sim.plugins)."""

from __future__ import annotations

from collections.abc import Callable

from uam_sim.control.base import HoverController
from uam_sim.control.geometric import GeometricHover
from uam_sim.control.pid_hover import PidGains, PidHover
from uam_sim.control.spatial_pid import SpatialPid
from uam_sim.models.base import PlantModel
from uam_sim.models.start import InitialCondition
from uam_sim.plugins import resolve

HoverFactory = Callable[[PlantModel, PidGains, InitialCondition], HoverController]
CONTROLLERS: dict[str, HoverFactory] = {'pid': PidHover.holding, 'spatial_pid': SpatialPid.holding,
                                        'se3': GeometricHover.holding}


def make_hover(model: PlantModel, gains: PidGains, initial: InitialCondition) -> HoverController:
    """The base controller `pid.controller` names, else the model's own (PlantModel.hover), holding `model`
    at the start `initial` with `gains`."""
    if gains.controller:
        return resolve('pid.controller', CONTROLLERS, gains.controller)(model, gains, initial)
    return resolve(f'{model.name} model: hover controller', CONTROLLERS, model.hover)(model, gains, initial)
