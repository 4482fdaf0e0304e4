"""Benchmark of campaigns: the per-run path against the compiled batched engine (issue 28), side by side.

Run: tools/in-env python bench/campaign_throughput.py [--realizations 16] [--workers 1 2] [--threads 1 2]
     [--batch 4 16] [--no-dask] [--check]

On the same realizations of the paper's fig12_acc (8 s simulated, all disturbances), in one invocation:

- old, in one process: run_scenario and score_recording per realization (what a campaign worker
  does per run), serially;
- old and new on Dask: a fresh LocalCluster per worker count running the campaign engine into a temporary
  results folder, a task per run (`uam campaign --per-run`) and a batch per task (the default), the time
  from the first submission to the last row (cluster start-up apart);
- new: uam_bringup.batch.run_batch over the same scenarios, per numba thread count and batch size
  (realizations per kernel call), preparation (the Python before the loop) included; `profile`
  gives the kernel alone and the preparation alone.

Each prints runs/min and µs per realization-step (wall time over realizations x steps). `--check`
runs the full-length fig12_acc both ways and compares every recorded position bit for bit, the
verdict and the score's figures (1e-12). Nothing is asserted but --check; the machine's speed
varies, so compare only the figures of one invocation.
"""

from __future__ import annotations

import argparse
import math
import tempfile
import time
from pathlib import Path

import numpy as np

from uam_bringup.analysis.score import score_recording
from uam_bringup.batch import engine as batch_engine
from uam_bringup.batch.engine import run_batch
from uam_bringup.batch.inputs import prepare
from uam_bringup.campaign.command import BATCH
from uam_bringup.campaign.engine import connect, execute
from uam_bringup.campaign.results import Journal
from uam_bringup.campaign.spec import plan, spec_from_mapping
from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.running.runner import run_scenario

SCENARIOS = Path(__file__).resolve().parents[1] / 'config' / 'scenarios'


def line(what: str, runs: int, steps: int, wall: float) -> None:
    print(f'{what:52s} {wall:8.2f} {60 * runs / wall:9.0f} {1e6 * wall / (runs * steps):10.1f}')


def check() -> None:
    """fig12_acc at full length: the batched engine against run_scenario (positions bit for bit)."""
    scenario = load_scenario(SCENARIOS / 'fig12_acc.yaml')
    record, run = run_scenario(scenario), run_batch([scenario], traces=True)[0]
    assert run.trace is not None
    state = record.topics['uam/state']
    exact = {field: bool(np.array_equal(state[field], getattr(run.trace, field)))
             for field in ('base_pose', 'q', 'dq', 'ee_position')}
    expected, got = score_recording(record.recording()).figures(), run.score.figures()
    worst = max((abs(value - got[key]) / max(1.0, abs(value)) for key, value in expected.items()
                 if value is not None and got[key] is not None and not math.isnan(value)), default=0.0)
    same = run.verdict == record.verdict and run.score.verdict == score_recording(record.recording()).verdict
    print(f'check fig12_acc ({scenario.steps} steps): bit for bit {exact}, same verdict {same}, '
          f'largest figure difference {worst:.1e} (relative above 1)')
    assert all(exact.values()) and same and worst <= 1e-12


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--workers', type=int, nargs='+', default=[1, 2])
    parser.add_argument('--threads', type=int, nargs='+', default=[1, 2])
    parser.add_argument('--batch', type=int, nargs='+', default=[4, 16])
    parser.add_argument('--realizations', type=int, default=16)
    parser.add_argument('--no-dask', action='store_true', help='skip the Dask runs of the per-run path')
    parser.add_argument('--check', action='store_true', help='full-length fig12_acc, batched against the runner')
    args = parser.parse_args()
    if args.check:
        check()
    spec = spec_from_mapping({'name': 'throughput', 'scenarios': ['fig12_acc'], 'seed': 1,
                              'realizations': args.realizations})
    runs = plan(spec, {'fig12_acc': SCENARIOS / 'fig12_acc.yaml'})
    scenarios = [run.build() for run in runs]
    steps = scenarios[0].steps + 1
    count = len(scenarios)
    # numba's first calls (a cache load, or the compile) apart, of both paths
    run_batch(scenarios[:1])
    run_scenario(runs[0].build('trajectory.t_path=0.01', 'trajectory.t_post=0.0'))
    print(f'{count} realizations of fig12_acc ({steps - 1} steps each), one invocation, old and new side by side')
    print(f'{"path":52s} {"wall [s]":>8s} {"runs/min":>9s} {"µs/r-step":>10s}')
    start = time.perf_counter()
    for scenario in scenarios:
        score_recording(run_scenario(scenario).recording())
    line('old: run_scenario + score, one process', count, steps, time.perf_counter() - start)
    if not args.no_dask:
        for workers in args.workers:
            for batch, what in ((1, 'old: campaign engine, per run'), (BATCH, f'new: campaign engine, batch {BATCH}')):
                with tempfile.TemporaryDirectory() as folder:
                    client = connect(workers, None)
                    journal = Journal(Path(folder) / 'results', spec, runs)
                    start = time.perf_counter()
                    execute(runs, journal, client, batch=batch)
                    wall = time.perf_counter() - start
                    journal.close()
                    client.close()
                    client.cluster.close()
                line(f'{what}, {workers} Dask worker(s)', count, steps, wall)
    for threads in args.threads:
        for size in args.batch:
            start = time.perf_counter()
            run_batch(scenarios, threads=threads, chunk=size)
            line(f'new: run_batch, {threads} thread(s), batch {size}', count, steps, time.perf_counter() - start)
    # The profile: where the new path's time goes (one thread, one batch of all).
    start = time.perf_counter()
    prepared = [prepare(scenario) for scenario in scenarios]
    line('new, profile: the preparation alone (Python)', count, steps, time.perf_counter() - start)
    run_batch(scenarios[:1], threads=1)
    start = time.perf_counter()
    batch_engine._run_chunk(prepared, False, 0.01)
    line('new, profile: the kernel alone, 1 thread', count, steps, time.perf_counter() - start)


if __name__ == '__main__':
    main()
