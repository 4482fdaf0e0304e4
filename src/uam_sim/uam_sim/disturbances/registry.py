"""The wind models by name: the one list that `wind.model` is checked against, each realized from
the wind section and the run's wind seed. A new model is a module and one line here, or a module
of its own named by its import path (uam_sim.plugins)."""

from __future__ import annotations

from collections.abc import Callable

from uam_sim.disturbances.base import Wind
from uam_sim.disturbances.dryden import DrydenGust
from uam_sim.disturbances.wind import SumOfSinesGust
from uam_sim.params import WindParams
from uam_sim.plugins import resolve

# A model's realization of (its parameters, the run's wind seed, the world axes of the plant model
# (uam_sim.disturbances.base), the step dt [s]).
WindFactory = Callable[[WindParams, int, tuple[str, ...], float], Wind]
WIND_MODELS: dict[str, WindFactory] = {'paper': SumOfSinesGust.realize, 'mil_f_8785c': DrydenGust.realize}


def check_wind(name: str) -> str:
    """`name` if it names a wind model, else a ParameterError naming wind.model."""
    resolve('wind.model', WIND_MODELS, name)
    return name


def make_wind(params: WindParams, seed: int, axes: tuple[str, ...], dt: float) -> Wind:
    """The realization of the wind model `params.model` for `seed`, in the world `axes`, sampled every dt [s]."""
    return resolve('wind.model', WIND_MODELS, params.model)(params, seed, axes, dt)
