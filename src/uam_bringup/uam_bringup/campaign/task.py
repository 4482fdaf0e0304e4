"""One campaign run on a worker: the scenario in-process, scored, judged against its claim,
as one flat row of results (docs/campaigns.md lists the columns)."""

from __future__ import annotations

import functools
import os
import socket
import time
from typing import Any

import numpy as np

from uam_bringup.campaign.spec import PlannedRun
from uam_bringup.claims import holds, judge
from uam_bringup.runner import run_scenario
from uam_bringup.scoring.metrics import ee_error
from uam_bringup.scoring.score import Score, score_recording
from uam_sim.model.initial_condition import initial_condition

Row = dict[str, Any]

# The start posture depends on the plant and the initial section only, never on the seed: a
# worker solves it once per scenario and point (the 3-DOF search takes ~0.4 s).
_initial_condition = functools.lru_cache(maxsize=64)(initial_condition)


def identity(run: PlannedRun) -> Row:
    """The columns that say which run a row is."""
    row: Row = {'run_id': run.run_id, 'scenario': run.scenario, 'realization': run.realization, 'seed': run.seed,
                'command': run.command}
    row.update({f'set.{key}': value for key, value in run.point})
    return row


def judged(run: PlannedRun, score: Score) -> Row:
    """The score's figures and the claim's verdict on it."""
    claim = run.build().claim
    worst = max(score.phases['path'].max, score.phases['hold'].max) if 'path' in score.phases else \
        score.phases['whole'].max
    return {'status': score.status, 'verdict': score.verdict, 'claim': judge(claim, score)[0],
            'claim_holds': holds(claim, score), 'max_error': worst, **score.figures()}


def error_row(run: PlannedRun, reason: str) -> Row:
    """The row of a run that could not be run (its worker died, or it raised)."""
    return {**identity(run), 'status': 'error', 'verdict': f'error: {reason}', 'error': reason}


def run_one(run: PlannedRun) -> Row:
    """Run, score and judge `run` in this process."""
    start = time.perf_counter()
    scenario = run.build()
    record = run_scenario(scenario, _initial_condition(scenario.plant, scenario.initial))
    score = score_recording(record.recording())
    _, e = ee_error(record.topics)
    every = max(1, round(run.trace_every / record.scenario.dt))
    return {**identity(run), **judged(run, score), 'error': '',
            'first_singular_time': record.verdict.first_singular_time, 'singular_steps': record.verdict.singular_steps,
            'wall_time': time.perf_counter() - start, 'worker': f'{socket.gethostname()}:{os.getpid()}',
            'trace_dt': every * record.scenario.dt, 'trace': np.asarray(e[::every], dtype=float).tolist()}
