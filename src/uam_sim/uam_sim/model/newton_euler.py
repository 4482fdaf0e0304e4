"""Recursive Newton-Euler scheme of the free-base planar chain (paper Sec 3.2, ref [22]).

The forward recursion carries velocities and accelerations from the base out to
the end-effector; the backward recursion carries forces and moments from the
tip back to the base. In the plane both recursions are prefix sums over the
links (forward) and suffix sums (backward), which is how they are written here.

The inverse dynamics returns the generalized forces Q = (F_x, F_z, M_pitch about
the base CoG, tau_1..tau_n) that produce a given motion, i.e. the right-hand side
of Eq 5 without the end-effector force:

    H(xi) xi_ddot + c(xi, xi_dot) + g(xi) - [J_b J]^T F_e = Q.

Units: SI; angular quantities are scalars positive from +x toward +z.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from uam_sim.model.kinematics import Configuration, configuration, cross, perp
from uam_sim.params import UamParams


@dataclasses.dataclass(frozen=True)
class ChainMotion:
    """Velocities and accelerations of every body of one state (forward recursion)."""

    config: Configuration
    base_twist: np.ndarray            # (vx, vz, pitch_rate) (3,)
    base_acceleration: np.ndarray     # (ax, az, pitch_acc) (3,)
    link_rates: np.ndarray            # absolute angular rates omega_i (n,)
    link_accelerations: np.ndarray    # absolute angular accelerations (n,)
    joint_velocities: np.ndarray      # joint 1..n and end-effector (n+1, 2)
    joint_accelerations: np.ndarray   # (n+1, 2)
    cog_velocities: np.ndarray        # (n, 2)
    cog_accelerations: np.ndarray     # (n, 2)


def forward_recursion(params: UamParams, base_pose: np.ndarray, base_twist: np.ndarray,
                      base_acceleration: np.ndarray, q: np.ndarray, dq: np.ndarray,
                      ddq: np.ndarray, config: Configuration | None = None) -> ChainMotion:
    """Velocities and accelerations of joints, CoGs and end-effector, base outward.

    For a point at offset r from a pivot on a body turning at rate w, acceleration
    dw: v = v_pivot + w perp(r), a = a_pivot + dw perp(r) - w^2 r.
    """
    config = configuration(params, base_pose, q) if config is None else config
    arm = params.arm
    rates = base_twist[2] + np.cumsum(dq)
    accels = base_acceleration[2] + np.cumsum(ddq)
    offset = config.joints[0] - config.base
    v1 = base_twist[:2] + base_twist[2] * perp(offset)
    a1 = base_acceleration[:2] + base_acceleration[2] * perp(offset) - base_twist[2] ** 2 * offset

    lengths = np.asarray(arm.lengths)[:, None]
    along = config.directions
    across = perp(along)
    seg_v = lengths * rates[:, None] * across
    seg_a = lengths * (accels[:, None] * across - rates[:, None] ** 2 * along)
    joint_v = v1 + np.vstack([np.zeros(2), np.cumsum(seg_v, axis=0)])
    joint_a = a1 + np.vstack([np.zeros(2), np.cumsum(seg_a, axis=0)])

    distances = np.asarray(arm.com_distances)[:, None]
    cog_v = joint_v[:-1] + distances * rates[:, None] * across
    cog_a = joint_a[:-1] + distances * (accels[:, None] * across - rates[:, None] ** 2 * along)
    return ChainMotion(config, np.asarray(base_twist, float), np.asarray(base_acceleration, float),
                       rates, accels, joint_v, joint_a, cog_v, cog_a)


def _suffix_sum(values: np.ndarray) -> np.ndarray:
    """s_i = sum_{j >= i} values_j along axis 0."""
    return np.cumsum(values[::-1], axis=0)[::-1]


def inverse_dynamics(params: UamParams, motion: ChainMotion, ee_force: np.ndarray | None = None,
                     gravity: bool = True) -> np.ndarray:
    """Generalized forces Q (3+n) that produce `motion` (backward recursion).

    Link i needs the net force F_i = m_i (a_ci - g) and moment I_i dw_i. Joint i
    transmits the force f_i = sum_{j>=i} F_j - F_e and, about p_i, the motor torque
    tau_i = sum_{j>=i} [I_j dw_j + (c_j - p_i) x F_j] - (p_e - p_i) x F_e.
    The base needs Q_xz = m_B (a_B - g) + f_1 and, about its CoG,
    Q_pitch = I_B dw_B + tau_1 + (p_1 - r_B) x f_1.
    `ee_force` F_e (2,) [N] is external, applied at the end-effector.
    """
    arm, uav, config = params.arm, params.uav, motion.config
    g = np.array([0.0, -params.gravity if gravity else 0.0])
    f_e = np.zeros(2) if ee_force is None else np.asarray(ee_force, float)
    masses = np.asarray(arm.masses)
    forces = masses[:, None] * (motion.cog_accelerations - g)
    moments = np.asarray(arm.inertias) * motion.link_accelerations + cross(config.cogs, forces)
    sum_forces = _suffix_sum(forces)
    pivots = config.joints[:-1]
    joint_forces = sum_forces - f_e
    tau = _suffix_sum(moments) - cross(pivots, sum_forces) - cross(config.ee - pivots, f_e)

    f1 = joint_forces[0]
    base_force = uav.mass * (motion.base_acceleration[:2] - g) + f1
    base_moment = uav.inertia * motion.base_acceleration[2] + tau[0] + cross(pivots[0] - config.base, f1)
    return np.concatenate([base_force, [base_moment], tau])


def zero_acceleration_terms(params: UamParams, base_pose: np.ndarray, base_twist: np.ndarray,
                            q: np.ndarray, dq: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(x_e_ddot_0, h_dot_0) of Eqs 27 and 28, from the forward recursion at zero acceleration.

    x_e_ddot_0 = J_b_dot x_b_dot + J_dot q_dot (2,) [m/s^2];
    h_dot_0 = H_b_dot x_b_dot + H_bm_dot q_dot (3,): rate of (p_x, p_z, K about the
    base CoG) when xi_ddot = 0, with K_dot = sum m_i (v_i - v_B) x v_i + (c_i - r_B) x m_i a_i.
    """
    n = params.arm.n
    motion = forward_recursion(params, base_pose, base_twist, np.zeros(3), q, dq, np.zeros(n))
    masses = np.asarray(params.arm.masses)
    config = motion.config
    momentum_rate = masses @ motion.cog_accelerations
    relative_v = motion.cog_velocities - base_twist[:2]
    angular_rate = masses @ (cross(relative_v, motion.cog_velocities)
                             + cross(config.cogs - config.base, motion.cog_accelerations))
    return motion.joint_accelerations[-1], np.concatenate([momentum_rate, [angular_rate]])
