"""The share of a campaign's runs whose figure exceeds a threshold, with its Wilson interval
(uam_bringup.campaign.stats.wilson), per scenario and grid point: a rare failure's probability.

Run: tools/in-env python tools/exceedance.py RESULTS_DIR FIGURE THRESHOLD
     e.g. tools/exceedance.py bags/campaigns/rare_failure path.max 0.005
"""

from __future__ import annotations

import sys
from collections import defaultdict
from pathlib import Path

from uam_bringup.campaign.results import load_rows
from uam_bringup.campaign.stats import wilson
from uam_sim.params import ParameterError

USAGE = 'usage: exceedance.py RESULTS_DIR FIGURE THRESHOLD'


def main(arguments: list[str]) -> int:
    if len(arguments) != 3:
        print(USAGE, file=sys.stderr)
        return 2
    folder, figure, text = Path(arguments[0]), arguments[1], arguments[2]
    try:
        threshold = float(text)
    except ValueError:
        print(f'exceedance.py: THRESHOLD: expected a number, got {text!r}', file=sys.stderr)
        return 2
    try:
        rows = load_rows(folder)
    except ParameterError as error:
        print(f'exceedance.py: {error}', file=sys.stderr)
        return 2
    groups: dict[str, list[float]] = defaultdict(list)
    for row in rows:
        value = row.get(figure)
        if value is not None and row.get('status') != 'error':
            point = ' '.join(f'{key[4:]}={value}' for key, value in sorted(row.items()) if key.startswith('set.'))
            groups[f"{row['scenario']} {point}".strip()].append(float(value))
    if not groups:
        print(f'exceedance.py: no run of {folder} has the figure {figure!r}', file=sys.stderr)
        return 2
    for group, values in sorted(groups.items()):
        over = sum(value > threshold for value in values)
        interval = wilson(over, len(values))
        print(f'{group}: {figure} > {threshold:g} in {over} of {len(values)} runs: {over / len(values):.4%} '
              f'(95 % Wilson [{interval.low:.4%}, {interval.high:.4%}])')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
