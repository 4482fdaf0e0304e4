"""Dynamics of the free-floating base + arm (paper Sec 2.3, Eqs 5-7): the test oracle.

Generalized coordinates xi = (x, z, pitch, q_1..q_n); the equation of motion is

    H(xi) xi_ddot + c(xi, xi_dot) + g(xi) = Q + [J_b J]^T F_e        (Eq 5)

with Q the generalized forces (base force, base moment about its CoG, joint
torques). H is built here from the bodies' Jacobians; c and g come from the
Newton-Euler recursion (uam_sim.models.planar.newton_euler), so the two are independent
formulations that the tests compare. Units: SI.
"""

from __future__ import annotations

import numpy as np

from uam_sim.models.planar.newton_euler import forward_recursion, inverse_dynamics, momentum_of
from uam_sim.params import UamParams

from oracle.kinematics import cog_jacobians, configuration, joint_velocities, link_rate_jacobian, perp


def mass_matrix(params: UamParams, base_pose: np.ndarray, q: np.ndarray) -> np.ndarray:
    """H (3+n, 3+n) of Eq 5 as sum_bodies m J_v^T J_v + I J_w^T J_w."""
    n = params.arm.n
    config = configuration(params, base_pose, q)
    jv = cog_jacobians(config)
    jw = link_rate_jacobian(n)
    masses = np.asarray(params.arm.masses)
    h = np.einsum('i,iak,ial->kl', masses, jv, jv) + (np.asarray(params.arm.inertias) * jw.T) @ jw
    h[0, 0] += params.uav.mass
    h[1, 1] += params.uav.mass
    h[2, 2] += params.uav.inertia
    return h


def inertia_blocks(params: UamParams, base_pose, q) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(H_b 3x3, H_bm 3xn, H_m nxn) of Eq 5."""
    h = mass_matrix(params, base_pose, q)
    return h[:3, :3], h[:3, 3:], h[3:, 3:]


def momentum(params: UamParams, base_pose, q, base_twist, dq) -> np.ndarray:
    """h = H_b x_b_dot + H_bm q_dot = (p_x, p_z, K about the base CoG) (Eq 6)."""
    h = mass_matrix(params, base_pose, q)
    return h[:3] @ np.concatenate([base_twist, dq])


def momentum_from_bodies(params: UamParams, base_pose, q, base_twist, dq) -> np.ndarray:
    """(p, K_B) summed body by body, the definition Eq 6 rests on (newton_euler.momentum_of)."""
    n = params.arm.n
    return momentum_of(params, forward_recursion(params, base_pose, base_twist, np.zeros(3), q, dq, np.zeros(n)))


def mass_matrix_rate(params: UamParams, base_pose, q, base_twist, dq) -> np.ndarray:
    """H_dot (3+n, 3+n): sum m (J_dot^T J + J^T J_dot); the rotational rows are constant.

    Column pivot of a CoG Jacobian is perp(c - pivot), so its rate is perp(v_c - v_pivot).
    """
    n = params.arm.n
    config = configuration(params, base_pose, q)
    xi_dot = np.concatenate([base_twist, dq])
    jv = cog_jacobians(config)
    v_cogs = jv @ xi_dot
    v_joints = joint_velocities(config, xi_dot)
    jv_dot = np.zeros_like(jv)
    jv_dot[:, :, 2] = perp(v_cogs - np.asarray(base_twist[:2]))
    lever_rate = perp(v_cogs[:, None, :] - v_joints[None, :, :]) * np.tril(np.ones((n, n)))[:, :, None]
    jv_dot[:, :, 3:] = lever_rate.transpose(0, 2, 1)
    masses = np.asarray(params.arm.masses)
    half = np.einsum('i,iak,ial->kl', masses, jv_dot, jv)
    return half + half.T


def bias_forces(params: UamParams, base_pose, q, base_twist, dq) -> np.ndarray:
    """c(xi, xi_dot) of Eq 5 (Coriolis and centrifugal), by inverse dynamics at zero acceleration."""
    motion = forward_recursion(params, base_pose, base_twist, np.zeros(3), q, dq, np.zeros(params.arm.n))
    return inverse_dynamics(params, motion, gravity=False)


def gravity_forces(params: UamParams, base_pose, q) -> np.ndarray:
    """g(xi): generalized forces that hold the system against gravity."""
    n = params.arm.n
    motion = forward_recursion(params, base_pose, np.zeros(3), np.zeros(3), q, np.zeros(n), np.zeros(n))
    return inverse_dynamics(params, motion, gravity=True)


def forward_dynamics(params: UamParams, base_pose, q, base_twist, dq, generalized_force,
                     ee_force=None) -> np.ndarray:
    """xi_ddot with every degree of freedom free: H^-1 (Q + J_e^T F_e - c - g)."""
    n = params.arm.n
    h = mass_matrix(params, base_pose, q)
    motion = forward_recursion(params, base_pose, base_twist, np.zeros(3), q, dq, np.zeros(n))
    return np.linalg.solve(h, np.asarray(generalized_force, float) - inverse_dynamics(params, motion, ee_force))


def energy(params: UamParams, base_pose, q, base_twist, dq) -> float:
    """Kinetic + gravitational potential energy [J] (potential zero at z = 0)."""
    xi_dot = np.concatenate([base_twist, dq])
    kinetic = 0.5 * xi_dot @ mass_matrix(params, base_pose, q) @ xi_dot
    config = configuration(params, base_pose, q)
    height = params.uav.mass * config.base[1] + np.asarray(params.arm.masses) @ config.cogs[:, 1]
    return float(kinetic + params.gravity * height)


def thrust_wrench(u1: float, u2: float, pitch: float) -> np.ndarray:
    """(F_x, F_z, M) of the propellers: U1 along the body z axis (-sin, cos), U2 (Eq 1)."""
    return np.array([-u1 * np.sin(pitch), u1 * np.cos(pitch), u2])
