"""Impulsive forces on the end-effector (paper Sec 5.1.2: triangular, 0.2 s, 12 N, -x).

An impulse has a start time, a duration, a peak force and a direction in the
x-z plane (an angle, CCW from +x toward +z: pi is -x). Profiles: 'triangular'
(rises linearly to the peak at mid-duration, falls back), 'rectangular', and
'half_sine'. Several impulses in one run add up.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np

from uam_sim.params import ParameterError, check_number, from_mapping, quoted

PROFILES = ('triangular', 'rectangular', 'half_sine')


@dataclasses.dataclass(frozen=True)
class Impulse:
    start: float = 7.0            # [s]
    duration: float = 0.2         # [s]
    peak: float = 12.0            # [N]
    direction: float = math.pi    # [rad]: pi pushes toward -x
    profile: str = 'triangular'

    def __post_init__(self) -> None:
        check_number('impulse.start', self.start, 0.0, None)
        check_number('impulse.duration', self.duration, 0.0, None, low_open=True)
        check_number('impulse.peak', self.peak, 0.0, 1e4)
        check_number('impulse.direction', self.direction, -2 * math.pi, 2 * math.pi)
        if self.profile not in PROFILES:
            raise ParameterError(f"impulse.profile: {quoted(self.profile)} is not one of {', '.join(PROFILES)}")

    def magnitude(self, t: float) -> float:
        """Force magnitude at time t [N]; zero outside [start, start + duration)."""
        phase = (t - self.start) / self.duration
        if not 0.0 <= phase < 1.0:
            return 0.0
        if self.profile == 'triangular':
            return self.peak * (1.0 - abs(2.0 * phase - 1.0))
        if self.profile == 'rectangular':
            return self.peak
        return self.peak * math.sin(math.pi * phase)

    def finished(self, t: float) -> bool:
        """Whether the impulse is over at time t, and at every later time: magnitude's own test."""
        return (t - self.start) / self.duration >= 1.0

    def force(self, t: float) -> np.ndarray:
        """Force vector at time t (2,) [N]."""
        m = self.magnitude(t)
        return np.array([m * math.cos(self.direction), m * math.sin(self.direction)])

    @property
    def integral(self) -> float:
        """Total impulse [N s] of the profile."""
        factor = {'triangular': 0.5, 'rectangular': 1.0, 'half_sine': 2.0 / math.pi}[self.profile]
        return factor * self.peak * self.duration


def check_duration(key: str, impulse: Impulse, dt: float) -> Impulse:
    """`impulse` if it lasts at least one step of dt. The force is sampled once per step and held over
    it, so a shorter impulse would act for the whole step (a rectangular one: dt / duration times its
    integral) or not at all (a triangular one sampled at its start): it is refused instead."""
    if impulse.duration < dt:
        raise ParameterError(f'{key}.duration: {impulse.duration:g} s is shorter than one step; '
                             f'allowed [{dt:g}, inf) (dt = {dt:g} s)')
    return impulse


def ee_force(impulses: Iterable[Impulse], t: float) -> np.ndarray:
    """Sum of the impulses' forces at time t (2,) [N]."""
    total = np.zeros(2)
    for impulse in impulses:
        total += impulse.force(t)
    return total


def impulses_from_list(items: Iterable[Mapping[str, Any] | Impulse] | None) -> tuple[Impulse, ...]:
    """Impulses from a YAML list of mappings (unknown keys are errors), or Impulses as they are."""
    if items is not None and (isinstance(items, (str, bytes, Mapping)) or not hasattr(items, '__iter__')):
        raise ParameterError(f'impulses: expected a list of impulses, got {quoted(items)}')
    return tuple(item if isinstance(item, Impulse) else from_mapping(Impulse, item, f'impulses[{i}]')
                 for i, item in enumerate(items or ()))
