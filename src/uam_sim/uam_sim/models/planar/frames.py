"""The URDF's frames over a run: each joint's transform, parent to child, as TF carries them
(what robot_state_publisher would compute from the joint positions; uam_sim.models.planar.urdf).

The plane is the URDF's x-z plane (y = 0). A project angle a (positive from +x toward +z) is a
rotation by a about -y, the quaternion (x, y, z, w) = (0, -sin(a/2), 0, cos(a/2)).
"""

from __future__ import annotations

import math

import numpy as np

from uam_sim.models.base import FrameTrack
from uam_sim.models.planar.urdf import BASE_LINK, END_EFFECTOR, WORLD, link_names
from uam_sim.params import UamParams
from uam_sim.vectors import Vector


def plane_quaternion(angle: np.ndarray) -> np.ndarray:
    """(N, 4): the rotation by `angle` [rad] (from +x toward +z) about -y, as (x, y, z, w)."""
    half = 0.5 * np.asarray(angle, dtype=float)
    return np.column_stack([np.zeros_like(half), -np.sin(half), np.zeros_like(half), np.cos(half)])


def _in_plane(x: np.ndarray | float, z: np.ndarray | float, steps: int) -> np.ndarray:
    return np.column_stack([np.broadcast_to(x, (steps,)), np.zeros(steps), np.broadcast_to(z, (steps,))])


def frame_tracks(params: UamParams, base_pose: np.ndarray, q: np.ndarray) -> list[FrameTrack]:
    """Every transform of the URDF tree from world to the end-effector, for the states
    (base_pose (N, 3) = x, z, pitch; q (N, n) relative joint angles)."""
    base_pose, q = np.asarray(base_pose, dtype=float), np.asarray(q, dtype=float)
    steps, n = q.shape
    none = np.zeros(steps)
    tracks = [FrameTrack(WORLD, 'base_x_link', _in_plane(base_pose[:, 0], 0.0, steps), plane_quaternion(none)),
              FrameTrack('base_x_link', 'base_z_link', _in_plane(0.0, base_pose[:, 1], steps), plane_quaternion(none)),
              FrameTrack('base_z_link', BASE_LINK, _in_plane(0.0, 0.0, steps), plane_quaternion(base_pose[:, 2]))]
    links = link_names(n)
    origin = params.uav.joint_offset
    for i in range(n):
        tracks.append(FrameTrack(links[i], links[i + 1], _in_plane(origin[0], origin[1], steps),
                                 plane_quaternion(q[:, i])))
        origin = (params.arm.lengths[i], 0.0)
    tracks.append(FrameTrack(links[n], END_EFFECTOR, _in_plane(origin[0], origin[1], steps), plane_quaternion(none)))
    return tracks


def end_effector_angle(base_pose: np.ndarray, q: np.ndarray) -> np.ndarray:
    """(N,) the last link's angle in the plane, pitch + q_1 + ... + q_n [rad]."""
    return np.asarray(base_pose, dtype=float)[:, 2] + np.asarray(q, dtype=float).sum(axis=1)


def base_effort(base_pose: Vector, actuation: Vector, wind_force: Vector) -> np.ndarray:
    """On the URDF's base joints (base_x, base_z, base_pitch): the force [N] and moment [N m] applied to the
    base in world axes, (-U1 sin pitch + F_wx, U1 cos pitch + F_wz, U2), thrust U1 along the body z axis at
    the pitch of `base_pose` (x, z, pitch), the torque U2 and the wind force (F_wx, F_wz)."""
    u1, u2 = (float(value) for value in actuation[:2])
    pitch, wind = float(base_pose[2]), np.asarray(wind_force, dtype=float)
    return np.array([-u1 * math.sin(pitch) + wind[0], u1 * math.cos(pitch) + wind[1], u2])
