"""The plant models by name: the one list that `plant.model` is checked against and that builds
a model from the plant's parameters. A new model is a package under uam_sim/models/ and one
line here, or a module of its own named by its import path (uam_sim.plugins)."""

from __future__ import annotations

from uam_sim.model_error import inertial_factors
from uam_sim.models.base import PlantModel
from uam_sim.models.planar.model import PlanarModel
from uam_sim.models.spatial.model import SpatialModel
from uam_sim.models.start import InitialCondition, InitialParams
from uam_sim.params import ModelErrorParams, UamParams
from uam_sim.plugins import resolve

MODELS: dict[str, type[PlantModel]] = {model.name: model for model in (PlanarModel, SpatialModel)}


def model_class(name: str) -> type[PlantModel]:
    """The model class `name` (plant.model) names; a ParameterError naming plant.model if none."""
    return resolve('plant.model', MODELS, name)


def check_model(name: str) -> str:
    """`name` if it names a model, else a ParameterError naming plant.model."""
    model_class(name)
    return name


def make_model(params: UamParams) -> PlantModel:
    """The model `params.model` names, for these parameters."""
    return model_class(params.model)(params)


def initial_condition(params: UamParams, initial: InitialParams) -> InitialCondition:
    """Where a run of the plant `params` starts, from the scenario section `initial` (the model's own rule)."""
    return make_model(params).initial_condition(initial)


def believed_model(params: UamParams, error: ModelErrorParams, seed: int | None = None) -> PlantModel:
    """The model a controller believes in: the plant `params` with the inertial error `error` (Table 5) drawn
    from `seed` (uam_sim.model_error), applied by the model to its own parameters (PlantModel.believed)."""
    model = make_model(params)
    factors = inertial_factors(error, model.dimensions.joints, seed)
    return model if factors is None else model.believed(factors)
