"""The planar reduction over the paper's fig12 run: the 8 s scenario fig12_acc runs in process with
the planar plant, every step's inputs (thrust, torque, q_ddot, wind, end-effector force) recorded;
then the spatial plant (SpatialModel of the planar plant's parameters, the arm about -y) replays them
from the same start and the worst differences of x, z, pitch, their rates, q, q_dot (and of y, roll,
yaw and their rates, which must stay 0) are printed. tests/unit/test_spatial_planar.py holds 3 s of
synthetic in-plane inputs to 1e-9 and 1e-12; this is the issue's 8 s of fig12 inputs.

Run: tools/in-env python tools/spatial_planar_fig12.py
"""

from __future__ import annotations

import math
import sys
from typing import Any, ClassVar

import numpy as np

from uam_sim.models.base import PlantInputs, PlantState
from uam_sim.models.planar.model import PlanarModel
from uam_sim.models.spatial.model import SpatialModel, pitch_pose
from uam_sim.params import UamParams


class Recording(PlanarModel):
    """The planar plant, keeping every step's state and inputs."""

    steps: ClassVar[list[tuple[PlantState, PlantInputs, float]]] = []
    plants: ClassVar[list[UamParams]] = []

    def __init__(self, params: UamParams) -> None:
        super().__init__(params)
        Recording.plants.append(params)

    def step(self, state: PlantState, inputs: PlantInputs, dt: float) -> PlantState:
        copy = PlantInputs(*(np.array(v, dtype=np.float64) for v in (inputs.actuation, inputs.ddq, inputs.wind_force,
                                                                     inputs.ee_force)))
        Recording.steps.append((PlantState(*(np.array(v) for v in (state.base_pose, state.base_twist, state.q,
                                                                  state.dq))), copy, dt))
        return super().step(state, inputs, dt)


def in_space(vector: Any) -> np.ndarray:
    return np.array([vector[0], 0.0, vector[1]])


def main() -> None:
    from uam_bringup.api import run
    run('fig12_acc', overrides=['plant.model=spatial_planar_fig12:Recording'])   # this module (see below)
    steps = Recording.steps
    first = steps[0][0]
    model = SpatialModel(Recording.plants[0])     # the run's true plant (the first one built)
    space = PlantState(pitch_pose(*first.base_pose), np.array([first.base_twist[0], 0.0, first.base_twist[1], 0.0,
                                                                -first.base_twist[2], 0.0]), first.q, first.dq)
    worst_in = worst_out = 0.0
    for k, (flat, inputs, dt) in enumerate(steps):
        if k > 0:
            p, quat, (vx, vy, vz, wx, wy, wz) = space.base_pose[:3], space.base_pose[3:], space.base_twist
            difference = np.concatenate([[p[0], p[2], -2.0 * math.atan2(quat[2], quat[0]), vx, vz, -wy], space.q,
                                         space.dq]) - np.concatenate([flat.base_pose, flat.base_twist, flat.q, flat.dq])
            difference[2] = math.remainder(difference[2], 2.0 * math.pi)
            worst_in = max(worst_in, float(np.abs(difference).max()))
            worst_out = max(worst_out, abs(p[1]), abs(quat[1]), abs(quat[3]), abs(vy), abs(wx), abs(wz))
        u1, u2 = inputs.actuation
        space = model.step(space, PlantInputs(np.array([u1, 0.0, -u2, 0.0]), inputs.ddq, in_space(inputs.wind_force),
                                              in_space(inputs.ee_force)), dt)
    print(f'fig12_acc, {len(steps)} steps ({len(steps) * steps[0][2]:g} s) of recorded planar inputs replayed on '
          f'the spatial plant:')
    print(f'  worst |spatial - planar| of x, z, pitch, their rates, q, q_dot: {worst_in:.3e}')
    print(f'  worst |y|, |qx|, |qz|, |vy|, |wx|, |wz| (roll, yaw out of the plane): {worst_out:.3e}')


if __name__ == '__main__':
    sys.modules.setdefault('spatial_planar_fig12', sys.modules['__main__'])   # plant.model names this module
    main()
