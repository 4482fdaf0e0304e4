"""A config file of the plant: its sections plant, wind, noise, model_error (config/plant.yaml)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

from uam_sim.params import ModelErrorParams, NoiseParams, UamParams, WindParams, from_mapping
from uam_sim.yaml_loading import load_yaml


@dataclasses.dataclass(frozen=True)
class PlantConfig:
    """Everything a config file of the plant holds."""

    plant: UamParams = dataclasses.field(default_factory=UamParams)
    wind: WindParams = dataclasses.field(default_factory=WindParams)
    noise: NoiseParams = dataclasses.field(default_factory=NoiseParams)
    model_error: ModelErrorParams = dataclasses.field(default_factory=ModelErrorParams)


def load_plant_config(path: str | Path) -> PlantConfig:
    """Read a YAML file with the sections plant, wind, noise, model_error (all optional)."""
    return from_mapping(PlantConfig, load_yaml(Path(path)))
