"""Benchmark of the node graph: real-time factor (simulated s / wall s while stepping) of a
scenario run through the graph with recording, and its start-up (launch to the graph
connected), median of several runs.

Run: tools/in-env python bench/graph_rtf.py [--scenario fig12_acc] [--runs 3] [--standard]
[--process-per-node] (--standard: with the standard_topics node publishing and the recorder
recording its topics; --process-per-node: every node in its own process, not the lock-step
loop's four in one)
Prints each run's figure and the median; nothing is asserted.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
from pathlib import Path

from uam_bringup.configuration.paths import logs_of, repository_root, scenario_path
from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.running.launcher import run_graph


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--scenario', default='fig12_acc')
    parser.add_argument('--runs', type=int, default=3)
    parser.add_argument('--standard', action='store_true', help='run the graph with the standard_topics node')
    parser.add_argument('--process-per-node', action='store_true', help='every node in a process of its own')
    args = parser.parse_args()
    scenario = load_scenario(scenario_path(args.scenario))
    factors, startups = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(args.runs):
            bag = Path(tmp) / f'run{i}'
            result = run_graph(scenario, bag, logs_of(bag), repository_root(),
                               progress=lambda line: None, standard=args.standard,
                               process_per_node=args.process_per_node)
            if not result.completed:
                raise SystemExit(f'run {i} failed: {result.reason}')
            factors.append(result.real_time_factor)
            startups.append(result.startup_time)
            print(f'run {i}: {scenario.duration:g} s simulated in {result.stepping_time:.2f} s stepping '
                  f'(real-time factor {result.real_time_factor:.3f}, {result.stepping_time / scenario.steps * 1e3:.2f} '
                  f'ms per step; start-up {result.startup_time:.2f} s; {result.wall_time:.1f} s in all)', flush=True)
    print(f'{args.scenario}: median real-time factor {statistics.median(factors):.3f}, median start-up '
          f'{statistics.median(startups):.2f} s over {args.runs} runs')


if __name__ == '__main__':
    main()
