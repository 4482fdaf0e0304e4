"""Benchmark of the plant: microseconds per step for n = 2, 3, 6 links, and the plant's
work alone over the 8 s paper scenario (8000 steps: wind, impulse, step, observation).

Run: tools/in-env python bench/plant_step.py
Prints medians over repeated timings; nothing is asserted.
"""

from __future__ import annotations

import statistics
import time

import numpy as np

from uam_sim.disturbances import wind
from uam_sim.disturbances.impulse import Impulse, ee_force
from uam_sim.models.base import PlantInputs, PlantState
from uam_sim.models.planar.model import PlanarModel
from uam_sim.params import ArmParams, UamParams, WindParams

DT = 1e-3


def per_call_us(fn, calls: int = 2000, repeats: int = 7) -> float:
    """Median over `repeats` of the mean time of `calls` calls [us]."""
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(calls):
            fn()
        samples.append((time.perf_counter() - start) / calls * 1e6)
    return statistics.median(samples)


def setup(n: int):
    plant = PlanarModel(UamParams(arm=ArmParams.uniform(n)))
    rng = np.random.default_rng(0)
    state = PlantState(np.array([0.0, 0.0, 0.02]), rng.normal(size=3) * 0.1, rng.uniform(-2, 0, n),
                       rng.normal(size=n))
    inputs = PlantInputs(np.array([47.0, 0.05]), rng.normal(size=n), np.array([0.1, 0.02]), np.zeros(2))
    return plant, state, inputs


def scenario_seconds(n: int = 2, seconds: float = 8.0) -> float:
    plant, state, inputs = setup(n)
    gust = wind.SumOfSinesGust.realize(WindParams(), seed=0)
    impulses = [Impulse(start=7.0)]
    start = time.perf_counter()
    for k in range(int(round(seconds / DT))):
        t = k * DT
        wind_force = wind.wind_force(gust.params, gust.velocity(t))
        inputs = PlantInputs(inputs.actuation, inputs.ddq, wind_force, ee_force(impulses, t))
        plant.observe(state, inputs)
        state = plant.step(state, inputs, DT)
    return time.perf_counter() - start


def main() -> None:
    print('plant step (RK4, 4 base-acceleration evaluations), median of 7 x 2000 calls')
    steps = {}
    for n in (2, 3, 6):
        plant, state, inputs = setup(n)
        steps[n] = per_call_us(lambda plant=plant, state=state, inputs=inputs: plant.step(state, inputs, DT))
        observe = per_call_us(lambda plant=plant, state=state, inputs=inputs: plant.observe(state, inputs),
                              calls=500)
        print(f'  n = {n}: step {steps[n]:6.1f} us   observe (tau, ee, CoG, momentum) {observe:6.1f} us')
    print(f'  growth: step(6) / step(2) = {steps[6] / steps[2]:.2f} for 3x the links')
    gust = wind.SumOfSinesGust.realize(WindParams(), seed=0)
    wind_us = per_call_us(lambda: wind.wind_force(gust.params, gust.velocity(1.0)))
    print(f'  wind velocity + force per step: {wind_us:.1f} us')
    runs = [scenario_seconds() for _ in range(3)]
    print(f'8 s paper scenario, plant work alone (n = 2, 8000 steps): median {statistics.median(runs):.3f} s '
          f'({statistics.median(runs) / 8000 * 1e6:.0f} us/step)')


if __name__ == '__main__':
    main()
