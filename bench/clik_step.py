"""Benchmark of one CLIK step called from Python (`ClikController.step`, as the clik node and the
in-process runner call it), per algorithm, on the fig12_acc start; prints the best of N blocks.

Run: tools/in-env python bench/clik_step.py [--blocks 15] [--calls 1000]
Nothing is asserted (docs/performance.md keeps the figures).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from uam_bringup.configuration.scenario import load_scenario
from uam_clik.algorithms import make_clik
from uam_clik.params import ALGORITHMS
from uam_clik.trajectory import Trajectory
from uam_sim.models.registry import initial_condition
from uam_sim.params import ModelErrorParams
from uam_sim.sensors.noise import BaseState

SCENARIO = Path(__file__).resolve().parents[1] / 'config' / 'scenarios' / 'fig12_acc.yaml'


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--blocks', type=int, default=15)
    parser.add_argument('--calls', type=int, default=1000)
    args = parser.parse_args()
    for algorithm in ALGORITHMS:
        scenario = load_scenario(SCENARIO, [f'clik.algorithm={algorithm}'])
        initial = initial_condition(scenario.plant, scenario.initial)
        clik = make_clik(scenario.clik, scenario.plant, ModelErrorParams(mode='none'), None, initial.q, scenario.dt)
        reference = Trajectory(scenario.trajectory, scenario.initial.ee_start, ('x', 'z'))(0.0)
        measured = BaseState(np.array(initial.base_pose, float), np.zeros(len(initial.base_pose)))
        for _ in range(args.calls):   # compiled or loaded, and warm
            clik.step(measured, initial.actuation, reference)
        best = float('inf')
        for _ in range(args.blocks):
            start = time.perf_counter()
            for _ in range(args.calls):
                clik.step(measured, initial.actuation, reference)
            best = min(best, (time.perf_counter() - start) / args.calls)
        print(f'{algorithm:14s} {best * 1e6:7.1f} us per step (best of {args.blocks} x {args.calls})')


if __name__ == '__main__':
    main()
