"""A scenario file's realizations as `uam campaign` seeds them: realization i of the campaign seeded c
runs the scenario with the seed uam_bringup.campaign.spec.realization_seed(c, i) (the same wind, noise
and model error), with the episode's overrides (`uam run --set` syntax) applied."""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import numpy as np

from uam_bringup.campaign.spec import realization_seed
from uam_bringup.configuration.paths import scenario_path
from uam_bringup.configuration.scenario import Scenario, apply_overrides, load_scenario_data, scenario_from_mapping

RESET_OPTIONS = ('realization', 'overrides')   # what reset(options=...) takes


@dataclasses.dataclass(frozen=True)
class Realizations:
    """The scenario's mapping, every episode's overrides applied."""

    data: Mapping[str, Any]

    @classmethod
    def of(cls, scenario: str, overrides: Sequence[str] = ()) -> Realizations:
        """`scenario`: a name of config/scenarios or a file's path."""
        return cls(apply_overrides(load_scenario_data(scenario_path(scenario)), overrides))

    @property
    def base(self) -> Scenario:
        """The scenario as its file (and the overrides) say, its own seed."""
        return scenario_from_mapping(self.data)

    def scenario(self, campaign_seed: int, realization: int, overrides: Iterable[str] = ()) -> Scenario:
        """Realization `realization` of the campaign seeded `campaign_seed`, with `overrides` for it."""
        data = apply_overrides(self.data, overrides)
        data['seed'] = realization_seed(campaign_seed, realization)
        return scenario_from_mapping(data)


def checked_options(options: Mapping[str, Any] | None) -> dict[str, Any]:
    """reset's options, a ValueError naming an unknown one."""
    options = dict(options or {})
    unknown = set(options) - set(RESET_OPTIONS)
    if unknown:
        raise ValueError(f'options: unknown {", ".join(sorted(unknown))}; allowed {", ".join(RESET_OPTIONS)}')
    return options


def checked_realization(value: Any, key: str = 'options.realization') -> int:
    """A realization's index, an integer >= 0 (a ValueError naming `key` otherwise)."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 0:
        raise ValueError(f'{key}: expected an integer >= 0, got {value!r}')
    return int(value)
