"""Benchmark of the spatial plant: microseconds per step against the number of joints (the paper's
octocopter, 8 rotors, a random arm of n joints), the compiled RK4 step alone and SpatialModel.step
(allocation and the Python boundary included), with today's planar step beside it; then each
reference vehicle of config/plants/ with the pieces of a plant step the issue counts: the compiled
step, the Dryden wind's sample and the sensor's measurement.

Run: tools/in-env python bench/spatial_step.py
Prints medians over repeated timings; nothing is asserted.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from plant_step import per_call_us

from uam_sim.disturbances.dryden import DrydenGust
from uam_sim.models.base import PlantInputs, PlantState
from uam_sim.models.planar.model import PlanarModel
from uam_sim.models.spatial import kernels
from uam_sim.models.spatial.model import SpatialModel
from uam_sim.models.spatial.vehicle import load_vehicle
from uam_sim.params import ArmParams, NoiseParams, UamParams, WindParams
from uam_sim.sensors.noise import BaseSensor

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / 'tests' / 'unit'))
from oracle.spatial import random_inputs, random_state, random_vehicle  # noqa: E402

DT = 1e-3
VEHICLES = Path(__file__).resolve().parents[1] / 'config' / 'plants'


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


def vehicle_timings(path: Path, rng: np.random.Generator) -> tuple[int, float, float, float]:
    """(joints, compiled step, Dryden sample, sensor measurement) [us] of the vehicle file `path`."""
    model = SpatialModel(UamParams(), load_vehicle(path))
    state, inputs = random_state(rng, model), random_inputs(rng, model)
    arguments = model._arguments(state, inputs)
    wind = DrydenGust.realize(WindParams(model='mil_f_8785c'), 1, model.dimensions.task, DT)
    steps = iter(range(10 ** 9))
    sensor = BaseSensor(NoiseParams(), 1, model, DT)
    return (model.n, per_call_us(lambda: kernels.rk4_step(*arguments, DT)),
            per_call_us(lambda: wind.velocity(next(steps) * DT)),
            per_call_us(lambda: sensor.measure(state.base_pose, state.base_twist)))


def main() -> None:
    rng = np.random.default_rng(0)
    print(f"{'joints':>6} {'kernel rk4_step [us]':>21} {'SpatialModel.step [us]':>23} {'planar step [us]':>17}")
    for n in (1, 2, 3, 4, 5, 6):
        kernel, step, planar = timings(n, rng)
        print(f'{n:>6} {kernel:>21.2f} {step:>23.2f} {planar:>17.2f}')
    print(f"\n{'vehicle':>20} {'joints':>6} {'rk4_step [us]':>14} {'Dryden sample [us]':>19} {'sensor [us]':>12} "
          f"{'sum [us]':>9}")
    for path in sorted(VEHICLES.glob('*.yaml')):
        n, kernel, wind, sensor = vehicle_timings(path, rng)
        print(f'{path.stem:>20} {n:>6} {kernel:>14.2f} {wind:>19.2f} {sensor:>12.2f} {kernel + wind + sensor:>9.2f}')


if __name__ == '__main__':
    main()
