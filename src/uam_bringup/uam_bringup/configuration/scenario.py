"""Scenario files: everything that determines a run, together with its seed.

A scenario is a YAML file in config/scenarios/ with the sections below; a missing
key takes the paper's default (the dataclass defaults), an unknown key is an
error. Any value can be overridden by a dotted key, e.g. `clik.kp=50` or
`wind.enabled=false`, an element of a list by its index, e.g. `impulses.0.peak=14`;
the value is read as YAML.

    name, description            text
    claim                        the paper's claim and the thresholds that judge it (claim.py)
    seed                         one integer; wind, noise and model-error streams derive from it
    dt                           [s], uam_sim.params.DT (1 ms) by default
    plant, wind, noise, model_error, impulses, initial, pid, clik, trajectory
"""

from __future__ import annotations

import copy
import dataclasses
import re
import time
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from uam_bringup.configuration.claim import Claim
from uam_bringup.configuration.paths import repository_root, vehicle_path
from uam_clik.params import ClikParams
from uam_clik.trajectory import TrajectoryParams
from uam_sim.control.pid_hover import PidGains
from uam_sim.disturbances.impulse import Impulse, check_duration, impulses_from_list
from uam_sim.disturbances.registry import check_wind
from uam_sim.models.registry import check_model, make_model
from uam_sim.models.start import InitialParams
from uam_sim.params import (
    DT,
    DT_RANGE,
    ModelErrorParams,
    NoiseParams,
    ParameterError,
    UamParams,
    WindParams,
    check_number,
    from_mapping,
    quoted,
)
from uam_sim.yaml_loading import load_yaml


@dataclasses.dataclass(frozen=True)
class Seeds:
    """Independent streams derived from the run's seed."""

    wind: int
    noise: int
    model_error: int

    @classmethod
    def from_seed(cls, seed: int) -> Seeds:
        children = np.random.SeedSequence(seed).spawn(3)
        wind, noise, model = (int(c.generate_state(1)[0]) for c in children)
        return cls(wind, noise, model)


NAME = re.compile(r'[A-Za-z0-9_.-]{1,100}')
MAX_STEPS = 10_000_000   # about 2.8 h at 1 kHz: what the plant node accepts
# An in-process run keeps its whole record in memory: peak RSS grows by 6.1 kB per step with
# the 2-link arm and 6.2 kB with the 3-link one (fig12_acc, fig13_acc_3dof: 8,000 and 48,000
# steps, ru_maxrss). A run that would need more than MAX_RUN_BYTES is refused before it starts,
# instead of growing for hours and writing nothing if stopped: about 690,000 steps at 1 kHz.
BYTES_PER_STEP = 6_200
MAX_RUN_BYTES = 4 << 30


@dataclasses.dataclass(frozen=True)
class Scenario:
    name: str
    description: str = ''
    claim: Claim = dataclasses.field(default_factory=Claim)
    seed: int = 1
    dt: float = DT
    plant: UamParams = dataclasses.field(default_factory=UamParams)
    wind: WindParams = dataclasses.field(default_factory=WindParams)
    noise: NoiseParams = dataclasses.field(default_factory=NoiseParams)
    model_error: ModelErrorParams = dataclasses.field(default_factory=ModelErrorParams)
    impulses: tuple[Impulse, ...] = ()
    initial: InitialParams = dataclasses.field(default_factory=InitialParams)
    pid: PidGains = dataclasses.field(default_factory=PidGains)
    clik: ClikParams = dataclasses.field(default_factory=ClikParams)
    trajectory: TrajectoryParams = dataclasses.field(default_factory=TrajectoryParams)

    def __post_init__(self) -> None:
        # The name becomes a directory name under bags/: letters, digits, '_', '-', '.', no path.
        if not isinstance(self.name, str) or not NAME.fullmatch(self.name) or self.name.strip('.') == '':
            raise ParameterError(f'name: {quoted(self.name)} must be letters, digits, _ - . '
                                 '(it names the bag directory)')
        if not isinstance(self.description, str):
            raise ParameterError(f'description: expected text, got {quoted(self.description)}')
        object.__setattr__(self, 'impulses', impulses_from_list(self.impulses))
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise ParameterError(f'seed: expected an integer >= 0, got {quoted(self.seed)}')
        check_number('dt', self.dt, *DT_RANGE)
        check_model(self.plant.model)
        if self.plant.vehicle:   # resolved to its file here, and read now: a bad file fails at load, by name
            object.__setattr__(self, 'plant', dataclasses.replace(self.plant,
                                                                  vehicle=str(vehicle_path(self.plant.vehicle))))
            make_model(self.plant)
        check_wind(self.wind.model)
        if self.steps > MAX_STEPS:
            raise ParameterError(f'trajectory.t_path + trajectory.t_post over dt: {self.duration:g} s / {self.dt:g} s '
                                 f'= {self.steps} steps, more than the {MAX_STEPS} a run may have')
        if self.steps * BYTES_PER_STEP > MAX_RUN_BYTES:
            raise ParameterError(f'trajectory.t_path + trajectory.t_post over dt: {self.steps} steps would need about '
                                 f'{self.steps * BYTES_PER_STEP / 1e9:.1f} GB of memory in one run '
                                 f'({BYTES_PER_STEP / 1e3:.1f} kB a step), more than the {MAX_RUN_BYTES / 1e9:.1f} GB '
                                 f'allowed; at most {MAX_RUN_BYTES // BYTES_PER_STEP} steps')
        for i, impulse in enumerate(self.impulses):
            if impulse.start >= self.duration:
                raise ParameterError(f'impulses[{i}].start: {impulse.start:g} s is not before the end of the run '
                                     f'({self.duration:g} s); allowed [0, {self.duration:g})')
            check_duration(f'impulses[{i}]', impulse, self.dt)

    @property
    def duration(self) -> float:
        return self.trajectory.duration

    @property
    def steps(self) -> int:
        return int(round(self.duration / self.dt))

    @property
    def seeds(self) -> Seeds:
        return Seeds.from_seed(self.seed)


def default_bag(scenario: Scenario) -> Path:
    """bags/<scenario>_<time>_<algorithm>_s<seed> of the checkout: where a run's bag goes unless told."""
    stamp = time.strftime('%Y%m%d-%H%M%S')
    return repository_root() / 'bags' / f'{scenario.name}_{stamp}_{scenario.clik.algorithm}_s{scenario.seed}'


def scenario_from_mapping(data: Mapping[str, Any]) -> Scenario:
    """A scenario from its YAML mapping (unknown keys are errors naming the allowed ones)."""
    if isinstance(data, Mapping) and 'name' not in data:
        raise ParameterError('name: every scenario needs a name')
    return from_mapping(Scenario, data, '')


def apply_overrides(data: Mapping[str, Any], overrides: Iterable[str]) -> dict[str, Any]:
    """A copy of `data` with each `dotted.key=value` set (the value parsed as YAML); a part of
    the key that is a number indexes a list that exists (`impulses.0.peak`)."""
    result = copy.deepcopy(dict(data))
    for item in overrides:
        key, sep, raw = item.partition('=')
        if not sep or not key:
            raise ParameterError(f"override {quoted(item)}: expected key=value, e.g. clik.kp=50")
        try:
            value = load_yaml(raw, f'override {quoted(item)}: the value')
        except yaml.YAMLError as error:
            raise ParameterError(f"override {quoted(item)}: the value is not YAML ({_first_line(error)})") from None
        node: Any = result
        parts = key.split('.')
        for part in parts[:-1]:
            node = _child(node, part, item)
        if isinstance(node, list):
            node[_index(node, parts[-1], item)] = value
        else:
            node[parts[-1]] = value
    return result


def _index(node: list[Any], part: str, item: str) -> int:
    if not node:
        raise ParameterError(f'override {quoted(item)}: the list is empty; set the whole list instead')
    if not part.isdigit() or int(part) >= len(node):
        raise ParameterError(f'override {quoted(item)}: {part} is not an index of a list of {len(node)}; '
                             f'allowed 0 to {len(node) - 1}')
    return int(part)


def _child(node: Any, part: str, item: str) -> Any:
    """The section or list element `part` of `node`; a missing section is made."""
    child = node[_index(node, part, item)] if isinstance(node, list) else node.setdefault(part, {})
    if not isinstance(child, (dict, list)):
        raise ParameterError(f'override {quoted(item)}: {part} is not a section')
    return child


def load_scenario_data(path: str | Path) -> dict[str, Any]:
    try:
        data = load_yaml(Path(path))
    except (OSError, UnicodeDecodeError) as error:
        raise ParameterError(f'{path}: cannot be read as a scenario file ({type(error).__name__}: {error})') from None
    except yaml.YAMLError as error:
        raise ParameterError(f'{path}: not a YAML scenario file ({_first_line(error)})') from None
    if not isinstance(data, dict):
        raise ParameterError(f'{path}: a scenario file holds a mapping')
    return data


def _first_line(error: Exception) -> str:
    return ' '.join(str(error).split())


def load_scenario(path: str | Path, overrides: Iterable[str] = (), seed: int | None = None) -> Scenario:
    """The scenario of a file, with dotted-key overrides and an optional seed."""
    data = apply_overrides(load_scenario_data(path), overrides)
    if seed is not None:
        data['seed'] = seed
    return scenario_from_mapping(data)
