"""Impulsive forces on the end-effector (paper Sec 5.1.2: triangular, 0.2 s, 12 N, -x).

An impulse has a start time, a duration, a peak force and a direction in space: the angle
`direction` in a vertical plane, CCW from the plane's horizontal toward +z, and the plane's
`heading` about z, CCW from +x (0: the x-z plane, where direction pi is -x). The unit vector

    d = (cos(direction) cos(heading), cos(direction) sin(heading), sin(direction))

reaches every direction; a model sees the components of its world axes (uam_sim.disturbances.base),
so the planar model takes impulses in its plane only (heading 0). Profiles: 'triangular' (rises
linearly to the peak at mid-duration, falls back), 'rectangular', and 'half_sine'. Several impulses
in one run add up.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np

from uam_sim.disturbances.base import world_indices
from uam_sim.params import ParameterError, check_number, from_mapping, quoted

PROFILES = ('triangular', 'rectangular', 'half_sine')
PLANE = world_indices(('x', 'z'))    # the x-z plane's axes: the planar model's world


@dataclasses.dataclass(frozen=True)
class Impulse:
    start: float = 7.0            # [s]
    duration: float = 0.2         # [s]
    peak: float = 12.0            # [N]
    direction: float = math.pi    # [rad] in the heading's vertical plane: pi pushes toward -x at heading 0
    profile: str = 'triangular'
    heading: float = 0.0          # [rad] the vertical plane of `direction` about z (0: the x-z plane)

    def __post_init__(self) -> None:
        check_number('impulse.start', self.start, 0.0, None)
        check_number('impulse.duration', self.duration, 0.0, None, low_open=True)
        check_number('impulse.peak', self.peak, 0.0, 1e4)
        check_number('impulse.direction', self.direction, -2 * math.pi, 2 * math.pi)
        check_number('impulse.heading', self.heading, -2 * math.pi, 2 * math.pi)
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

    def force(self, t: float, axes: tuple[int, ...] = PLANE) -> np.ndarray:
        """Force vector at time t [N], its components along `axes` (uam_sim.disturbances.base.world_indices)."""
        m = self.magnitude(t)
        if axes == PLANE:     # the x-z plane's own arithmetic: the planar numbers as they were
            return np.array([m * math.cos(self.direction), m * math.sin(self.direction)])
        horizontal = m * math.cos(self.direction)
        space = (horizontal * math.cos(self.heading), horizontal * math.sin(self.heading), m * math.sin(self.direction))
        return np.array([space[i] for i in axes])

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


def in_world(key: str, impulse: Impulse, axes: tuple[int, ...]) -> Impulse:
    """`impulse` if its direction lies in the world `axes` (a world without y takes heading 0 only)."""
    if 1 not in axes and impulse.heading != 0.0:
        raise ParameterError(f'{key}.heading: {impulse.heading:g} rad leaves the model\'s x-z plane; allowed 0')
    return impulse


def ee_force(impulses: Iterable[Impulse], t: float, axes: tuple[int, ...] = PLANE) -> np.ndarray:
    """Sum of the impulses' forces at time t [N] along `axes` (uam_sim.disturbances.base.world_indices)."""
    total = np.zeros(len(axes))
    for impulse in impulses:
        total += impulse.force(t, axes)
    return total


def impulses_from_list(items: Iterable[Mapping[str, Any] | Impulse] | None) -> tuple[Impulse, ...]:
    """Impulses from a YAML list of mappings (unknown keys are errors), or Impulses as they are."""
    if items is not None and (isinstance(items, (str, bytes, Mapping)) or not hasattr(items, '__iter__')):
        raise ParameterError(f'impulses: expected a list of impulses, got {quoted(items)}')
    return tuple(item if isinstance(item, Impulse) else from_mapping(Impulse, item, f'impulses[{i}]')
                 for i, item in enumerate(items or ()))
