"""Run a batch of realizations in the compiled engine: `run_batch(scenarios)` gives, per scenario,
its Verdict and Score as the per-node runner and score_recording give them (uam_bringup.batch.scores
says to what precision), its decimated error trace, and its per-step positions when asked.

The scenarios are prepared in Python (uam_bringup.batch.inputs), grouped by their shape (joints,
steps) and run CHUNK at a time through uam_bringup.batch.kernel.run_batch, in parallel over
realizations on numba's threads (`threads`, default numba's). Memory: O(1) per run in the kernel
(layout's slots), plus the run's O(steps) input signals while its chunk runs (about 100 bytes a
step) and, with `traces`, the trace rows (layout.trace_width floats a step).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from uam_bringup.analysis.score import Score
from uam_bringup.batch import kernel, layout as slot, scores
from uam_bringup.batch.inputs import Realization, prepare
from uam_bringup.configuration.scenario import Scenario
from uam_bringup.running.runner import Verdict
from uam_sim.models.registry import make_model
from uam_sim.termination import RunEnd, end_of_step

CHUNK = 64   # realizations per kernel call


class Trace(NamedTuple):
    """A run's per-step record (steps 0 .. its end): what the equality test compares with the runner's."""

    base_pose: np.ndarray     # (k, 3) [m, m, rad]
    q: np.ndarray             # (k, n) [rad]
    dq: np.ndarray            # (k, n) [rad/s]
    ee_position: np.ndarray   # (k, 2) [m]
    error: np.ndarray         # (k,) e [m]


@dataclasses.dataclass
class BatchRun:
    scenario: Scenario
    end: RunEnd
    verdict: Verdict
    score: Score
    trace_dt: float              # [s] period of error_trace
    error_trace: np.ndarray      # e [m] every trace_dt, from t = 0 (a campaign row's trace)
    trace: Trace | None          # with traces=True


def run_batch(scenarios: Sequence[Scenario], traces: bool = False, threads: int | None = None,
              trace_every: float = 0.01, chunk: int = CHUNK, medians: bool = False) -> list[BatchRun]:
    """Every scenario of `scenarios` run to its end in the compiled engine, in their order; `trace_every`
    [s] the period of the decimated error trace; `threads` numba's threads for the batch. `medians` keeps
    every step's error e (8 bytes a step, not the trace rows) for the phases' medians, which are NaN
    otherwise unless `traces`."""
    if threads is not None:
        kernel.set_threads(threads)
    results: list[BatchRun | None] = [None] * len(scenarios)
    groups: dict[tuple[int, int], list[int]] = {}
    for i, scenario in enumerate(scenarios):
        groups.setdefault((scenario.plant.arm.n, scenario.steps), []).append(i)
    for indices in groups.values():
        for first in range(0, len(indices), chunk):
            part = indices[first:first + chunk]
            runs = _run_chunk([prepare(scenarios[i]) for i in part], traces, trace_every, medians)
            for i, run in zip(part, runs, strict=True):
                results[i] = run
    return [run for run in results if run is not None]


def _shared(arrays: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """The distinct arrays of `arrays` stacked, and each one's index among them (the cached ones are one object)."""
    distinct: dict[int, int] = {}
    for array in arrays:
        distinct.setdefault(id(array), len(distinct))
    stacked = np.stack([array for array in {id(a): a for a in arrays}.values()])
    return stacked, np.array([distinct[id(array)] for array in arrays], dtype=np.int64)


class Stacked(NamedTuple):
    """A chunk's arrays as the kernel's batch entries take them (uam_bringup.batch.kernel: run_batch, ...)."""

    live: kernel.Live
    constants: kernel.Constants
    figures: kernel.Figures
    ee_index: np.ndarray
    reference_index: np.ndarray
    impulse_count: np.ndarray
    pose0: np.ndarray
    q0: np.ndarray
    hover: np.ndarray


def empty_live(count: int, n: int) -> kernel.Live:
    """A batch's Live for `count` realizations of n joints, zeros (kernel.start sets it)."""
    shapes = {'memory': (3, 3), 'solved': (3, n), 'solved_memory': (3, 3), 'counters': (kernel.COUNTERS,),
              'pose': (3,), 'twist': (3,), 'last_actuation': (2,), 'last_forces': (4,), 'integrals': (2,),
              'measured': (6,), 'ee': (2,), 'cog': (2,), 'actuation': (2,), 'error': (2,), 'e': (1,)}
    types = {'saturation': np.uint8, 'counters': np.int64}
    return kernel.Live(*(np.zeros((count, *shapes.get(name, (n,))), dtype=types.get(name, np.float64))
                         for name in kernel.Live._fields))


def stack(chunk: list[Realization], traces: bool, kept: np.ndarray) -> Stacked:
    """The kernel's arrays for `chunk` (realizations of one shape: joints, steps), the error kept every
    kept[i] steps into the figures' error_trace."""
    first = chunk[0].scenario
    n, steps, count = first.plant.arm.n, first.steps, len(chunk)
    impulses = max(len(r.impulse_starts) for r in chunk)
    no_limits = np.full((n, 5), np.inf)
    ee_forces, ee_index = _shared([r.ee_forces for r in chunk])
    references, reference_index = _shared([r.reference for r in chunk])
    starts = np.zeros((count, max(impulses, 1)))
    for i, r in enumerate(chunk):
        starts[i, :len(r.impulse_starts)] = r.impulse_starts
    plant_limits = np.stack([r.plant_limits if r.plant_limits is not None else no_limits for r in chunk])

    def rows(name: str, index: int | None = None) -> np.ndarray:
        values = [getattr(r, name) if index is None else getattr(r, name)[index] for r in chunk]
        return np.ascontiguousarray(np.stack(values))

    constants = kernel.Constants(
        rows('chains', 0), rows('chains', 1), rows('chains', 2), rows('chains', 3), rows('chains', 4),
        rows('chains', 5), rows('pid'), np.array([r.algorithm for r in chunk], dtype=np.int64), rows('gains'),
        rows('options'), np.stack([r.clik_limits if r.clik_limits is not None else no_limits for r in chunk]),
        np.array([r.clik_limits is not None for r in chunk]), plant_limits,
        np.array([r.plant_limits is not None for r in chunk]),
        np.array([r.plant_limits is not None and r.plant_limits[:, 4].min() < np.inf for r in chunk]),
        np.array([r.noise_on for r in chunk]), rows('sigma'), rows('draws'), rows('wind_velocity'), rows('areas'),
        ee_forces, references, np.array([r.scenario.steps for r in chunk], dtype=np.int64),
        np.array([r.scenario.dt for r in chunk]))
    figures = kernel.Figures(
        np.array([r.scenario.trajectory.t_path for r in chunk]), np.full(count, scores.THRESHOLD),
        np.full(count, scores.SETTLING_BAND), starts, kept, np.zeros((count, 3 + impulses, slot.PHASE_SLOTS)),
        np.zeros((count, max(impulses, 1), slot.RESPONSE_SLOTS)), np.zeros((count, slot.BASE_SLOTS)),
        np.zeros((count, slot.EFFORTS, slot.EFFORT_SLOTS)), np.zeros((count, slot.COUNT_SLOTS), dtype=np.int64),
        np.zeros((count, 2, 4, 2), dtype=np.int64), np.zeros((count, slot.MAX_EVENTS, 2), dtype=np.int64),
        np.zeros((count, 8 + 3 * n)), np.zeros((count, steps + 1 if traces else 1, slot.trace_width(n))),
        np.full((count, steps // int(kept.min()) + 1), np.nan), traces)
    return Stacked(empty_live(count, n), constants, figures, ee_index, reference_index,
                   np.array([len(r.impulse_starts) for r in chunk], dtype=np.int64),
                   np.stack([r.initial.base_pose for r in chunk]).astype(float),
                   np.stack([r.initial.q for r in chunk]).astype(float),
                   np.stack([r.initial.actuation for r in chunk]).astype(float))


def _run_chunk(chunk: list[Realization], traces: bool, trace_every: float, medians: bool = False) -> list[BatchRun]:
    n = chunk[0].scenario.plant.arm.n
    every = np.array([max(1, round(trace_every / r.scenario.dt)) for r in chunk], dtype=np.int64)
    kept = np.ones(len(chunk), dtype=np.int64) if medians else every    # the error_trace: every e, or decimated
    batch = stack(chunk, traces, kept)
    kernel.run_batch(*batch)
    figures = batch.figures
    phases, responses, base, effort, counts = figures.phases, figures.responses, figures.base, figures.effort, \
        figures.counts
    limits, events, final, trace, error_trace = figures.limits, figures.events, figures.final, figures.trace, \
        figures.error_trace
    out = []
    for i, r in enumerate(chunk):
        scenario = r.scenario
        end = _end(scenario, n, counts[i], final[i])
        last = int(counts[i, slot.C_END_STEP])
        run_trace = None
        if traces:
            rows = trace[i, :last + 1]
            run_trace = Trace(rows[:, :3].copy(), rows[:, 3:3 + n].copy(), rows[:, 3 + n:3 + 2 * n].copy(),
                              rows[:, 3 + 2 * n:5 + 2 * n].copy(), rows[:, 5 + 2 * n].copy())
        finite = bool(np.all(np.isfinite(final[i, :3])))
        errors = error_trace[i, :last + 1] if medians else run_trace.error if run_trace is not None else None
        score = scores.score(scenario, make_model(scenario.plant).dimensions, end, phases[i], responses[i], base[i],
                             effort[i], counts[i], limits[i], events[i], finite, errors)
        decimated = (error_trace[i, :last + 1:int(every[i])] if medians
                     else error_trace[i, :last // int(every[i]) + 1]).copy()
        out.append(BatchRun(scenario, end, scores.verdict(scenario, counts[i], end), score,
                            float(every[i] * scenario.dt), decimated, run_trace))
    return out


def _end(scenario: Scenario, n: int, counts: np.ndarray, final: np.ndarray) -> RunEnd:
    """The RunEnd of uam_sim.termination.end_of_step on the kernel's final state, which must be the kernel's."""
    step, code = int(counts[slot.C_END_STEP]), int(counts[slot.C_END_CODE])
    pose, twist, q, dq = final[:3], final[3:6], final[6:6 + n], final[6 + n:6 + 2 * n]
    actuation, ddq = final[6 + 2 * n:8 + 2 * n], final[8 + 2 * n:8 + 3 * n]
    end = end_of_step(pose[:2], (pose, twist, q, dq), (actuation, ddq), step, scenario.steps, scenario.dt)
    if end is None or end.status is not slot.END_STATUSES[code]:
        raise RuntimeError(f'{scenario.name}: the batched kernel ended at step {step} with '
                           f'{slot.END_STATUSES[code]}, uam_sim.termination says {end}')
    return end
