"""The spatial vehicle's URDF frames over a run (urdf.py writes the tree): each joint's transform, parent to
child, as TF carries them, and the end-effector's orientation.

The tree: `world` -> `base_link` by the base pose (the CoG, and the attitude quaternion (w, x, y, z) given as
ROS's (x, y, z, w)); fixed joints `base_link` -> `rotor_<i>` (the rotor's position, its disc's z along the
thrust axis: urdf.axis_rpy) and `base_link` -> `arm_mount` (the mount pose); joint i from link i-1
(`arm_mount` for the first) to `link_<i>`: its origin (xyz, rpy), then a rotation by q_i about its axis
(revolute) or a translation by q_i along it (prismatic), both in the joint frame, as URDF's joints move; the
fixed `end_effector` at the point `ee` of the last link. These are the transforms of kernels.positions, which
folds the mount into joint 1's placement (chain.py); tests hold the end-effector's world position to
SpatialModel.terms to 1e-12 m.
"""

from __future__ import annotations

import numpy as np

from uam_sim.models.base import WORLD, FrameTrack
from uam_sim.models.spatial.params import PRISMATIC_KIND, SpatialParams, Triple
from uam_sim.models.spatial.urdf import BASE_LINK, END_EFFECTOR, MOUNT, axis_rpy


def link_names(n: int) -> tuple[str, ...]:
    """The arm's links as urdf.py names them."""
    return tuple(f'link_{i + 1}' for i in range(n))


def product(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The quaternion products a b ((..., 4) each, (x, y, z, w)): the rotation b, then a."""
    ax, ay, az, aw = np.moveaxis(np.asarray(a, dtype=float), -1, 0)
    bx, by, bz, bw = np.moveaxis(np.asarray(b, dtype=float), -1, 0)
    return np.stack([aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw,
                     aw * bw - ax * bx - ay * by - az * bz], axis=-1)


def rpy_quaternion(rpy: Triple) -> np.ndarray:
    """(4,) (x, y, z, w) of URDF's fixed-axis rpy, R = Rz(yaw) Ry(pitch) Rx(roll) (rotations.rpy_matrix)."""
    roll, pitch, yaw = (0.5 * float(a) for a in rpy)
    qx, qy, qz = (np.array([np.sin(roll), 0.0, 0.0, np.cos(roll)]), np.array([0.0, np.sin(pitch), 0.0, np.cos(pitch)]),
                  np.array([0.0, 0.0, np.sin(yaw), np.cos(yaw)]))
    return product(qz, product(qy, qx))


def axis_quaternion(axis: Triple, angle: np.ndarray) -> np.ndarray:
    """(N, 4): the rotations by `angle` (N,) [rad] about the unit `axis`, (x, y, z, w)."""
    half = 0.5 * np.asarray(angle, dtype=float)
    s = np.sin(half)
    return np.column_stack([s * axis[0], s * axis[1], s * axis[2], np.cos(half)])


def rotate(quaternion: np.ndarray, vector: np.ndarray) -> np.ndarray:
    """(N, 3): the vectors (N, 3) or (3,) turned by the unit quaternions (N, 4) or (4,)."""
    u, w = np.asarray(quaternion, dtype=float)[..., :3], np.asarray(quaternion, dtype=float)[..., 3:]
    t = 2.0 * np.cross(u, vector)
    return vector + w * t + np.cross(u, t)


def _fixed(parent: str, child: str, xyz: Triple, rotation: np.ndarray, steps: int) -> FrameTrack:
    return FrameTrack(parent, child, np.tile(np.asarray(xyz, dtype=float), (steps, 1)), np.tile(rotation, (steps, 1)))


def frame_tracks(vehicle: SpatialParams, base_pose: np.ndarray, q: np.ndarray) -> list[FrameTrack]:
    """Every transform of the vehicle's URDF tree (the module docstring) for base poses (N, 7) = (x, y, z, qw,
    qx, qy, qz) [m] and joint positions q (N, n) [rad or m]: world -> base_link, the rotors, the mount, the arm
    in order, the end-effector last."""
    base_pose, q = np.asarray(base_pose, dtype=float), np.asarray(q, dtype=float)
    steps = len(base_pose)
    tracks = [FrameTrack(WORLD, BASE_LINK, base_pose[:, :3].copy(), base_pose[:, [4, 5, 6, 3]])]
    for i, rotor in enumerate(vehicle.rotors):
        tracks.append(_fixed(BASE_LINK, f'rotor_{i + 1}', rotor.position, rpy_quaternion(axis_rpy(rotor.axis)), steps))
    arm = vehicle.arm
    tracks.append(_fixed(BASE_LINK, MOUNT, arm.mount_xyz, rpy_quaternion(arm.mount_rpy), steps))
    parent = MOUNT
    for i, (joint, child) in enumerate(zip(arm.joints, link_names(arm.n), strict=True)):
        placement = rpy_quaternion(joint.rpy)
        origin = np.tile(np.asarray(joint.xyz, dtype=float), (steps, 1))
        if joint.kind == PRISMATIC_KIND:
            along = rotate(placement, np.asarray(joint.axis, dtype=float))
            tracks.append(FrameTrack(parent, child, origin + q[:, i:i + 1] * along, np.tile(placement, (steps, 1))))
        else:
            tracks.append(FrameTrack(parent, child, origin, product(placement, axis_quaternion(joint.axis, q[:, i]))))
        parent = child
    tracks.append(_fixed(parent, END_EFFECTOR, arm.ee, np.array([0.0, 0.0, 0.0, 1.0]), steps))
    return tracks


def arm_path(vehicle: SpatialParams) -> tuple[str, ...]:
    """The frames from the base to the end-effector: base_link, arm_mount, link_1 .. link_n, end_effector."""
    return (BASE_LINK, MOUNT, *link_names(vehicle.arm.n), END_EFFECTOR)


def end_effector_orientation(vehicle: SpatialParams, base_pose: np.ndarray, q: np.ndarray) -> np.ndarray:
    """(N, 4): the end-effector frame's axes in world axes, (x, y, z, w), composed along arm_path."""
    by_child = {track.child: track for track in frame_tracks(vehicle, base_pose, q)}
    rotation = by_child[BASE_LINK].rotation
    for name in arm_path(vehicle)[1:]:
        rotation = product(rotation, by_child[name].rotation)
    return rotation
