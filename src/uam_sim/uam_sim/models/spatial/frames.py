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


class VehicleFrames:
    """The vehicle's URDF tree (the module docstring) with its fixed rotations computed once."""

    def __init__(self, vehicle: SpatialParams) -> None:
        arm = vehicle.arm
        self.links = link_names(arm.n)
        # (parent, child, translation (3,), rotation (4,)) of the fixed joints: the rotors, the mount.
        self.fixed = [(BASE_LINK, f'rotor_{i + 1}', np.asarray(rotor.position, dtype=float),
                       rpy_quaternion(axis_rpy(rotor.axis))) for i, rotor in enumerate(vehicle.rotors)]
        self.fixed.append((BASE_LINK, MOUNT, np.asarray(arm.mount_xyz, dtype=float), rpy_quaternion(arm.mount_rpy)))
        self.joints = [(joint.kind == PRISMATIC_KIND, np.asarray(joint.xyz, dtype=float), rpy_quaternion(joint.rpy),
                        joint.axis) for joint in arm.joints]
        self.ee = np.asarray(arm.ee, dtype=float)

    def _joint(self, i: int, angle: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Link i+1's frame in its parent's for the joint positions `angle` (N,): translation (N, 3) and
        rotation (N, 4)."""
        prismatic, xyz, placement, axis = self.joints[i]
        steps = len(angle)
        if prismatic:
            along = rotate(placement, np.asarray(axis, dtype=float))
            return xyz + angle[:, None] * along, np.tile(placement, (steps, 1))
        return np.tile(xyz, (steps, 1)), product(placement, axis_quaternion(axis, angle))

    def tracks(self, base_pose: np.ndarray, q: np.ndarray) -> list[FrameTrack]:
        """Every transform for base poses (N, 7) = (x, y, z, qw, qx, qy, qz) [m] and joint positions q (N, n)
        [rad or m]: world -> base_link, the rotors, the mount, the arm in order, the end-effector last."""
        base_pose, q = np.asarray(base_pose, dtype=float), np.asarray(q, dtype=float)
        steps = len(base_pose)
        tracks = [FrameTrack(WORLD, BASE_LINK, base_pose[:, :3].copy(), base_pose[:, [4, 5, 6, 3]])]
        tracks += [FrameTrack(parent, child, np.tile(xyz, (steps, 1)), np.tile(rotation, (steps, 1)))
                   for parent, child, xyz, rotation in self.fixed]
        parent = MOUNT
        for i, child in enumerate(self.links):
            tracks.append(FrameTrack(parent, child, *self._joint(i, q[:, i])))
            parent = child
        tracks.append(FrameTrack(parent, END_EFFECTOR, np.tile(self.ee, (steps, 1)),
                                 np.tile([0.0, 0.0, 0.0, 1.0], (steps, 1))))
        return tracks

    def arm_path(self) -> tuple[str, ...]:
        """The frames from the base to the end-effector: base_link, arm_mount, link_1 .. link_n, end_effector."""
        return (BASE_LINK, MOUNT, *self.links, END_EFFECTOR)
