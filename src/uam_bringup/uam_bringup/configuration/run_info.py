"""What a bag says about the run that recorded it: the complete scenario (every default
filled in, so a run is reproducible from its bag alone), the git revision of the code,
and the parameters each node of a graph run was given.

With them, for readers without this code, the plant model's name and the coordinates that size
every array of the bag's messages (`model`: name, dimensions; uam_sim.models.base.Dimensions).

A scenario that flies a vehicle file (plant.vehicle) names it by its path on the machine that ran
it, so the run info also records the vehicle itself (`vehicle`: that path, the vehicle as a vehicle
file's mapping, its arm as joints, and the SHA-256 of that mapping). Reading it back, the file the
path names is used where it still holds the recorded vehicle; where it is gone or changed, the
recorded vehicle is written to the vehicle cache (paths.vehicle_cache, a file per digest) and the
scenario points there, so a bag is scored and rerun with the vehicle it was made with, on any
machine. A recorded vehicle whose digest does not match its mapping is refused as damaged.

It is stored as YAML in the bag's `uam/run_info` message (std_msgs/String at t = 0) and
in metadata.yaml under `custom_data.run_info`; the in-process runner and the graph
launcher write it, scoring reads it.
"""

from __future__ import annotations

import dataclasses
import hashlib
import os
import subprocess
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml

from uam_bringup.configuration.paths import vehicle_cache
from uam_bringup.configuration.scenario import Scenario, scenario_from_mapping
from uam_sim.models.registry import MODELS, make_model
from uam_sim.models.spatial.vehicle import load_vehicle, vehicle_file, vehicle_mapping
from uam_sim.params import ParameterError, UamParams, to_mapping

METADATA_KEY = 'run_info'   # the key under metadata.yaml's custom_data
REFERENCES = ('trajectory', 'caller')   # where the run's reference came from: its scenario's, or a caller's own


@dataclasses.dataclass(frozen=True)
class RunInfo:
    scenario: Scenario
    git_revision: str = 'unknown'
    node_parameters: Mapping[str, Mapping[str, Any]] = dataclasses.field(default_factory=dict)
    reference: str = REFERENCES[0]   # the scenario's trajectory, or a caller's own (uam_bringup.api.run)

    def to_yaml(self) -> str:
        vehicle = {'vehicle': recorded_vehicle(self.scenario.plant.vehicle)} if self.scenario.plant.vehicle else {}
        return yaml.safe_dump({'scenario': to_mapping(self.scenario), 'git_revision': self.git_revision,
                               'node_parameters': {name: dict(p) for name, p in self.node_parameters.items()},
                               'model': model_description(self.scenario), 'reference': self.reference,
                               **vehicle}, sort_keys=False)

    @classmethod
    def from_yaml(cls, text: str) -> RunInfo:
        """Raises ValueError (ParameterError) naming what is wrong."""
        try:
            data = yaml.safe_load(text)
        except yaml.YAMLError as error:
            raise ValueError(f'run info is not YAML: {error}') from None
        if not isinstance(data, dict) or not isinstance(data.get('scenario'), dict):
            raise ParameterError('run info: no scenario mapping')
        nodes = data.get('node_parameters') or {}
        reference = data.get('reference', REFERENCES[0])
        if reference not in REFERENCES:
            raise ParameterError(f"run info: reference {reference!r} is not one of {', '.join(REFERENCES)}")
        scenario = data['scenario']
        if 'vehicle' in data:
            scenario = _with_recorded_vehicle(scenario, data['vehicle'])
        return cls(scenario_from_mapping(scenario), str(data.get('git_revision', 'unknown')),
                   nodes if isinstance(nodes, dict) else {}, reference)


def _digest(vehicle: Mapping[str, Any]) -> str:
    """SHA-256 of a vehicle mapping's canonical YAML (keys sorted)."""
    return hashlib.sha256(yaml.safe_dump(dict(vehicle), sort_keys=True).encode()).hexdigest()


def recorded_vehicle(path: str) -> dict[str, Any]:
    """What a run info records of the vehicle file at `path` (module docstring): the vehicle the run's model
    was built from (vehicle_file's read, not the file again)."""
    mapping = vehicle_mapping(vehicle_file(path))
    return {'file': path, 'sha256': _digest(mapping), 'params': mapping}


def _with_recorded_vehicle(scenario: dict[str, Any], vehicle: Any) -> dict[str, Any]:
    """The scenario mapping with plant.vehicle the file of the recorded `vehicle` (module docstring)."""
    if not isinstance(vehicle, dict) or not isinstance(vehicle.get('params'), dict) \
            or not isinstance(vehicle.get('sha256'), str):
        raise ParameterError('run info: vehicle: expected a mapping with sha256 and params')
    digest = vehicle['sha256']
    if _digest(vehicle['params']) != digest:
        raise ParameterError(f'run info: vehicle: its params do not match their sha256 {digest[:12]}: damaged')
    plant = scenario.get('plant')
    if not isinstance(plant, dict) or not plant.get('vehicle'):
        return scenario
    try:
        if _digest(vehicle_mapping(load_vehicle(plant['vehicle']))) == digest:
            return scenario
    except (OSError, ValueError):   # gone, unreadable or no longer a vehicle: the recorded one then
        pass
    cached = vehicle_cache() / f'{digest}.yaml'
    if not cached.exists():
        partial = cached.with_suffix(f'.{os.getpid()}.part')
        try:
            partial.write_text(yaml.safe_dump(vehicle['params'], sort_keys=False))
            partial.replace(cached)             # whole or not at all: a reader never sees half a file
        except OSError as error:
            partial.unlink(missing_ok=True)
            raise ParameterError(f'run info: vehicle: cannot write the recorded vehicle to {cached} '
                                 f'({error.strerror or error})') from None
    return {**scenario, 'plant': {**plant, 'vehicle': str(cached)}}


def model_named(text: str) -> str:
    """The plant model a run info's text names (`model.name`, written for readers without this code), for a
    run info whose scenario cannot be read; the planar model where it names none this code knows."""
    try:
        data = yaml.safe_load(text) if text else None
    except yaml.YAMLError:
        return UamParams().model
    model = data.get('model') if isinstance(data, dict) else None
    name = model.get('name') if isinstance(model, dict) else None
    return name if isinstance(name, str) and name in MODELS else UamParams().model


def model_description(scenario: Scenario) -> dict[str, Any]:
    """The run's plant model: its name and the names of its coordinates, as plain YAML values."""
    dimensions = make_model(scenario.plant).dimensions
    return {'name': scenario.plant.model, 'dimensions': {
        name: sorted(value) if isinstance(value, frozenset) else list(value) if isinstance(value, tuple) else value
        for name, value in dimensions._asdict().items()}}


def git_revision(root: Path) -> str:
    """HEAD of the checkout at `root`, with '-dirty' when tracked files changed; 'unknown' outside git."""
    try:
        rev = subprocess.run(['git', 'rev-parse', 'HEAD'], cwd=root, capture_output=True, text=True,
                             check=True).stdout.strip()
        dirty = subprocess.run(['git', 'status', '--porcelain', '--untracked-files=no'], cwd=root,
                               capture_output=True, text=True).stdout.strip()
        return rev + ('-dirty' if dirty else '')
    except (OSError, subprocess.CalledProcessError):
        return 'unknown'
