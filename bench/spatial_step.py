"""Benchmark of the spatial plant: microseconds per step against the number of joints (the paper's
octocopter, 8 rotors, a random arm of n joints), the compiled RK4 step alone and SpatialModel.step
(allocation and the Python boundary included), with today's planar step beside it.

Run: tools/in-env python bench/spatial_step.py
Prints medians over repeated timings; nothing is asserted.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from plant_step import per_call_us

from uam_sim.models.base import PlantInputs, PlantState
from uam_sim.models.planar.model import PlanarModel
from uam_sim.models.spatial import kernels
from uam_sim.models.spatial.model import SpatialModel
from uam_sim.params import ArmParams, UamParams

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / 'tests' / 'unit'))
from oracle.spatial import random_inputs, random_state, random_vehicle  # noqa: E402

DT = 1e-3


def timings(n: int, rng: np.random.Generator) -> tuple[float, float, float]:
    """(compiled step, SpatialModel.step, planar step) [us] with n joints."""
    model = SpatialModel(UamParams(), random_vehicle(rng, n))
    state, inputs = random_state(rng, model), random_inputs(rng, model)
    arguments = model._arguments(state, inputs)
    planar = PlanarModel(UamParams(arm=ArmParams.uniform(n)))
    flat = PlantState(np.array([0.0, 0.0, 0.02]), np.zeros(3), rng.uniform(-2, 0, n), rng.normal(size=n))
    flat_inputs = PlantInputs(np.array([47.0, 0.05]), rng.normal(size=n), np.array([0.1, 0.02]), np.zeros(2))
    return (per_call_us(lambda: kernels.rk4_step(*arguments, DT)), per_call_us(lambda: model.step(state, inputs, DT)),
            per_call_us(lambda: planar.step(flat, flat_inputs, DT)))


def main() -> None:
    rng = np.random.default_rng(0)
    print(f"{'joints':>6} {'kernel rk4_step [us]':>21} {'SpatialModel.step [us]':>23} {'planar step [us]':>17}")
    for n in (1, 2, 3, 4, 5, 6):
        kernel, step, planar = timings(n, rng)
        print(f'{n:>6} {kernel:>21.2f} {step:>23.2f} {planar:>17.2f}')


if __name__ == '__main__':
    main()
