"""Conservation: with no gravity, no thrust and no force, the arm driven, the momentum of the whole
system is constant: P, and L about the system CoG (L_G = L_B - (G - p_B) x P)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from uam_sim.models.base import PlantInputs, PlantState
from uam_sim.models.spatial.model import SpatialModel
from uam_sim.params import UamParams

pytest.importorskip('pinocchio')    # oracle.spatial builds its random vehicles with pinocchio's quaternions

from oracle.spatial import random_vehicle  # noqa: E402

DT, STEPS, CHECK_EVERY = 1e-3, 2000, 10


def momenta(model: SpatialModel, state: PlantState, inputs: PlantInputs) -> tuple[np.ndarray, np.ndarray]:
    seen = model.observe(state, inputs)
    linear = seen.momentum[:3]
    return linear, seen.momentum[3:] - np.cross(seen.cog_position - state.base_pose[:3], linear)


@pytest.mark.parametrize('n', [2, 6])
def test_momentum_is_conserved(n):
    rng = np.random.default_rng(7 + n)
    model = SpatialModel(UamParams(), random_vehicle(rng, n, gravity=0.0))
    quat = rng.normal(size=4)
    state = PlantState(np.concatenate([[0.3, -0.2, 1.0], quat / np.linalg.norm(quat)]),
                       np.array([0.4, -0.3, 0.2, 0.5, -0.7, 0.9]), rng.uniform(-1.0, 1.0, n), rng.normal(size=n))
    still = np.zeros(4)
    start = None
    worst_p = worst_l = 0.0
    for k in range(STEPS):
        t = k * DT
        inputs = PlantInputs(still, np.array([3.0 * math.sin(2.0 * t + i) for i in range(n)]), np.zeros(3),
                             np.zeros(3))
        if k % CHECK_EVERY == 0 or k == STEPS - 1:
            linear, angular = momenta(model, state, inputs)
            start = (linear, angular) if start is None else start
            worst_p = max(worst_p, float(np.linalg.norm(linear - start[0]) / np.linalg.norm(start[0])))
            worst_l = max(worst_l, float(np.linalg.norm(angular - start[1]) / np.linalg.norm(start[1])))
        state = model.step(state, inputs, DT)
    assert np.abs(state.q).max() > 0.0 and worst_p <= 1e-9 and worst_l <= 1e-9, (worst_p, worst_l)
