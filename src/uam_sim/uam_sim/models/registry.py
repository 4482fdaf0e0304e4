"""The plant models by name: the one list that `plant.model` is checked against and that builds
a model from the plant's parameters. A new model is a package under uam_sim/models/ and one
line here."""

from __future__ import annotations

from collections.abc import Callable

from uam_sim.models.base import PlantModel
from uam_sim.models.planar.model import PlanarModel
from uam_sim.params import ParameterError, UamParams, quoted

MODELS: dict[str, Callable[[UamParams], PlantModel]] = {PlanarModel.name: PlanarModel}


def check_model(name: str) -> str:
    """`name` if it is a registered model, else a ParameterError naming plant.model."""
    if name not in MODELS:
        raise ParameterError(f"plant.model: {quoted(name)} is not one of {', '.join(MODELS)}")
    return name


def make_model(params: UamParams) -> PlantModel:
    """The model `params.model` names, for these parameters."""
    return MODELS[check_model(params.model)](params)
