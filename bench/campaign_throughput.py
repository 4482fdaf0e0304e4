"""Benchmark of campaigns: runs per minute against the number of Dask workers.

Run: tools/in-env python bench/campaign_throughput.py [--workers 1 2] [--realizations 20]
Each point is a fresh LocalCluster running the paper's fig12_acc (8 s simulated, all
disturbances) over the given realizations into a temporary results folder; the time counts
from the first submission to the last row, cluster start-up apart. Nothing is asserted.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from uam_bringup.campaign.engine import connect, execute
from uam_bringup.campaign.results import Journal
from uam_bringup.campaign.spec import plan, spec_from_mapping

SCENARIOS = Path(__file__).resolve().parents[1] / 'config' / 'scenarios'


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--workers', type=int, nargs='+', default=[1, 2])
    parser.add_argument('--realizations', type=int, default=20)
    args = parser.parse_args()
    spec = spec_from_mapping({'name': 'throughput', 'scenarios': ['fig12_acc'], 'seed': 1,
                              'realizations': args.realizations})
    runs = plan(spec, {'fig12_acc': SCENARIOS / 'fig12_acc.yaml'})
    print(f'{len(runs)} runs of fig12_acc (8 s simulated each)')
    print(f'{"workers":>8s} {"start-up [s]":>13s} {"wall [s]":>9s} {"runs/min":>9s} {"s per run":>10s}')
    for workers in args.workers:
        with tempfile.TemporaryDirectory() as folder:
            start = time.perf_counter()
            client = connect(workers, None)
            up = time.perf_counter() - start
            journal = Journal(Path(folder) / 'results', spec, runs)
            start = time.perf_counter()
            execute(runs, journal, client)
            wall = time.perf_counter() - start
            journal.close()
            client.close()
            client.cluster.close()
        print(f'{workers:8d} {up:13.2f} {wall:9.1f} {60 * len(runs) / wall:9.0f} {wall / len(runs):10.2f}')


if __name__ == '__main__':
    main()
