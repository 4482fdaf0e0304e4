"""The chain recursion of the free-base planar arm (paper Sec 3.2, ref [22]): the one
pass over the links that the plant, its observation and the controllers' model terms
are all computed from.

The forward recursion carries positions, velocities and accelerations from the base
out to the end-effector; the backward recursion carries forces and moments from the
tip back to the base. Both are written over plain floats: with 2 to 6 links each numpy
call would cost more than its arithmetic (docs/model.md). An independent formulation
(Jacobians of every body, H as a sum over bodies) lives in the tests as their oracle.

The inverse dynamics returns the generalized forces Q = (F_x, F_z, M_pitch about
the base CoG, tau_1..tau_n) that produce a given motion, the right-hand side of
Eq 5 with the end-effector force moved to the left:

    H(xi) xi_ddot + c(xi, xi_dot) + g(xi) - [J_b J]^T F_e = Q.

Conventions (docs/conventions.md): the x-z plane, z up; an angle a is the direction
(cos a, sin a); joint angles are relative, link i points along pitch + q_1 + ... + q_i;
joint 1 sits at r_B + R(pitch) (x_o, z_o). Units: SI; angular quantities are scalars
positive from +x toward +z.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from uam_sim.params import UamParams
from uam_sim.vectors import Vector

Point = tuple[float, float]
ZERO3 = (0.0, 0.0, 0.0)


@dataclasses.dataclass(slots=True)
class ChainMotion:
    """Positions, velocities and accelerations of every body of one state, as floats."""

    base: Point                        # r_B [m]
    base_twist: tuple[float, float, float]
    base_acceleration: tuple[float, float, float]
    angles: list[float]                # absolute link angles theta_i [rad]
    rates: list[float]                 # absolute angular rates omega_i [rad/s]
    accelerations: list[float]         # absolute angular accelerations [rad/s^2]
    joints: list[Point]                # joint 1..n, then the end-effector [m]
    joint_velocities: list[Point]      # (n+1)
    joint_accelerations: list[Point]   # (n+1)
    cogs: list[Point]                  # link CoGs (n) [m]
    cog_velocities: list[Point]
    cog_accelerations: list[Point]

    @property
    def ee(self) -> Point:
        return self.joints[-1]


def cross(a: Vector, b: Vector) -> float:
    """Planar cross product a_x b_z - a_z b_x (positive from +x toward +z)."""
    return float(a[0]) * float(b[1]) - float(a[1]) * float(b[0])


def forward_recursion(params: UamParams, base_pose: Vector, base_twist: Vector,
                      base_acceleration: Vector, q: Vector, dq: Vector,
                      ddq: Vector) -> ChainMotion:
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
    motion = ChainMotion((x, z), (vx, vz, w), (ax, az, dw), [], [], [], [p], [v], [a], [], [], [])
    arm = params.arm
    for i in range(arm.n):
        angle += float(q[i])
        w += float(dq[i])
        dw += float(ddq[i])
        c, s = math.cos(angle), math.sin(angle)
        u_dot = (-w * s, w * c)
        u_ddot = (-dw * s - w * w * c, dw * c - w * w * s)
        d, length = arm.com_distances[i], arm.lengths[i]
        motion.cogs.append((p[0] + d * c, p[1] + d * s))
        motion.cog_velocities.append((v[0] + d * u_dot[0], v[1] + d * u_dot[1]))
        motion.cog_accelerations.append((a[0] + d * u_ddot[0], a[1] + d * u_ddot[1]))
        p = (p[0] + length * c, p[1] + length * s)
        v = (v[0] + length * u_dot[0], v[1] + length * u_dot[1])
        a = (a[0] + length * u_ddot[0], a[1] + length * u_ddot[1])
        motion.angles.append(angle)
        motion.rates.append(w)
        motion.accelerations.append(dw)
        motion.joints.append(p)
        motion.joint_velocities.append(v)
        motion.joint_accelerations.append(a)
    return motion


def positions(params: UamParams, base_pose: Vector, q: Vector) -> ChainMotion:
    """The chain at rest in the configuration (base_pose, q): its positions (Fig 3)."""
    n = params.arm.n
    return forward_recursion(params, base_pose, ZERO3, ZERO3, q, (0.0,) * n, (0.0,) * n)


def generalized_forces(params: UamParams, motion: ChainMotion, ee_force: Vector | None = None,
                       gravity: bool = True) -> list[float]:
    """Q (3+n) that produces `motion`, by the inward recursion.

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
    joints, cogs, cog_a, accels = motion.joints, motion.cogs, motion.cog_accelerations, motion.accelerations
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
    bx, bz = motion.base
    ax, az, dw = motion.base_acceleration
    lever_x, lever_z = joints[0][0] - bx, joints[0][1] - bz
    return [uav.mass * ax + fx, uav.mass * (az + g) + fz, uav.inertia * dw + taus[0] + lever_x * fz - lever_z * fx,
            *taus]


def inverse_dynamics(params: UamParams, motion: ChainMotion, ee_force: Vector | None = None,
                     gravity: bool = True) -> np.ndarray:
    """Q (3+n) that produces `motion` (generalized_forces as an array)."""
    return np.array(generalized_forces(params, motion, ee_force, gravity))


def composite_base(params: UamParams, motion: ChainMotion) -> tuple[float, float, float]:
    """The whole system as one rigid body about the base CoG, the H_b of Eq 5:

        H_b = [[M, 0, k_x], [0, M, k_z], [k_x, k_z, I]],  (k_x, k_z) = M perp(r_G - r_B),
        I = I_B + sum I_i + m_i |c_i - r_B|^2;

    returns (k_x, k_z, I)."""
    arm = params.arm
    bx, bz = motion.base
    first_x = first_z = 0.0
    inertia = params.uav.inertia
    for (cx, cz), m, inertia_i in zip(motion.cogs, arm.masses, arm.inertias):
        rx, rz = cx - bx, cz - bz
        first_x += m * rx
        first_z += m * rz
        inertia += inertia_i + m * (rx * rx + rz * rz)
    return -first_z, first_x, inertia


def system_cog(params: UamParams, motion: ChainMotion) -> Point:
    """Whole-system CoG r_G [m]."""
    mass = params.uav.mass
    x, z = mass * motion.base[0], mass * motion.base[1]
    for (cx, cz), m in zip(motion.cogs, params.arm.masses):
        x += m * cx
        z += m * cz
    return x / params.total_mass, z / params.total_mass


def momentum_of(params: UamParams, motion: ChainMotion) -> np.ndarray:
    """(p_x, p_z, K about the base CoG) summed over the bodies:
    p = sum m v, K_B = sum m (c - r_B) x v + I w (the definition behind Eq 6)."""
    arm, uav = params.arm, params.uav
    bx, bz = motion.base
    vx, vz, w = motion.base_twist
    px, pz, k = uav.mass * vx, uav.mass * vz, uav.inertia * w
    for (cx, cz), (cvx, cvz), rate, m, inertia in zip(motion.cogs, motion.cog_velocities, motion.rates,
                                                      arm.masses, arm.inertias):
        px += m * cvx
        pz += m * cvz
        k += m * ((cx - bx) * cvz - (cz - bz) * cvx) + inertia * rate
    return np.array([px, pz, k])


def zero_acceleration_terms(params: UamParams, base_pose: Vector, base_twist: Vector,
                            q: Vector, dq: Vector) -> tuple[np.ndarray, np.ndarray]:
    """(x_e_ddot_0, h_dot_0) of Eqs 27 and 28, from the forward recursion at zero acceleration.

    x_e_ddot_0 = J_b_dot x_b_dot + J_dot q_dot (2,) [m/s^2];
    h_dot_0 = H_b_dot x_b_dot + H_bm_dot q_dot (3,): rate of (p_x, p_z, K about the
    base CoG) when xi_ddot = 0, K_dot = sum m_i [(v_i - v_B) x v_i + (c_i - r_B) x a_i].
    """
    n = params.arm.n
    motion = forward_recursion(params, base_pose, base_twist, ZERO3, q, dq, (0.0,) * n)
    bx, bz = motion.base
    vbx, vbz = float(base_twist[0]), float(base_twist[1])
    px = pz = k = 0.0
    for m, (cx, cz), (vx, vz), (ax, az) in zip(params.arm.masses, motion.cogs, motion.cog_velocities,
                                               motion.cog_accelerations):
        px += m * ax
        pz += m * az
        k += m * ((vx - vbx) * vz - (vz - vbz) * vx + (cx - bx) * az - (cz - bz) * ax)
    return np.array(motion.joint_accelerations[-1]), np.array([px, pz, k])
