"""The paper's claim about an experiment, with the thresholds that judge it: a scenario
file's `claim` section (uam_bringup.analysis.judgement judges a scored run against it).

A claim holds when every criterion it sets holds for the run. Criteria:

    max_error            [m]  the error stays below it on the path and in the hold
    min_fraction_under        more than this share of the path is under the score's threshold
    min_error            [m]  the error exceeds it and is larger in the hold than on the
                              path (the open-loop runs that "fail to track")
    settles_within       [s]  after the first impulse the error is inside the settling band
                              within `settling_slack` times this; settling later is `partly`
    larger_than               (needs that experiment's run) the error is larger than its;
                              when only this fails the verdict is `partly`
    compare_with              (informative) that experiment's figures shown beside the evidence
"""

from __future__ import annotations

import dataclasses

from uam_sim.params import ParameterError, check_number, quoted


def _optional(key: str, value: float | None, low: float, high: float) -> None:
    if value is not None:
        check_number(key, value, low, high)


@dataclasses.dataclass(frozen=True)
class Claim:
    text: str = ''
    note: str = ''                            # why the result differs from the paper, where it does
    max_error: float | None = None
    min_fraction_under: float | None = None
    min_error: float | None = None
    settles_within: float | None = None
    settling_slack: float = 1.2
    larger_than: str | None = None
    compare_with: str | None = None

    def __post_init__(self) -> None:
        for key in ('text', 'note'):
            if not isinstance(getattr(self, key), str):
                raise ParameterError(f'claim.{key}: expected text, got {quoted(getattr(self, key))}')
        _optional('claim.max_error', self.max_error, 0.0, 10.0)
        _optional('claim.min_fraction_under', self.min_fraction_under, 0.0, 1.0)
        _optional('claim.min_error', self.min_error, 0.0, 10.0)
        _optional('claim.settles_within', self.settles_within, 0.0, 1e4)
        check_number('claim.settling_slack', self.settling_slack, 1.0, 100.0)
        for key in ('larger_than', 'compare_with'):
            if getattr(self, key) is not None and not isinstance(getattr(self, key), str):
                raise ParameterError(f'claim.{key}: expected a scenario name, got {quoted(getattr(self, key))}')
