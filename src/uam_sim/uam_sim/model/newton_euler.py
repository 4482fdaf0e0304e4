"""Recursive Newton-Euler scheme of the free-base planar chain (paper Sec 3.2, ref [22]).

The forward recursion carries positions, velocities and accelerations from the
base out to the end-effector; the backward recursion carries forces and moments
from the tip back to the base. Both are written as the recursion itself, over
plain floats: with 2 to 6 links each numpy call would cost more than its
arithmetic (docs/model.md). Results come back as numpy arrays.

The inverse dynamics returns the generalized forces Q = (F_x, F_z, M_pitch about
the base CoG, tau_1..tau_n) that produce a given motion, the right-hand side of
Eq 5 with the end-effector force moved to the left:

    H(xi) xi_ddot + c(xi, xi_dot) + g(xi) - [J_b J]^T F_e = Q.

Units: SI; angular quantities are scalars positive from +x toward +z.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from uam_sim.model.kinematics import Configuration
from uam_sim.params import UamParams


@dataclasses.dataclass(frozen=True)
class ChainMotion:
    """Positions, velocities and accelerations of every body of one state."""

    config: Configuration
    base_twist: np.ndarray            # (vx, vz, pitch_rate) (3,)
    base_acceleration: np.ndarray     # (ax, az, pitch_acc) (3,)
    link_rates: np.ndarray            # absolute angular rates omega_i (n,)
    link_accelerations: np.ndarray    # absolute angular accelerations (n,)
    joint_velocities: np.ndarray      # joint 1..n and end-effector (n+1, 2)
    joint_accelerations: np.ndarray   # (n+1, 2)
    cog_velocities: np.ndarray        # (n, 2)
    cog_accelerations: np.ndarray     # (n, 2)


def forward_recursion(params: UamParams, base_pose, base_twist, base_acceleration, q, dq, ddq) -> ChainMotion:
    """Outward recursion from the base CoG: for a point at r from a pivot on a body
    turning at rate w with acceleration dw, v = v_pivot + w perp(r) and
    a = a_pivot + dw perp(r) - w^2 r. Joint i+1 is at p_i + l_i u_i, CoG i at p_i + a_i u_i."""
    x, z, angle = float(base_pose[0]), float(base_pose[1]), float(base_pose[2])
    vx, vz, w = float(base_twist[0]), float(base_twist[1]), float(base_twist[2])
    ax, az, dw = float(base_acceleration[0]), float(base_acceleration[1]), float(base_acceleration[2])
    c, s = math.cos(angle), math.sin(angle)
    x_o, z_o = params.uav.joint_offset
    ox, oz = c * x_o - s * z_o, s * x_o + c * z_o
    p = (x + ox, z + oz)
    v = (vx - w * oz, vz + w * ox)
    a = (ax - dw * oz - w * w * ox, az + dw * ox - w * w * oz)
    angles, directions, rates, accels = [], [], [], []
    joints, joint_v, joint_a = [p], [v], [a]
    cogs, cog_v, cog_a = [], [], []
    arm = params.arm
    for i in range(arm.n):
        angle += float(q[i])
        w += float(dq[i])
        dw += float(ddq[i])
        c, s = math.cos(angle), math.sin(angle)
        u_dot = (-w * s, w * c)
        u_ddot = (-dw * s - w * w * c, dw * c - w * w * s)
        d, length = arm.com_distances[i], arm.lengths[i]
        cogs.append((p[0] + d * c, p[1] + d * s))
        cog_v.append((v[0] + d * u_dot[0], v[1] + d * u_dot[1]))
        cog_a.append((a[0] + d * u_ddot[0], a[1] + d * u_ddot[1]))
        p = (p[0] + length * c, p[1] + length * s)
        v = (v[0] + length * u_dot[0], v[1] + length * u_dot[1])
        a = (a[0] + length * u_ddot[0], a[1] + length * u_ddot[1])
        angles.append(angle)
        directions.append((c, s))
        rates.append(w)
        accels.append(dw)
        joints.append(p)
        joint_v.append(v)
        joint_a.append(a)
    config = Configuration(np.array([x, z]), np.array(angles), np.array(directions), np.array(joints),
                           np.array(cogs))
    return ChainMotion(config, np.array(base_twist, dtype=float), np.array(base_acceleration, dtype=float),
                       np.array(rates), np.array(accels), np.array(joint_v), np.array(joint_a),
                       np.array(cog_v), np.array(cog_a))


def inverse_dynamics(params: UamParams, motion: ChainMotion, ee_force=None, gravity: bool = True) -> np.ndarray:
    """Generalized forces Q (3+n) that produce `motion`, by the inward recursion.

    Link i needs the net force F_i = m_i (a_ci - g) and moment I_i dw_i. With f_i the
    force link i-1 exerts on link i at joint i and tau_i the motor torque there,
    starting from the tip (f_{n+1} = -F_e, tau_{n+1} = 0):
        f_i = F_i + f_{i+1}
        tau_i = I_i dw_i + tau_{i+1} + (c_i - p_i) x F_i + (p_{i+1} - p_i) x f_{i+1}
    and the base needs Q_xz = m_B (a_B - g) + f_1, Q_pitch = I_B dw_B + tau_1 + (p_1 - r_B) x f_1.
    `ee_force` F_e (2,) [N] is external, applied at the end-effector.
    """
    arm, uav = params.arm, params.uav
    g = params.gravity if gravity else 0.0
    joints = motion.config.joints.tolist()
    cogs = motion.config.cogs.tolist()
    cog_a = motion.cog_accelerations.tolist()
    accels = motion.link_accelerations.tolist()
    fx, fz = (0.0, 0.0) if ee_force is None else (-float(ee_force[0]), -float(ee_force[1]))
    torque = 0.0
    taus = [0.0] * arm.n
    for i in range(arm.n - 1, -1, -1):
        (px, pz), (nx, nz), (cx, cz) = joints[i], joints[i + 1], cogs[i]
        m = arm.masses[i]
        link_x, link_z = m * cog_a[i][0], m * (cog_a[i][1] + g)
        torque += (arm.inertias[i] * accels[i] + (cx - px) * link_z - (cz - pz) * link_x
                   + (nx - px) * fz - (nz - pz) * fx)
        fx, fz = fx + link_x, fz + link_z
        taus[i] = torque
    base = motion.config.base
    acc = motion.base_acceleration
    lever_x, lever_z = joints[0][0] - base[0], joints[0][1] - base[1]
    return np.array([uav.mass * acc[0] + fx, uav.mass * (acc[1] + g) + fz,
                     uav.inertia * acc[2] + taus[0] + lever_x * fz - lever_z * fx, *taus])


def momentum_of(params: UamParams, motion: ChainMotion) -> np.ndarray:
    """(p_x, p_z, K about the base CoG) summed over the bodies:
    p = sum m v, K_B = sum m (c - r_B) x v + I w (the definition behind Eq 6)."""
    arm, uav = params.arm, params.uav
    bx, bz = motion.config.base.tolist()
    vx, vz, w = motion.base_twist.tolist()
    px, pz, k = uav.mass * vx, uav.mass * vz, uav.inertia * w
    for (cx, cz), (cvx, cvz), rate, m, inertia in zip(motion.config.cogs.tolist(), motion.cog_velocities.tolist(),
                                                      motion.link_rates.tolist(), arm.masses, arm.inertias):
        px += m * cvx
        pz += m * cvz
        k += m * ((cx - bx) * cvz - (cz - bz) * cvx) + inertia * rate
    return np.array([px, pz, k])


def zero_acceleration_terms(params: UamParams, base_pose, base_twist, q, dq) -> tuple[np.ndarray, np.ndarray]:
    """(x_e_ddot_0, h_dot_0) of Eqs 27 and 28, from the forward recursion at zero acceleration.

    x_e_ddot_0 = J_b_dot x_b_dot + J_dot q_dot (2,) [m/s^2];
    h_dot_0 = H_b_dot x_b_dot + H_bm_dot q_dot (3,): rate of (p_x, p_z, K about the
    base CoG) when xi_ddot = 0, K_dot = sum m_i [(v_i - v_B) x v_i + (c_i - r_B) x a_i].
    """
    n = params.arm.n
    motion = forward_recursion(params, base_pose, base_twist, (0.0, 0.0, 0.0), q, dq, (0.0,) * n)
    bx, bz = motion.config.base.tolist()
    vbx, vbz = float(base_twist[0]), float(base_twist[1])
    px = pz = k = 0.0
    for m, (cx, cz), (vx, vz), (ax, az) in zip(params.arm.masses, motion.config.cogs.tolist(),
                                               motion.cog_velocities.tolist(), motion.cog_accelerations.tolist()):
        px += m * ax
        pz += m * az
        k += m * ((vx - vbx) * vz - (vz - vbz) * vx + (cx - bx) * az - (cz - bz) * ax)
    return motion.joint_accelerations[-1], np.array([px, pz, k])
