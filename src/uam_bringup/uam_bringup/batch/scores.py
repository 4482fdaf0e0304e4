"""A run's streamed figures (uam_bringup.batch.layout) as the Score that uam_bringup.analysis.score
computes from a whole record, and the runner's Verdict.

Equal to score_recording of the per-node runner's record to rounding (tests/unit/test_batch.py,
1e-12): max, min, counts and fractions are exact; the mean and rmse are sums taken step by step
rather than numpy's pairwise sums, and the standard deviation is Welford's (about 1e-18 m apart at
these errors). The median needs every sample: it is NaN unless the run kept its trace
(`run_batch(..., traces=True)`), from which it is then numpy's. Singular stretches beyond
layout.MAX_EVENTS are counted, not listed.
"""

from __future__ import annotations

import math

import numpy as np

from uam_bringup.analysis.metrics import SETTLING_BAND, THRESHOLD, ErrorStats, ImpulseResponse
from uam_bringup.analysis.score import PLANAR_UNITS, Score, run_status
from uam_bringup.batch import layout as slot
from uam_bringup.configuration.scenario import Scenario
from uam_bringup.running.runner import Verdict, verdict_of
from uam_sim.models.base import Dimensions
from uam_sim.models.servo import LIMIT_BITS
from uam_sim.termination import RunEnd


def error_stats(phase: np.ndarray, samples: np.ndarray | None) -> ErrorStats:
    """A phase's ErrorStats from its slots; the median from `samples` (its errors) when kept."""
    count = phase[slot.P_N]
    if count == 0:
        return ErrorStats.of(np.zeros(0))
    nan = math.isnan(phase[slot.P_SUM])
    median = float(np.median(samples)) if samples is not None else math.nan
    return ErrorStats(math.nan if nan else float(phase[slot.P_MAX]), math.sqrt(phase[slot.P_SUMSQ] / count),
                      float(phase[slot.P_SUM] / count), median, math.sqrt(phase[slot.P_M2] / count),
                      math.nan if nan else float(phase[slot.P_MIN]), float(phase[slot.P_UNDER] / count))


def _peak_rms(effort: np.ndarray) -> dict[str, float]:
    count = effort[slot.E_COUNT]
    if count == 0:
        return {'peak': math.nan, 'rms': math.nan}
    peak = math.nan if math.isnan(effort[slot.E_SUMSQ]) else float(effort[slot.E_PEAK])
    return {'peak': peak, 'rms': math.sqrt(effort[slot.E_SUMSQ] / count)}


def _limits(table: np.ndarray, dt: float) -> dict[str, dict[str, float | None]]:
    counts: dict[str, dict[str, float | None]] = {}
    for i, (kind, bit) in enumerate(LIMIT_BITS.items()):
        assert bit == 1 << i, 'the kernel reads limit kind i as bit 1 << i'
        steps = int(table[i, slot.L_STEPS])
        counts[kind] = {'steps': steps, 'time': float(steps * dt),
                        'first': float(table[i, slot.L_FIRST] * dt) if steps else None}
    return counts


def events_of(counts: np.ndarray, events: np.ndarray, dt: float) -> list[dict[str, object]]:
    """The singular stretches (score.singular_events), the first layout.MAX_EVENTS of them."""
    kept = min(int(counts[slot.C_EVENTS]), len(events))
    return [{'time': float(events[i, 0] * dt), 'event': 'singular', 'steps': int(events[i, 1])} for i in range(kept)]


def verdict(scenario: Scenario, counts: np.ndarray, end: RunEnd) -> Verdict:
    """The runner's Verdict (runner.verdict_of) from the streamed counts."""
    first = int(counts[slot.C_FIRST_SINGULAR])
    return verdict_of(scenario, first * scenario.dt if first >= 0 else None, int(counts[slot.C_SINGULAR_STEPS]), end)


def score(scenario: Scenario, dimensions: Dimensions, end: RunEnd, phases: np.ndarray, responses: np.ndarray,
          base: np.ndarray, effort: np.ndarray, counts: np.ndarray, limits: np.ndarray, events: np.ndarray,
          finite: bool, errors: np.ndarray | None = None) -> Score:
    """The Score of one run (score.score_recording's fields) from its streamed rows; `errors` its e per
    step (a trace) for the medians, or None; `finite` whether its base pose stayed finite."""
    dt, t_path = scenario.dt, scenario.trajectory.t_path
    last = int(counts[slot.C_END_STEP])
    t = np.arange(last + 1) * dt if errors is not None else None

    def samples(mask_of: object) -> np.ndarray | None:
        return None if errors is None or t is None else errors[mask_of(t)]  # type: ignore[operator]

    phases_out = {'whole': error_stats(phases[slot.WHOLE], samples(lambda t: t == t)),
                  'path': error_stats(phases[slot.PATH], samples(lambda t: t < t_path)),
                  'hold': error_stats(phases[slot.HOLD], samples(lambda t: t >= t_path))}
    impulses = []
    for i, impulse in enumerate(scenario.impulses):
        start = impulse.start
        if last * dt >= start:
            response = responses[i]
            outside = int(response[slot.R_LAST_OUTSIDE])
            settling = 0.0 if outside < 0 else None if outside == last else float((outside + 1) * dt - start)
            impulses.append(ImpulseResponse(start, float(response[slot.R_PEAK]),
                                            float(int(response[slot.R_PEAK_STEP]) * dt - start), settling))
            phases_out[f'impulse_{i}'] = error_stats(phases[slot.FIRST_IMPULSE + i],
                                                     samples(lambda t, s=start: t >= s))
    names = dimensions.pose_tangent
    base_out = {f'max_abs_{names[0]}': float(base[slot.B_MAX_X]), f'max_abs_{names[1]}': float(base[slot.B_MAX_Z]),
                f'max_abs_{names[2]}': float(base[slot.B_MAX_PITCH]),
                f'{names[0]}_drift': float(base[slot.B_LAST_X] - base[slot.B_FIRST_X]),
                'max_cog_offset': float(base[slot.B_COG])}
    actuation = dimensions.actuation
    effort_out = {actuation[0]: _peak_rms(effort[slot.E_U1]), actuation[1]: _peak_rms(effort[slot.E_U2]),
                  'joint_rate': _peak_rms(effort[slot.E_RATE]),
                  'joint_acceleration': _peak_rms(effort[slot.E_ACCELERATION]),
                  'joint_torque': _peak_rms(effort[slot.E_TORQUE])}
    events_out = events_of(counts, events, dt)
    status, verdict_text = run_status(end, events_out if counts[slot.C_EVENTS] else [], finite)
    units = {name: 'rad' if name in dimensions.angular else 'm' for name in names}
    return Score(scenario.name, scenario.name, scenario.clik.algorithm, scenario.seed, status, verdict_text,
                 float(last * dt), t_path, THRESHOLD, SETTLING_BAND, phases_out, impulses, base_out, effort_out,
                 events_out, {'servo': _limits(limits[slot.SERVO], dt), 'clik': _limits(limits[slot.CLIK], dt)},
                 units if units != PLANAR_UNITS else dict(PLANAR_UNITS))
