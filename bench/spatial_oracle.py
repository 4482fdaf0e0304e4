"""The spatial model against pinocchio over 10,000 random states (tests/unit/oracle/spatial.py): random
vehicles with 1 to 6 joints (revolute and prismatic, arbitrary axes, poses and inertias); prints the
worst absolute error of each quantity. tests/unit/test_spatial_oracle.py holds 300 states to 1e-10.

Run: tools/in-env python bench/spatial_oracle.py [seed]
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / 'tests' / 'unit'))
from oracle.spatial import worst  # noqa: E402

VEHICLES, STATES = 42, 40     # per joint count: 6 x 42 x 40 = 10,080 states


def main() -> None:
    seed = int(sys.argv[1]) if len(sys.argv) > 1 else 2024
    start = time.perf_counter()
    errors = worst(seed, VEHICLES, STATES)
    print(f'{6 * VEHICLES * STATES} states of {6 * VEHICLES} random vehicles (1-6 joints), seed {seed}, '
          f'{time.perf_counter() - start:.1f} s')
    for name, error in errors.items():
        print(f'  {name:<18} worst |ours - pinocchio| = {error:.3e}')


if __name__ == '__main__':
    main()
