"""Energy under gravity alone: the spatial plant with its arm locked (q_dot = q_ddot = 0: the whole a
tumbling rigid body in free fall, no thrust, no force) keeps E = 1/2 xi^T H xi + M g z_G; RK4 loses it
at O(dt^4). Prints the worst relative energy error over 10 s for dt = 4, 2, 1 ms and the ratio of
successive errors (16 for a fourth-order method), for a random vehicle of 3 and 6 joints.

Run: tools/in-env python tools/spatial_energy.py
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from uam_sim.models.base import PlantInputs, PlantState
from uam_sim.models.spatial.model import SpatialModel
from uam_sim.params import UamParams

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / 'tests' / 'unit'))
from oracle.spatial import random_vehicle  # noqa: E402

DURATION = 10.0


def energy(model: SpatialModel, state: PlantState) -> float:
    xi = np.concatenate([state.base_twist, state.dq])
    cog = model.observe(state, PlantInputs(np.zeros(4), np.zeros(model.n), np.zeros(3), np.zeros(3))).cog_position
    return 0.5 * xi @ model.mass_matrix(state.base_pose, state.q) @ xi + model.vehicle.total_mass * \
        model.vehicle.gravity * cog[2]


def worst_error(model: SpatialModel, start: PlantState, dt: float) -> float:
    inputs = PlantInputs(np.zeros(4), np.zeros(model.n), np.zeros(3), np.zeros(3))
    state, initial, worst = start, energy(model, start), 0.0
    kinetic = initial - model.vehicle.total_mass * model.vehicle.gravity * start.base_pose[2]
    for _ in range(round(DURATION / dt)):
        state = model.step(state, inputs, dt)
        worst = max(worst, abs(energy(model, state) - initial))
    return worst / abs(kinetic)     # relative to the motion's kinetic energy (the potential's zero is arbitrary)


def main() -> None:
    for n in (3, 6):
        rng = np.random.default_rng(11 + n)
        model = SpatialModel(UamParams(), random_vehicle(rng, n))
        quat = rng.normal(size=4)
        start = PlantState(np.concatenate([[0.0, 0.0, 0.0], quat / np.linalg.norm(quat)]),
                           np.array([0.5, -0.2, 1.0, 1.5, -2.0, 2.5]), rng.uniform(-1.0, 1.0, n), np.zeros(n))
        errors = [(dt, worst_error(model, start, dt)) for dt in (4e-3, 2e-3, 1e-3)]
        line = ', '.join(f'dt {dt * 1e3:g} ms: {error:.2e}' for dt, error in errors)
        ratios = ', '.join(f'{a[1] / b[1]:.1f}' for a, b in zip(errors, errors[1:], strict=False))
        print(f'{n} joints, {DURATION:g} s tumbling in free fall: worst |E - E_0| / K_0 {line}; ratios {ratios}')


if __name__ == '__main__':
    main()
