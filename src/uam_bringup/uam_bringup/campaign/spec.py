"""Campaign specs: a set of runs, each a base scenario at one point of a grid and one
realization (docs/campaigns.md).

A spec is a YAML file (config/campaigns/):

    name            text; names the results folder
    description     text
    scenarios       the base scenarios: names in config/scenarios or paths to .yaml files
    seed            the campaign seed (integer >= 0)
    realizations    how many realizations of wind, noise and model error per point, >= 1
    grid            {scenario key: [values]}: the cross product of the lists
    points          [{scenario key: value}]: listed points, each combined with every grid point
    compare         [[scenario A, scenario B]]: pairs compared run by run on the same seeds
    trace_every     [s] period of the error trace kept per run, for the envelope figures
    bisect          {key, low, high, tolerance}: each run becomes a search for the smallest
                    value of `key` at which the run fails (the disturbance-rejection envelope)

Realization r has the seed SeedSequence([seed, r]) gives, the same at every point and in
every scenario: the runs of one realization see the same wind, noise and model-error
streams, so two algorithms or two gains are compared on the same draws (paired), and
`uam run SCENARIO --seed S --set ...` reproduces any run alone.
"""

from __future__ import annotations

import dataclasses
import hashlib
import itertools
import json
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from uam_bringup.configuration.scenario import (
    NAME,
    Scenario,
    apply_overrides,
    load_scenario_data,
    scenario_from_mapping,
)
from uam_sim.params import ParameterError, check_number, from_mapping, quoted, shortened
from uam_sim.yaml_loading import load_yaml

MAX_REALIZATIONS = 100_000
MAX_RUNS = 1_000_000
KEYS = ('name', 'description', 'scenarios', 'seed', 'realizations', 'grid', 'points', 'compare', 'trace_every',
        'bisect')


def realization_seed(campaign_seed: int, realization: int) -> int:
    """The scenario seed of realization `realization` of a campaign seeded `campaign_seed`."""
    return int(np.random.SeedSequence([campaign_seed, realization]).generate_state(1)[0])


def override(key: str, value: Any) -> str:
    """`key=value` in `--set` syntax, read back by the scenario loader as `value`."""
    text = value if isinstance(value, str) and _reads_back(value) else json.dumps(value)
    return f'{key}={text}'


def _reads_back(text: str) -> bool:
    """Whether `text` as a `--set` value is read as this very text (not as a number, a list...)."""
    try:
        return bool(load_yaml(text) == text)
    except (yaml.YAMLError, ParameterError):
        return False


@dataclasses.dataclass(frozen=True)
class Bisection:
    """The smallest value of `key` in [low, high] at which a run fails (arm singular or base
    diverged), to `tolerance`, assuming that larger values fail whenever smaller ones do (a
    larger push is never easier to reject). E.g. the impulse peak `impulses.0.peak` [N]."""

    key: str
    low: float
    high: float
    tolerance: float

    def __post_init__(self) -> None:
        if not isinstance(self.key, str) or not self.key:
            raise ParameterError(f'bisect.key: expected a scenario key, e.g. impulses.0.peak, got {quoted(self.key)}')
        check_number('bisect.low', self.low)
        check_number('bisect.high', self.high, low=float(self.low), low_open=True)
        check_number('bisect.tolerance', self.tolerance, low=0.0, high=self.high - self.low, low_open=True)

    @property
    def steps(self) -> int:
        """Runs of one search at most: both ends, then halving to the tolerance."""
        return 2 + max(0, math.ceil(math.log2((self.high - self.low) / self.tolerance)))


@dataclasses.dataclass(frozen=True)
class PlannedRun:
    """One run of a campaign: everything a worker needs, with no file to read."""

    run_id: str                     # '<scenario>/<point index>/<realization>'
    scenario: str
    point: tuple[tuple[str, Any], ...]   # (key, value) overrides of the base scenario
    realization: int
    seed: int
    data: Mapping[str, Any]         # the scenario mapping, overrides and seed applied
    trace_every: float
    bisection: Bisection | None = None
    scenario_sha256: str = ''       # of the base scenario's mapping: a resume must find the same

    @property
    def command(self) -> str:
        """The command that runs this run alone."""
        sets = ''.join(f" --set '{override(key, value)}'" for key, value in self.point)
        return f'uam run {self.scenario} --seed {self.seed}{sets}'

    def build(self, *overrides: str) -> Scenario:
        return scenario_from_mapping(apply_overrides(self.data, overrides))


@dataclasses.dataclass(frozen=True)
class CampaignSpec:
    name: str
    scenarios: tuple[str, ...]
    realizations: int
    seed: int = 0
    description: str = ''
    grid: tuple[tuple[str, tuple[Any, ...]], ...] = ()
    points: tuple[tuple[tuple[str, Any], ...], ...] = ((),)
    compare: tuple[tuple[str, str], ...] = ()
    trace_every: float = 0.01
    bisect: Bisection | None = None

    def __post_init__(self) -> None:
        self._check_what()
        self._check_runs()

    def _check_what(self) -> None:
        """Its name, scenarios, seed, realizations and description."""
        if not isinstance(self.name, str) or not NAME.fullmatch(self.name) or self.name.strip('.') == '':
            raise ParameterError(f'name: {quoted(self.name)} must be letters, digits, _ - . '
                                 '(it names the results folder)')
        if not self.scenarios:
            raise ParameterError('scenarios: name at least one scenario')
        twice = [name for name in dict.fromkeys(self.scenarios) if self.scenarios.count(name) > 1]
        if twice:   # refused, not merged: each name is a run id's first part, and a count the user reads
            raise ParameterError(f'scenarios: {quoted(twice[0])} is listed {self.scenarios.count(twice[0])} times; '
                                 'list each scenario once (realizations repeat a scenario)')
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise ParameterError(f'seed: expected an integer >= 0, got {quoted(self.seed)}')
        if (isinstance(self.realizations, bool) or not isinstance(self.realizations, int)
                or not 1 <= self.realizations <= MAX_REALIZATIONS):
            raise ParameterError(f'realizations: expected an integer in [1, {MAX_REALIZATIONS}], '
                                 f'got {quoted(self.realizations)}')
        if not isinstance(self.description, str):
            raise ParameterError(f'description: expected text, got {quoted(self.description)}')

    def _check_runs(self) -> None:
        """Its trace period, grid, comparisons and number of runs."""
        check_number('trace_every', self.trace_every, 1e-4, 10.0)
        for key, values in self.grid:
            if not values:
                raise ParameterError(f'grid.{shortened(key)}: an empty list gives no runs; list at least one value')
        for a, b in self.compare:
            for name in (a, b):
                if name not in self.scenarios:
                    raise ParameterError(f'compare: {quoted(name)} is not one of the scenarios '
                                         f'({shortened(", ".join(self.scenarios))})')
        if self.size > MAX_RUNS:
            raise ParameterError(f'the spec has {self.size} runs ({len(self.scenarios)} scenarios x '
                                 f'{self.size // (len(self.scenarios) * self.realizations)} points x '
                                 f'{self.realizations} realizations), more than the {MAX_RUNS} a campaign may have')

    @property
    def size(self) -> int:
        """The number of runs, from the counts alone: the cross product is never built to count it
        (7 keys of 10 values are 10 million points, 12 keys a million million)."""
        return len(self.scenarios) * len(self.points) * math.prod(len(v) for _, v in self.grid) * self.realizations

    @property
    def grid_points(self) -> list[tuple[tuple[str, Any], ...]]:
        """Every point: each listed point with each point of the grid's cross product (built only
        for a spec whose size is allowed)."""
        keys = [key for key, _ in self.grid]
        product = [tuple(zip(keys, values, strict=True)) for values in itertools.product(*(v for _, v in self.grid))]
        return [point + grid for point in self.points for grid in product]

    @property
    def keys(self) -> list[str]:
        """The scenario keys the campaign varies, in spec order (each point's keys, then the grid's)."""
        grid = [key for key, _ in self.grid]
        return list(dict.fromkeys(key for point in self.points for key in [k for k, _ in point] + grid))

    def to_mapping(self) -> dict[str, Any]:
        return {'name': self.name, 'description': self.description, 'scenarios': list(self.scenarios),
                'seed': self.seed, 'realizations': self.realizations,
                'grid': {key: list(values) for key, values in self.grid},
                'points': [dict(point) for point in self.points if point] or [],
                'compare': [list(pair) for pair in self.compare], 'trace_every': self.trace_every,
                **({'bisect': dataclasses.asdict(self.bisect)} if self.bisect else {})}


def spec_from_mapping(data: Any) -> CampaignSpec:
    """A spec from its YAML mapping; every error names the key and what is allowed."""
    if not isinstance(data, Mapping):
        raise ParameterError('a campaign spec holds a mapping')
    unknown = sorted(set(data) - set(KEYS), key=str)
    if unknown:
        raise ParameterError(f'{shortened(str(unknown[0]))}: not a campaign key; allowed: {", ".join(KEYS)}')
    for key in ('name', 'scenarios', 'realizations'):
        if key not in data:
            raise ParameterError(f'{key}: required')
    scenarios, grid = _scenarios(data), _grid(data)
    points, compare = _points(data, grid), _compare(data)
    optional: dict[str, Any] = {key: data[key] for key in ('seed', 'description', 'trace_every') if key in data}
    if data.get('bisect') is not None:
        optional['bisect'] = from_mapping(Bisection, data['bisect'], 'bisect')
    return CampaignSpec(name=data['name'], scenarios=tuple(scenarios), realizations=data['realizations'],
                        grid=tuple((str(key), tuple(values)) for key, values in grid.items()),
                        points=tuple(tuple((str(k), v) for k, v in point.items()) for point in points),
                        compare=tuple((str(a), str(b)) for a, b in compare), **optional)


def _scenarios(data: Mapping[str, Any]) -> list[str]:
    """`scenarios`: a name or a list of names."""
    scenarios = data['scenarios']
    if isinstance(scenarios, str):
        scenarios = [scenarios]
    if not isinstance(scenarios, list) or not all(isinstance(s, str) for s in scenarios):
        raise ParameterError('scenarios: expected a list of scenario names')
    return scenarios


def _grid(data: Mapping[str, Any]) -> Mapping[str, list[Any]]:
    """`grid`: a mapping of scenario key to a list of values ({} without one)."""
    grid = data.get('grid') or {}
    if not isinstance(grid, Mapping):
        raise ParameterError('grid: expected a mapping of scenario key to a list of values')
    for key, values in grid.items():
        if not isinstance(values, list):
            raise ParameterError(f'grid.{shortened(str(key))}: expected a list of values, got {quoted(values)}')
    return grid


def _points(data: Mapping[str, Any], grid: Mapping[str, list[Any]]) -> list[Mapping[str, Any]]:
    """`points`: a list of mappings of scenario key to value, none of them a grid key ([{}] without one)."""
    points = data.get('points') or [{}]
    if not isinstance(points, list) or not all(isinstance(p, Mapping) for p in points):
        raise ParameterError('points: expected a list of mappings of scenario key to value')
    for i, point in enumerate(points):
        both = sorted(set(point) & set(grid))
        if both:
            raise ParameterError(f'points[{i}].{shortened(str(both[0]))}: also a grid key; a key varies in one place')
    return points


def _compare(data: Mapping[str, Any]) -> list[list[Any]]:
    """`compare`: a list of [scenario, scenario] pairs ([] without one)."""
    compare = data.get('compare') or []
    if not isinstance(compare, list) or not all(isinstance(p, list) and len(p) == 2 for p in compare):
        raise ParameterError('compare: expected a list of [scenario, scenario] pairs')
    return compare


def load_spec(path: str | Path) -> CampaignSpec:
    return spec_from_mapping(load_scenario_data(path))


def plan(spec: CampaignSpec, scenario_files: Mapping[str, Path]) -> list[PlannedRun]:
    """Every run of `spec`, in a fixed order. Each (scenario, point) is built once here, so a
    bad key or value fails before anything starts, naming the key."""
    runs = []
    for name in spec.scenarios:
        base = load_scenario_data(scenario_files[name])
        digest = mapping_sha256(base)
        for index, point in enumerate(spec.grid_points):
            try:
                data = apply_overrides(base, [override(key, value) for key, value in point])
                scenario_from_mapping(data)
                if spec.bisect:
                    for end in (spec.bisect.low, spec.bisect.high):
                        scenario_from_mapping(apply_overrides(data, [override(spec.bisect.key, end)]))
            except ParameterError as error:
                where = ', '.join(override(key, value) for key, value in point) or 'the base scenario'
                raise ParameterError(f'{name} at {where}: {error}') from None
            for r in range(spec.realizations):
                seed = realization_seed(spec.seed, r)
                runs.append(PlannedRun(f'{name}/{index}/{r}', name, point, r, seed, {**data, 'seed': seed},
                                       spec.trace_every, spec.bisect, digest))
    return runs


def mapping_sha256(data: Mapping[str, Any]) -> str:
    """A digest of a scenario's content as read (comments and layout do not count, values do)."""
    return hashlib.sha256(json.dumps(data, sort_keys=True, default=str).encode()).hexdigest()
