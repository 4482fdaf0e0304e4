"""The wind models by name: the one list that `wind.model` is checked against, each realized from
the wind section and the run's wind seed. A new model is a module and one line here, or a module
of its own named by its import path (uam_sim.plugins)."""

from __future__ import annotations

from collections.abc import Callable

from uam_sim.disturbances.base import Wind
from uam_sim.disturbances.wind import SumOfSinesGust
from uam_sim.params import WindParams
from uam_sim.plugins import resolve

WIND_MODELS: dict[str, Callable[[WindParams, int], Wind]] = {'paper': SumOfSinesGust.realize}


def check_wind(name: str) -> str:
    """`name` if it names a wind model, else a ParameterError naming wind.model."""
    resolve('wind.model', WIND_MODELS, name)
    return name


def make_wind(params: WindParams, seed: int) -> Wind:
    """The realization of the wind model `params.model` for `seed`."""
    return resolve('wind.model', WIND_MODELS, params.model)(params, seed)
