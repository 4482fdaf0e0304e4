"""What a bag says about the run that recorded it: the complete scenario (every default
filled in, so a run is reproducible from its bag alone), the git revision of the code,
and the parameters each node of a graph run was given.

With them, for readers without this code, the plant model's name and the coordinates that size
every array of the bag's messages (`model`: name, dimensions; uam_sim.models.base.Dimensions).

It is stored as YAML in the bag's `uam/run_info` message (std_msgs/String at t = 0) and
in metadata.yaml under `custom_data.run_info`; the in-process runner and the graph
launcher write it, scoring reads it.
"""

from __future__ import annotations

import dataclasses
import subprocess
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml

from uam_bringup.configuration.scenario import Scenario, scenario_from_mapping
from uam_sim.models.registry import make_model
from uam_sim.params import ParameterError, to_mapping

METADATA_KEY = 'run_info'   # the key under metadata.yaml's custom_data
REFERENCES = ('trajectory', 'caller')   # where the run's reference came from: its scenario's, or a caller's own


@dataclasses.dataclass(frozen=True)
class RunInfo:
    scenario: Scenario
    git_revision: str = 'unknown'
    node_parameters: Mapping[str, Mapping[str, Any]] = dataclasses.field(default_factory=dict)
    reference: str = REFERENCES[0]   # the scenario's trajectory, or a caller's own (uam_bringup.api.run)

    def to_yaml(self) -> str:
        return yaml.safe_dump({'scenario': to_mapping(self.scenario), 'git_revision': self.git_revision,
                               'node_parameters': {name: dict(p) for name, p in self.node_parameters.items()},
                               'model': model_description(self.scenario), 'reference': self.reference},
                              sort_keys=False)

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
        return cls(scenario_from_mapping(data['scenario']), str(data.get('git_revision', 'unknown')),
                   nodes if isinstance(nodes, dict) else {}, reference)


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
