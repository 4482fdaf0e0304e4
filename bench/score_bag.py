"""Benchmark of offline scoring: seconds to read and score one 8 s bag (8001 messages on each
of eight topics), median of several runs.

Run: tools/in-env python bench/score_bag.py [--bag DIR] [--runs 5]
Without --bag it writes one from an in-process run of fig12_acc first. Nothing is asserted.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

from uam_bringup.analysis.bag_reader import read_recording
from uam_bringup.analysis.score import score_recording
from uam_bringup.configuration.run_info import RunInfo
from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.export.bag import write_bag
from uam_bringup.running.runner import run_scenario

SCENARIO = Path(__file__).resolve().parents[1] / 'config' / 'scenarios' / 'fig12_acc.yaml'


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--bag')
    parser.add_argument('--runs', type=int, default=5)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        bag = Path(args.bag) if args.bag else None
        if bag is None:
            scenario = load_scenario(SCENARIO)
            record = run_scenario(scenario)
            bag = write_bag(Path(tmp) / 'fig12_acc', record.topics, RunInfo(scenario))
        reads, scores = [], []
        for _ in range(args.runs):
            start = time.perf_counter()
            recording = read_recording(bag)
            middle = time.perf_counter()
            score_recording(recording)
            reads.append(middle - start)
            scores.append(time.perf_counter() - middle)
        messages = sum(len(t['step']) for t in recording.topics.values())
        read, scored = statistics.median(reads), statistics.median(scores)
        print(f'{bag.name}: {messages} messages; read {read:.3f} s, score {scored:.3f} s, '
              f'total {read + scored:.3f} s (median of {args.runs})')


if __name__ == '__main__':
    main()
