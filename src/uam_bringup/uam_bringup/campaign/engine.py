"""Running a campaign on Dask.distributed: a LocalCluster of one single-threaded worker
process per core, or the workers of an existing scheduler (`dask scheduler`,
`dask worker ADDRESS` on this or other machines).

Each task is a batch of runs in the compiled batched engine (`task.run_many`, uam_bringup.batch), or one
run (`task.run_one`) with `uam campaign --per-run`; a `PlannedRun` carries the whole scenario
mapping, so a worker reads no file. Tasks are submitted RUNS_PER_WORKER per worker at a time and
more as they finish. Rows go to the journal as runs finish. A run that
raises is retried once (`RETRIES`); a worker that dies under a run makes the scheduler run it
again on another worker, up to `ALLOWED_FAILURES` deaths, after which the run is recorded as
an error with the reason. Ctrl-C, or the loss of the scheduler (`ClusterLost`), stops the
campaign: the finished rows are kept and the same command resumes with the missing runs only.
"""

from __future__ import annotations

import itertools
import logging
import math
import os
import time
from collections.abc import Callable, Sequence
from typing import Any

import dask
from distributed import Client, Future, LocalCluster, as_completed

from uam_bringup.campaign.results import Journal
from uam_bringup.campaign.spec import PlannedRun
from uam_bringup.campaign.task import Row, error_row, run_many, run_one
from uam_bringup.running.progress_bar import ProgressBar
from uam_sim.params import ParameterError

RETRIES = 1              # re-runs of a run that raised
ALLOWED_FAILURES = 1     # worker deaths under one run before it is given up
CONNECT_TIMEOUT_S = 10.0
RUNS_PER_WORKER = 4      # runs in flight per worker: one running, the rest queued so none idles
# The scheduler's side of it. A worker's death is blamed on every task assigned to it, so each
# single-threaded worker is given exactly one task at a time (saturation 1.0, not Dask's 1.1):
# only the run that was running is blamed. A scheduler started by hand takes the same settings
# from the environment: DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES=1
# DASK_DISTRIBUTED__SCHEDULER__WORKER_SATURATION=1.0 (docs/campaigns.md).
SCHEDULER_CONFIG = {'distributed.scheduler.allowed-failures': ALLOWED_FAILURES,
                    'distributed.scheduler.worker-saturation': 1.0}


class ClusterLost(RuntimeError):
    """The scheduler went away (its futures were cancelled): the campaign stops, and the runs
    not finished stay missing, to be run by the next `uam campaign` on the folder."""


def default_workers() -> int:
    return len(os.sched_getaffinity(0))


def connect(workers: int | None, scheduler: str | None) -> Client:
    """A client of a new LocalCluster, or of the scheduler at `scheduler` (tcp://HOST:PORT)."""
    if scheduler and workers:
        raise ParameterError('--workers: a scheduler has the workers started for it; give --workers or --scheduler')
    if scheduler:
        try:
            return Client(scheduler, timeout=CONNECT_TIMEOUT_S)
        except (OSError, TimeoutError) as error:
            raise ParameterError(f'--scheduler: cannot reach {scheduler} within {CONNECT_TIMEOUT_S:g} s '
                                 f'({type(error).__name__})') from None
    count = workers or default_workers()
    if not 1 <= count <= 1024:
        raise ParameterError(f'--workers: expected 1 to 1024 worker processes, got {count}')
    with dask.config.set(SCHEDULER_CONFIG):
        cluster = LocalCluster(n_workers=count, threads_per_worker=1, processes=True, dashboard_address=None,
                               silence_logs=logging.ERROR)
    return Client(cluster)


def disconnect(client: Client) -> None:
    """Close the client, and the LocalCluster if `connect` started one."""
    client.close()
    if client.cluster is not None:
        client.cluster.close()


class Progress:
    """Runs done, failures and the time left (uam_bringup.running.progress_bar)."""

    def __init__(self, total: int, done: int) -> None:
        self.failures = 0
        self.bar = ProgressBar('campaign', total, 'run', done)

    def update(self, row: Row) -> None:
        self.failures += row['status'] == 'error'
        self.bar.update(1, errors=self.failures)

    def close(self) -> None:
        self.bar.close()


class Window:
    """How many runs may be in flight at once: a few per worker, so a million-run campaign costs
    the scheduler and this process a few futures, not a million, and the first row comes at
    once. The workers are counted again at most once a second (workers may join a scheduler
    during the campaign)."""

    def __init__(self, client: Client) -> None:
        self.client, self._size, self._counted = client, 0, -math.inf

    @property
    def size(self) -> int:
        if time.monotonic() - self._counted > 1.0:
            try:
                workers = len(self.client.nthreads())
            except (OSError, TimeoutError) as error:   # a refill after the scheduler died, before a future says so
                raise ClusterLost(f'cannot count the workers ({type(error).__name__}): the scheduler is gone') from None
            self._size = RUNS_PER_WORKER * max(1, workers)
            self._counted = time.monotonic()
        return self._size


def execute(runs: Sequence[PlannedRun], journal: Journal, client: Client,
            task: Callable[[PlannedRun], Row] = run_one, batch: int = 1,
            batch_task: Callable[[Sequence[PlannedRun]], list[Row]] = run_many) -> int:
    """Run every run of `runs` not in the journal yet, a bounded window of tasks submitted at a time and
    refilled as each finishes; returns how many ran now. A task is one run (`task`) or, with `batch` > 1, up to
    `batch` runs in the compiled batched engine (`batch_task`), fewer where the campaign would not fill the
    workers' windows otherwise; rows go to the journal run by run either way."""
    todo = [run for run in runs if run.run_id not in journal.done]
    progress = Progress(len(runs), len(runs) - len(todo))
    futures: dict[Future, list[PlannedRun]] = {}
    window, finished = Window(client), as_completed()
    # At most `batch` runs a task, and no more than keep every worker's window full: rows keep coming.
    size = max(1, min(batch, math.ceil(len(todo) / window.size)))
    groups = (todo[i:i + size] for i in range(0, len(todo), size))

    def refill() -> None:
        for group in itertools.islice(groups, max(0, window.size - len(futures))):
            future: Future
            if batch > 1:
                future = client.submit(batch_task, group, key=f'uam-batch-{group[0].run_id}+{len(group)}',
                                       pure=False, retries=RETRIES)
            else:
                future = client.submit(task, group[0], key=f'uam-run-{group[0].run_id}', pure=False, retries=RETRIES)
            futures[future] = group
            finished.add(future)
    try:
        refill()
        for future in finished:
            group = futures.pop(future)
            for row in _rows(future, group):
                journal.append(row)
                progress.update(row)
            refill()
    finally:
        progress.close()
        for future in futures:
            future.cancel()
    return len(todo)


def _rows(future: Future, group: list[PlannedRun]) -> list[Row]:
    """The rows of a task's runs: its result, or each run's error row when it raised (_row)."""
    if not isinstance(future.key, str) or not future.key.startswith('uam-batch-'):
        return [_row(future, group[0])]
    try:
        result: list[Row] = future.result()
        return result
    except Exception as error:
        if future.status == 'error':
            return [error_row(run, f'{type(error).__name__}: {error}') for run in group]
        raise ClusterLost(f'the results of {group[0].run_id} and {len(group) - 1} more are lost '
                          f'({type(error).__name__}): the scheduler is gone') from None


def _row(future: Future, run: PlannedRun) -> Row:
    try:
        result: Any = future.result()
        return result
    except Exception as error:
        if future.status == 'error':   # the run raised, or killed its workers: its row; the campaign goes on
            return error_row(run, f'{type(error).__name__}: {error}')
        # Cancelled, or finished but its result could not be fetched: the scheduler is gone.
        raise ClusterLost(f'the result of {run.run_id} is lost ({type(error).__name__}): the scheduler is gone') \
            from None
