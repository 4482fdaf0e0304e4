"""The score of a recorded run (docs/scoring.md): what `uam score` prints and saves.

Phases: `path` [0, T_path), `hold` [T_path, end], `whole`, and `impulse_i` [start_i, end]
for each impulse. The error is the true end-effector position of the state against
the reference (uam_sim.topics), matched by stamp.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from uam_bringup.analysis.metrics import (
    SETTLING_BAND,
    THRESHOLD,
    ErrorStats,
    ImpulseResponse,
    base_excursion,
    ee_error,
    impulse_response,
)
from uam_bringup.record import Recording
from uam_sim.models.base import PlantModel
from uam_sim.models.servo import LIMIT_BITS, saturation_steps
from uam_sim.termination import RunEnd
from uam_sim.topics import CLIK_STATUS, STATE, THRUST

SCHEMA_VERSION = 4
# Version 1 has no `limits`, 1 and 2 no `units` (a planar run's), 1 to 3 no peak tilt or rotor counts (a run in space).
READABLE_VERSIONS = (1, 2, 3, 4)
PLANAR_UNITS = {'x': 'm', 'z': 'm', 'pitch': 'rad'}


@dataclasses.dataclass(frozen=True)
class Score:
    bag: str
    scenario: str
    algorithm: str
    seed: int | None
    status: str                          # completed | failed | partial | corrupt
    verdict: str                         # why, in a sentence
    duration: float                      # [s] simulated time scored
    t_path: float | None
    threshold: float
    band: float
    phases: dict[str, ErrorStats]
    impulses: list[ImpulseResponse]
    base: dict[str, float]
    effort: dict[str, dict[str, float]]
    events: list[dict[str, Any]]
    # Per limit kind, how often the joint limits acted: `servo` in the plant, `clik` in the
    # controller's own commands (steps, time [s], first [s] or None); empty for a bag that predates them.
    # `rotors`: how often the allocation clipped a rotor, for a model with rotors (rotor_counts).
    limits: dict[str, dict[str, dict[str, float | None]]] = dataclasses.field(default_factory=dict)
    # The unit of each base coordinate of `base`, in the model's order.
    units: dict[str, str] = dataclasses.field(default_factory=lambda: dict(PLANAR_UNITS))

    def to_dict(self) -> dict[str, Any]:
        data = dataclasses.asdict(self)
        data['schema_version'] = SCHEMA_VERSION
        return data

    def figures(self) -> dict[str, float | None]:
        """Every number of the score, flat, SI units: `path.max`, `impulse_0.settling_time`,
        `base.max_abs_x`, `effort.u1.peak`, ... (one row of a campaign's results)."""
        flat: dict[str, float | None] = {}
        for phase, stats in self.phases.items():
            flat.update({f'{phase}.{name}': value for name, value in dataclasses.asdict(stats).items()})
        for i, impulse in enumerate(self.impulses):
            flat.update({f'impulse_{i}.{name}': value for name, value in dataclasses.asdict(impulse).items()})
        flat.update({f'base.{name}': value for name, value in self.base.items()})
        for quantity, values in self.effort.items():
            flat.update({f'effort.{quantity}.{name}': value for name, value in values.items()})
        for where, kinds in self.limits.items():
            for kind, counts in kinds.items():
                flat.update({f'{where}.{kind}.{name}': value for name, value in counts.items()})
        return flat

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Score:
        """A score saved by `uam score --json` (docs/scoring.md)."""
        version = data.get('schema_version')
        if version not in READABLE_VERSIONS:
            raise ValueError(f'schema_version {version!r}: this uam reads versions {READABLE_VERSIONS}')
        fields = {f.name for f in dataclasses.fields(cls)}
        values = {key: value for key, value in data.items() if key in fields}
        values['phases'] = {name: ErrorStats(**stats) for name, stats in data['phases'].items()}
        values['impulses'] = [ImpulseResponse(**impulse) for impulse in data['impulses']]
        return cls(**values)


def _peak_rms(values: np.ndarray) -> dict[str, float]:
    magnitude = np.abs(values.reshape(len(values), -1)) if len(values) else np.zeros((0, 1))
    if not magnitude.size:
        return {'peak': float('nan'), 'rms': float('nan')}
    return {'peak': float(magnitude.max()), 'rms': float(np.sqrt(np.mean(magnitude ** 2)))}


def limit_counts(t: np.ndarray, bits: np.ndarray, dt: float) -> dict[str, dict[str, float | None]]:
    """Per limit kind (uam_sim.models.servo bits, steps x joints): the steps it acted on any
    joint, their time [s] and the first [s]; {} where the bag has no such field."""
    bits = np.asarray(bits)
    if bits.ndim != 2 or bits.dtype.kind not in 'ui':
        return {}
    return {kind: active_counts(t, saturation_steps(bits, kind), dt) for kind in LIMIT_BITS}


def active_counts(t: np.ndarray, active: np.ndarray, dt: float) -> dict[str, float | None]:
    """The steps a limit acted on (`active`, per step at times `t` [s]), their time [s] and the first [s]."""
    first = float(t[np.argmax(active)]) if active.any() else None
    return {'steps': int(active.sum()), 'time': float(active.sum() * dt), 'first': first}


def rotor_counts(t: np.ndarray, actuation: np.ndarray, model: PlantModel,
                 dt: float) -> dict[str, dict[str, float | None]]:
    """For a model with rotors (an `allocate` of its actuation, SpatialModel's): the steps at which the
    allocation of the commanded actuation held a rotor at 0 or f_max (`saturation`), their time [s]
    and the first [s]; {} for a model without (the planar one commands its wrench unbounded)."""
    allocate = getattr(model, 'allocate', None)
    if allocate is None:
        return {}
    active = np.array([bool(allocate(command).saturated.any()) for command in actuation], dtype=bool)
    return {'saturation': active_counts(t, active, dt)}


def singular_events(t: np.ndarray, singular: np.ndarray) -> list[dict[str, Any]]:
    """Onsets and ends of the stretches the CLIK flagged singular."""
    events = []
    flags = np.asarray(singular, dtype=bool)
    changes = np.nonzero(np.diff(np.concatenate([[False], flags, [False]]).astype(int)))[0]
    for start, end in zip(changes[::2], changes[1::2], strict=True):
        events.append({'time': float(t[start]), 'event': 'singular', 'steps': int(end - start)})
    return events


def score_recording(recording: Recording, threshold: float = THRESHOLD, band: float = SETTLING_BAND) -> Score:
    topics, dt = recording.topics, recording.dt
    scenario = recording.run_info.scenario if recording.run_info else None
    t_path = scenario.trajectory.t_path if scenario else None
    steps, e = ee_error(topics)
    t = steps * dt
    phases = {'whole': ErrorStats.of(e, threshold)}
    if t_path is not None:
        phases['path'] = ErrorStats.of(e[t < t_path], threshold)
        phases['hold'] = ErrorStats.of(e[t >= t_path], threshold)
    impulses = []
    for i, impulse in enumerate(recording.impulses):
        if t[-1] >= impulse.start:
            impulses.append(impulse_response(t, e, impulse.start, band))
            phases[f'impulse_{i}'] = ErrorStats.of(e[t >= impulse.start], threshold)
    status_topic = topics[CLIK_STATUS.name]
    events = singular_events(status_topic['step'] * dt, status_topic['singular']) if len(status_topic['step']) else []
    state, actuation = topics[STATE.name], topics[THRUST.name]['actuation']
    model = recording.model
    dimensions = model.dimensions
    effort = {**{name: _peak_rms(actuation[:, i]) for i, name in enumerate(dimensions.actuation)},
              'joint_rate': _peak_rms(state['dq']), 'joint_acceleration': _peak_rms(state['ddq']),
              'joint_torque': _peak_rms(state['tau'])}
    units = {name: 'rad' if name in dimensions.angular else 'm' for name in dimensions.pose_tangent}
    limits = {where: counts for where, counts in (
        ('servo', limit_counts(state['step'] * dt, state['saturation'], dt)),
        ('clik', limit_counts(status_topic['step'] * dt, status_topic['saturation'], dt)),
        ('rotors', rotor_counts(topics[THRUST.name]['step'] * dt, actuation, model, dt))) if counts}
    end = recording.end
    if recording.corrupt:
        status, verdict = 'corrupt', f'corrupt: {recording.corrupt}' + (f'; {recording.partial}' if recording.partial
                                                                       else '')
    elif recording.partial:
        status, verdict = 'partial', f'partial: {recording.partial}'
    else:
        status, verdict = run_status(end, events, bool(np.all(np.isfinite(state['base_pose']))))
    return Score(str(recording.path), scenario.name if scenario else recording.path.name,
                 scenario.clik.algorithm if scenario else 'unknown', scenario.seed if scenario else None,
                 status, verdict, float(t[-1]), t_path, threshold, band, phases, impulses,
                 base_excursion(topics, model), effort, events, limits, units)


def run_status(end: RunEnd | None, events: list[dict[str, Any]], finite: bool) -> tuple[str, str]:
    """(status, verdict) of a whole record that ended with `end`, its singular stretches `events`
    (singular_events), its base pose finite throughout or not (`finite`)."""
    if end is not None and end.status.failed:
        return 'failed', f'failed: {end.line()}'
    if events:
        return 'failed', f'failed: arm singular from t = {events[0]["time"]:.3f} s'
    if not finite:
        return 'failed', 'failed: the state became non-finite'
    return 'completed', 'completed'
