"""The spatial model against pinocchio over 10,000 random states (tests/unit/oracle/spatial.py): random
vehicles with 1 to 6 joints (revolute and prismatic, arbitrary axes, poses and inertias), then each
reference vehicle of config/plants/ read from its file; prints the worst absolute error of each
quantity. tests/unit/test_spatial_oracle.py holds 300 random states and 40 of each vehicle to 1e-10.

Run: tools/in-env python bench/spatial_oracle.py [seed]
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / 'tests' / 'unit'))
from uam_sim.models.spatial.model import SpatialModel  # noqa: E402
from uam_sim.models.spatial.vehicle import load_vehicle  # noqa: E402
from uam_sim.params import UamParams  # noqa: E402

from oracle.spatial import worst, worst_of  # noqa: E402

VEHICLES, STATES = 42, 40     # per joint count: 6 x 42 x 40 = 10,080 states
REFERENCE_STATES = 10_000     # of each vehicle file
PLANTS = Path(__file__).resolve().parents[1] / 'config' / 'plants'


def report(title: str, errors: dict[str, float], start: float) -> None:
    print(f'{title}, {time.perf_counter() - start:.1f} s')
    for name, error in errors.items():
        print(f'  {name:<18} worst |ours - pinocchio| = {error:.3e}')


def main() -> None:
    seed = int(sys.argv[1]) if len(sys.argv) > 1 else 2024
    start = time.perf_counter()
    report(f'{6 * VEHICLES * STATES} states of {6 * VEHICLES} random vehicles (1-6 joints), seed {seed}',
           worst(seed, VEHICLES, STATES), start)
    for path in sorted(PLANTS.glob('*.yaml')):
        start = time.perf_counter()
        model = SpatialModel(UamParams(), load_vehicle(path))
        report(f'{REFERENCE_STATES} states of {path.stem} ({model.n} joints), seed {seed}',
               worst_of(model, np.random.default_rng(seed), REFERENCE_STATES), start)


if __name__ == '__main__':
    main()
