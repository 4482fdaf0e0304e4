"""One campaign run on a worker: the scenario in-process, scored, judged against its claim,
as one flat row of results (docs/campaigns.md lists the columns)."""

from __future__ import annotations

import functools
import os
import socket
import time
from collections.abc import Generator, Sequence
from typing import Any

import numpy as np

from uam_bringup.analysis.judgement import holds, judge, worst_error
from uam_bringup.analysis.metrics import ee_error
from uam_bringup.analysis.score import Score, score_recording
from uam_bringup.batch.engine import BatchRun, run_batch
from uam_bringup.batch.inputs import BATCHED_MODEL
from uam_bringup.campaign.spec import Bisection, PlannedRun, override
from uam_bringup.configuration.claim import Claim
from uam_bringup.configuration.scenario import Scenario
from uam_bringup.running.runner import RunRecord, run_scenario
from uam_sim.models.registry import initial_condition

Row = dict[str, Any]

# The start posture depends on the plant and the initial section only, never on the seed: a
# worker solves it once per scenario and point.
_initial_condition = functools.lru_cache(maxsize=64)(initial_condition)


def identity(run: PlannedRun) -> Row:
    """The columns that say which run a row is."""
    row: Row = {'run_id': run.run_id, 'scenario': run.scenario, 'realization': run.realization, 'seed': run.seed,
                'command': run.command}
    row.update({f'set.{key}': value for key, value in run.point})
    return row


def judged(claim: Claim, score: Score) -> Row:
    """The score's figures and the claim's verdict on it."""
    return {'status': score.status, 'verdict': score.verdict, 'claim': judge(claim, score)[0],
            'claim_holds': holds(claim, score), 'max_error': worst_error(score), **score.figures()}


def error_row(run: PlannedRun, reason: str) -> Row:
    """The row of a run that could not be run (its worker died, or it raised)."""
    return {**identity(run), 'status': 'error', 'verdict': f'error: {reason}', 'error': reason}


def _simulate(scenario: Scenario) -> tuple[RunRecord, Score]:
    record = run_scenario(scenario, _initial_condition(scenario.plant, scenario.initial))
    return record, score_recording(record.recording())


def _where() -> str:
    return f'{socket.gethostname()}:{os.getpid()}'


def run_one(run: PlannedRun) -> Row:
    """Run, score and judge `run` in this process (or search its threshold, with a bisection)."""
    if run.bisection:
        return search_one(run, run.bisection)
    start = time.perf_counter()
    record, score = _simulate(run.build())
    _, e = ee_error(record.topics)
    every = max(1, round(run.trace_every / record.scenario.dt))
    return {**identity(run), **judged(record.scenario.claim, score), 'error': '',
            'first_singular_time': record.verdict.first_singular_time, 'singular_steps': record.verdict.singular_steps,
            'wall_time': time.perf_counter() - start, 'worker': _where(),
            'trace_dt': every * record.scenario.dt, 'trace': np.asarray(e[::every], dtype=float).tolist()}


def batched_row(run: PlannedRun, result: BatchRun, wall_time: float) -> Row:
    """run_one's row of `run` from the batched engine's result (the same columns and figures: the score's to
    1e-12, uam_bringup.batch.scores); `wall_time` [s] its share of the batch's."""
    return {**identity(run), **judged(result.scenario.claim, result.score), 'error': '',
            'first_singular_time': result.verdict.first_singular_time, 'singular_steps': result.verdict.singular_steps,
            'wall_time': wall_time, 'worker': _where(), 'trace_dt': result.trace_dt,
            'trace': np.asarray(result.error_trace, dtype=float).tolist()}


def run_many(runs: Sequence[PlannedRun]) -> list[Row]:
    """Rows of `runs`, in their order: the realizations in the compiled batched engine (uam_bringup.batch), on one
    numba thread (a campaign's parallelism is its workers), and the bisections side by side there (search_many);
    every run or search the engine refused or failed on by run_one alone (an exception there is that run's
    error row)."""
    start = time.perf_counter()
    by_trace: dict[float, list[tuple[PlannedRun, Scenario]]] = {}
    done: list[tuple[PlannedRun, BatchRun]] = []
    try:
        for run in runs:
            scenario = None if run.bisection else run.build()
            if scenario is not None and scenario.plant.model == BATCHED_MODEL:
                by_trace.setdefault(run.trace_every, []).append((run, scenario))
        for trace_every, group in by_trace.items():
            outcome = run_batch([scenario for _, scenario in group], threads=1, trace_every=trace_every, medians=True)
            done.extend(zip([run for run, _ in group], outcome, strict=True))
    except Exception:   # each run again alone: its own row, or its own error
        done = []
    share = (time.perf_counter() - start) / max(1, len(done))
    results = {run.run_id: batched_row(run, result, share) for run, result in done}
    try:
        searched = search_many([run for run in runs if run.bisection and run.build().plant.model == BATCHED_MODEL])
        results.update({row['run_id']: row for row in searched})
    except Exception:   # each search again alone, as above
        pass
    rows = []
    for run in runs:
        row = results.get(run.run_id)
        if row is None:
            try:
                row = run_one(run)
            except Exception as error:   # the run's error row, as the engine records a raising task
                row = error_row(run, f'{type(error).__name__}: {error}')
        rows.append(row)
    return rows


Outcome = tuple[bool, float | None]   # an attempt's (completed, settling time after the first impulse [s] or None)
Search = Generator[float, bool, tuple[float | None, float | None]]


def bisection_search(bisection: Bisection) -> Search:
    """The search of `bisection` as a generator: it yields each value to try and is sent whether the run failed
    at it; it returns (threshold, survived): the smallest failing value found (None: even `high` is survived)
    and the largest survived (None: even `low` fails). Both ends first, then halving to the tolerance."""
    low, high = bisection.low, bisection.high
    if not (yield high):
        return None, high
    if (yield low):
        return low, None
    while high - low > bisection.tolerance:
        middle = 0.5 * (low + high)
        low, high = (low, middle) if (yield middle) else (middle, high)
    return high, low


def _outcome(completed: bool, score: Score) -> Outcome:
    return completed, score.impulses[0].settling_time if score.impulses else None


def _search_row(run: PlannedRun, bisection: Bisection, found: tuple[float | None, float | None],
                tested: list[list[Any]], wall_time: float) -> Row:
    """The row of a finished search: `threshold`, `survived` (bisection_search's), `tested` every attempt as
    [value, completed, settling time or None]."""
    threshold, survived = found
    verdict = (f'fails from {bisection.key} = {threshold:g}' if threshold is not None
               else f'survives {bisection.key} = {bisection.high:g}')
    return {**identity(run), 'status': 'completed', 'verdict': verdict, 'error': '', 'threshold': threshold,
            'survived': survived, 'tested': tested, 'wall_time': wall_time, 'worker': _where()}


def search_one(run: PlannedRun, bisection: Bisection) -> Row:
    """The smallest value of the bisection's key at which `run` fails, within its tolerance, run by run in the
    per-node runner (the row of _search_row)."""
    start = time.perf_counter()
    tested: list[list[Any]] = []
    search = bisection_search(bisection)
    value = next(search)
    while True:
        record, score = _simulate(run.build(override(bisection.key, value)))
        completed, settling = _outcome(record.verdict.completed, score)
        tested.append([value, completed, settling])
        try:
            value = search.send(not completed)
        except StopIteration as end:
            return _search_row(run, bisection, end.value, tested, time.perf_counter() - start)


def search_many(runs: Sequence[PlannedRun]) -> list[Row]:
    """search_one's rows of `runs` (each with a bisection), the searches side by side: each round, every search
    not finished yet tries its next value, all of them in one batch of the compiled engine; the same attempts
    and verdicts as search_one (the engine's figures are the runner's to 1e-12, uam_bringup.batch)."""
    start = time.perf_counter()
    bisections = {run.run_id: run.bisection for run in runs if run.bisection is not None}
    searches = {run_id: bisection_search(bisection) for run_id, bisection in bisections.items()}
    values = {run_id: next(search) for run_id, search in searches.items()}
    tested: dict[str, list[list[Any]]] = {run_id: [] for run_id in searches}
    found: dict[str, tuple[float | None, float | None]] = {}
    planned = {run.run_id: run for run in runs}
    while values:
        ids = list(values)
        batch = run_batch([planned[i].build(override(bisections[i].key, values[i])) for i in ids], threads=1)
        for run_id, result in zip(ids, batch, strict=True):
            completed, settling = _outcome(result.verdict.completed, result.score)
            tested[run_id].append([values[run_id], completed, settling])
            try:
                values[run_id] = searches[run_id].send(not completed)
            except StopIteration as end:
                found[run_id] = end.value
                del values[run_id]
    share = (time.perf_counter() - start) / max(1, len(found))
    return [_search_row(planned[run_id], bisection, found[run_id], tested[run_id], share)
            for run_id, bisection in bisections.items()]
