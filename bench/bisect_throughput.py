"""Benchmark of the campaigns' bisections (issue 28): each search alone in the per-node runner (search_one)
against the searches side by side in the compiled batched engine (search_many), in one process, on the
searches of config/campaigns/impulse_envelope.yaml (its 8 s runs, model error sampled, eight directions).

Run: tools/in-env python bench/bisect_throughput.py [--realizations 2]
Prints searches per minute and runs per minute each way; nothing is asserted (the equality of the two is
tests/unit/test_campaign.py's). Compare only the figures of one invocation: the machine's speed varies.
"""

from __future__ import annotations

import argparse
import dataclasses
import time
from pathlib import Path

from uam_bringup.campaign.spec import load_spec, plan
from uam_bringup.campaign.task import search_many, search_one
from uam_bringup.configuration.paths import scenario_path

SPEC = Path(__file__).resolve().parents[1] / 'config' / 'campaigns' / 'impulse_envelope.yaml'


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--realizations', type=int, default=2, help='realizations per direction and algorithm')
    args = parser.parse_args()
    spec = dataclasses.replace(load_spec(SPEC), realizations=args.realizations)
    bisection = spec.bisect
    if bisection is None:
        raise SystemExit(f'{SPEC}: no bisect section')
    runs = plan(spec, {name: scenario_path(name) for name in spec.scenarios})
    search_many(runs[:1])   # compiled, or loaded from numba's cache, before the clock starts
    search_one(runs[0], bisection)
    timings = {}
    for name, searched in (('alone (search_one)', lambda: [search_one(run, bisection) for run in runs]),
                           ('side by side (search_many)', lambda: search_many(runs))):
        start = time.perf_counter()
        rows = searched()
        wall = time.perf_counter() - start
        attempts = sum(len(row['tested']) for row in rows)
        timings[name] = wall
        print(f'{name:<28} {len(rows)} searches, {attempts} runs in {wall:.1f} s: '
              f'{60 * len(rows) / wall:.1f} searches/min, {60 * attempts / wall:.0f} runs/min')
    alone, together = timings.values()
    print(f'speed-up {alone / together:.1f}x')


if __name__ == '__main__':
    main()
