"""Benchmark of the in-process runner: wall time of each paper experiment, start-up apart.

Run: tools/in-env python bench/experiments.py [--repeats N]
Start-up is loading the scenario and solving the initial condition (the compiled kernels
load from numba's on-disk cache; the first run on a machine compiles them, reported on the
first line). Prints the median of N runs per scenario and the cost per simulated step;
nothing is asserted.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from uam_bringup.analysis.report import PAPER_SCENARIOS
from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.running.runner import run_scenario
from uam_sim.models.registry import initial_condition

SCENARIOS = Path(__file__).resolve().parents[1] / 'config' / 'scenarios'


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--repeats', type=int, default=3)
    args = parser.parse_args()
    start = time.perf_counter()
    run_scenario(load_scenario(SCENARIOS / 'fig12_acc.yaml', ['trajectory.t_path=0.01', 'trajectory.t_post=0']))
    print(f'first run in this process (kernels loaded or compiled): {time.perf_counter() - start:.2f} s')
    print(f'{"scenario":20s} {"steps":>6s} {"start-up [s]":>12s} {"stepping [s]":>12s} {"us/step":>8s} '
          f'{"total [s]":>9s}')
    for name in PAPER_SCENARIOS:
        startups, steppings = [], []
        for _ in range(args.repeats):
            start = time.perf_counter()
            scenario = load_scenario(SCENARIOS / f'{name}.yaml')
            initial = initial_condition(scenario.plant, scenario.initial)
            middle = time.perf_counter()
            run_scenario(scenario, initial)
            startups.append(middle - start)
            steppings.append(time.perf_counter() - middle)
        startup, stepping = statistics.median(startups), statistics.median(steppings)
        print(f'{name:20s} {scenario.steps:6d} {startup:12.3f} {stepping:12.3f} '
              f'{stepping / scenario.steps * 1e6:8.1f} {startup + stepping:9.3f}')


if __name__ == '__main__':
    main()
