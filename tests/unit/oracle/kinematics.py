"""Planar kinematics of the aerial manipulator (paper Sec 2.2, Eqs 3-4), vectorized over
the links with numpy and built from Jacobians: the oracle for uam_sim.models.planar.newton_euler
and uam_sim.models.planar.snapshot, which compute the same over floats in one pass.

Conventions (docs/model.md): motion in the x-z plane, z up. An angle `a` is the
direction (cos a, sin a) in (x, z), so angles and angular rates are scalars,
positive from +x toward +z. Base pose (x, z, pitch); joint angles are relative,
link i points along pitch + q_1 + ... + q_i; joint 1 sits at
r_B + R(pitch) (x_o, z_o). Generalized coordinates xi = (x, z, pitch, q_1..q_n).
Units: m, rad, s.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from uam_sim.params import UamParams


def perp(v: np.ndarray) -> np.ndarray:
    """v turned by +90 degrees: the velocity of the point at v under a unit rotation rate."""
    return np.stack([-v[..., 1], v[..., 0]], axis=-1)


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Planar cross product a_x b_z - a_z b_x (positive from +x toward +z)."""
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def rotation(angle: float) -> np.ndarray:
    """R(angle): body frame to inertial frame, 2x2."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s], [s, c]])


@dataclasses.dataclass(frozen=True)
class Configuration:
    """Every position of one configuration, computed once and shared."""

    base: np.ndarray          # r_B, base CoG (2,) [m]
    link_angles: np.ndarray   # absolute link angles pitch + cumsum(q) (n,) [rad]
    directions: np.ndarray    # unit vectors along the links (n, 2)
    joints: np.ndarray        # joint 1..n, then the end-effector (n+1, 2) [m]
    cogs: np.ndarray          # link CoGs (n, 2) [m]

    @property
    def ee(self) -> np.ndarray:
        return self.joints[-1]


def configuration(params: UamParams, base_pose: np.ndarray, q: np.ndarray) -> Configuration:
    """Positions of joints, link CoGs and end-effector (Fig 3)."""
    arm = params.arm
    base = np.asarray(base_pose[:2], dtype=float)
    angles = base_pose[2] + np.cumsum(q)
    directions = np.stack([np.cos(angles), np.sin(angles)], axis=-1)
    first_joint = base + rotation(base_pose[2]) @ np.asarray(params.uav.joint_offset)
    segments = np.asarray(arm.lengths)[:, None] * directions
    joints = first_joint + np.vstack([np.zeros(2), np.cumsum(segments, axis=0)])
    cogs = joints[:-1] + np.asarray(arm.com_distances)[:, None] * directions
    return Configuration(base, angles, directions, joints, cogs)


def system_cog(params: UamParams, config: Configuration) -> np.ndarray:
    """Whole-system CoG r_G (2,) [m]."""
    masses = np.asarray(params.arm.masses)
    return (params.uav.mass * config.base + masses @ config.cogs) / params.total_mass


def point_jacobian(config: Configuration, point: np.ndarray, link: int) -> np.ndarray:
    """Jacobian (2, 3+n) of a point fixed to `link` (0: the base, i: link i) w.r.t. xi_dot.

    Columns: x and z translate the point; pitch and joint j <= link turn it about
    the base CoG and joint j: perp(point - pivot).
    """
    n = len(config.link_angles)
    jac = np.zeros((2, 3 + n))
    jac[:, :2] = np.eye(2)
    jac[:, 2] = perp(point - config.base)
    if link > 0:
        jac[:, 3:3 + link] = perp(point - config.joints[:link]).T
    return jac


def ee_jacobians(params: UamParams, base_pose: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """J_b (2x3) and J (2xn) of Eq 3: x_e_dot = J_b x_b_dot + J q_dot."""
    config = configuration(params, base_pose, q)
    jac = point_jacobian(config, config.ee, params.arm.n)
    return jac[:, :3], jac[:, 3:]


def cog_jacobians(config: Configuration) -> np.ndarray:
    """Jacobians (n, 2, 3+n) of the link CoGs w.r.t. xi_dot."""
    n = len(config.link_angles)
    jac = np.zeros((n, 2, 3 + n))
    jac[:, :, :2] = np.eye(2)
    jac[:, :, 2] = perp(config.cogs - config.base)
    lever = perp(config.cogs[:, None, :] - config.joints[None, :n, :])   # (link, joint, 2)
    lever *= np.tril(np.ones((n, n)))[:, :, None]                        # joint j moves links i >= j
    jac[:, :, 3:] = lever.transpose(0, 2, 1)
    return jac


def link_rate_jacobian(n: int) -> np.ndarray:
    """Rows (n, 3+n): the absolute rate of link i is pitch_rate + q_dot_1 + ... + q_dot_i."""
    jac = np.zeros((n, 3 + n))
    jac[:, 2] = 1.0
    jac[:, 3:] = np.tril(np.ones((n, n)))
    return jac


def joint_velocities(config: Configuration, xi_dot: np.ndarray) -> np.ndarray:
    """Velocities (n, 2) of joints 1..n; joint j+1 is fixed to link j (joint 1 to the base)."""
    return np.array([point_jacobian(config, config.joints[j], j) @ xi_dot for j in range(len(config.link_angles))])


def ee_velocity(params: UamParams, base_pose, q, base_twist, dq) -> np.ndarray:
    """x_e_dot by Eq 3 (2,) [m/s]."""
    jb, jm = ee_jacobians(params, base_pose, q)
    return jb @ base_twist + jm @ dq


def ee_bias_acceleration(params: UamParams, base_pose, q, base_twist, dq) -> np.ndarray:
    """J_b_dot x_b_dot + J_dot q_dot of Eq 4 (2,) [m/s^2], by differentiating the columns.

    d/dt perp(p_e - pivot) = perp(v_e - v_pivot), with the point velocities from Eq 3.
    (uam_sim.models.planar.newton_euler.zero_acceleration_terms computes the same by the forward recursion.)
    """
    config = configuration(params, base_pose, q)
    xi_dot = np.concatenate([base_twist, dq])
    v_ee = point_jacobian(config, config.ee, params.arm.n) @ xi_dot
    v_joints = joint_velocities(config, xi_dot)
    v_base = np.asarray(base_twist[:2])
    return perp(v_ee - v_base) * base_twist[2] + dq @ perp(v_ee - v_joints)
