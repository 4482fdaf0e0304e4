"""The planar reduction: the spatial plant with the paper's arm about -y (SpatialParams.from_planar),
started in the x-z plane and driven in it, moves as the planar plant does. The planar pitch turns +x
toward +z, a rotation about -y: pitch = -2 atan2(qy, qw), pitch_rate = -omega_y, U2 = -tau_y."""

from __future__ import annotations

import math

import numpy as np

from uam_sim.models.base import PlantInputs, PlantState
from uam_sim.models.planar.model import PlanarModel
from uam_sim.models.spatial.model import SpatialModel, pitch_pose
from uam_sim.params import UamParams

DT, STEPS = 1e-3, 3000


def inputs_at(t: float, flat: PlantState, total_weight: float) -> tuple[np.ndarray, ...]:
    """(U1, U2), q_ddot, wind (x, z) and end-effector force (x, z) at time t, in-plane and varying: the
    thrust and torque of a PD on z and pitch (the gains of the paper's Table 1) about the planar state
    plus a swing, the arm swung, gusts and a push; the same numbers drive both models."""
    (_, z, pitch), (_, vz, rate) = flat.base_pose, flat.base_twist
    actuation = np.array([total_weight - 37.0 * (z + 0.2) - 18.0 * vz + 2.0 * math.sin(3.0 * t),
                          -40.0 * pitch - 3.0 * rate + 0.3 * math.sin(2.0 * t)])
    ddq = np.array([2.0 * math.sin(5.0 * t), -3.0 * math.cos(4.0 * t)])
    return actuation, ddq, np.array([1.5 * math.sin(t), 0.5 * math.cos(2.0 * t)]), np.array([0.5 * math.sin(3 * t),
                                                                                              0.2])


def in_space(vector: np.ndarray) -> np.ndarray:
    return np.array([vector[0], 0.0, vector[1]])


def test_reproduces_the_planar_model():
    params = UamParams()
    planar, spatial = PlanarModel(params), SpatialModel(params)
    pose, twist, q, dq = np.array([0.1, -0.2, 0.05]), np.array([0.1, -0.05, 0.2]), np.array([-1.2, 0.7]), \
        np.array([0.3, -0.4])
    flat = PlantState(pose, twist, q, dq)
    space = PlantState(pitch_pose(*pose), np.array([twist[0], 0.0, twist[1], 0.0, -twist[2], 0.0]), q, dq)
    worst_in = worst_out = moved = 0.0
    for k in range(STEPS):
        actuation, ddq, wind, ee = inputs_at(k * DT, flat, params.total_mass * params.gravity)
        flat = planar.step(flat, PlantInputs(actuation, ddq, wind, ee), DT)
        wrench = np.array([actuation[0], 0.0, -actuation[1], 0.0])
        space = spatial.step(space, PlantInputs(wrench, ddq, in_space(wind), in_space(ee)), DT)
        p, quat, (vx, vy, vz, wx, wy, wz) = space.base_pose[:3], space.base_pose[3:], space.base_twist
        pitch = -2.0 * math.atan2(quat[2], quat[0])
        mapped = np.concatenate([[p[0], p[2], pitch, vx, vz, -wy], space.q, space.dq])
        expected = np.concatenate([flat.base_pose, flat.base_twist, flat.q, flat.dq])
        difference = mapped - expected
        difference[2] = math.remainder(difference[2], 2.0 * math.pi)    # the quaternion's angle is modulo 2 pi
        worst_in = max(worst_in, float(np.abs(difference).max()))
        worst_out = max(worst_out, abs(p[1]), abs(quat[1]), abs(quat[3]), abs(vy), abs(wx), abs(wz))
        moved = max(moved, abs(flat.base_pose[2] - pose[2]))
    assert moved > 0.02 and np.abs(flat.q - q).max() > 1.0   # it moved: the check means something
    assert worst_in <= 1e-9, worst_in
    assert worst_out <= 1e-12, worst_out
