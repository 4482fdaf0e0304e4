"""Benchmark of the in-process runner: wall time of each paper experiment.

Run: tools/in-env python bench/experiments.py [--repeats N]
Prints the median of N runs per scenario and the cost per simulated step; nothing is asserted.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from uam_bringup.runner import run_scenario
from uam_bringup.scenario import load_scenario

SCENARIOS = Path(__file__).resolve().parents[1] / 'config' / 'scenarios'


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--repeats', type=int, default=3)
    args = parser.parse_args()
    print(f'{"scenario":20s} {"steps":>6s} {"wall [s]":>9s} {"us/step":>8s} {"sim/wall":>9s}')
    for path in sorted(SCENARIOS.glob('fig*.yaml')):
        scenario = load_scenario(path)
        times = []
        for _ in range(args.repeats):
            start = time.perf_counter()
            run_scenario(scenario)
            times.append(time.perf_counter() - start)
        wall = statistics.median(times)
        print(f'{scenario.name:20s} {scenario.steps:6d} {wall:9.2f} {wall / scenario.steps * 1e6:8.0f} '
              f'{scenario.duration / wall:9.2f}')


if __name__ == '__main__':
    main()
