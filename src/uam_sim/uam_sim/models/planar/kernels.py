"""The model's arithmetic, compiled: the chain recursion (paper Sec 3.2) and what the plant
and the controllers build on it, in scalar form for numba (`cache=True`: compiled once
per machine, then loaded from __pycache__).

Every equation is here once. The typed entry points are newton_euler.py (the recursion),
plant.py (the step and the observation) and snapshot.py (the CLIK's model terms); the
derivations are in their docstrings and docs/model.md. Parameters: `base` =
(m_B, I_B, x_o, z_o, g, M), `links` = one row (m_i, I_i, l_i, a_i) per link. A state
vector y = (x, z, pitch, q_1..q_n, vx, vz, pitch_rate, dq_1..dq_n).
"""

from __future__ import annotations

import math

import numba
import numpy as np

jit = numba.njit(cache=True)


@jit
def forward(base, links, pose, twist, acc, q, dq, ddq):
    """Outward recursion from the base CoG: for a point at r from a pivot on a body turning
    at rate w with acceleration dw, v = v_pivot + w perp(r), a = a_pivot + dw perp(r) - w^2 r.
    Joint i+1 is at p_i + l_i u_i, CoG i at p_i + a_i u_i. Returns (angles, rates,
    accelerations, joints, joint velocities, joint accelerations, cogs, cog velocities,
    cog accelerations); joint arrays hold joints 1..n and then the end-effector."""
    n = links.shape[0]
    angles, rates, accels = np.empty(n), np.empty(n), np.empty(n)
    joints, joint_v, joint_a = np.empty((n + 1, 2)), np.empty((n + 1, 2)), np.empty((n + 1, 2))
    cogs, cog_v, cog_a = np.empty((n, 2)), np.empty((n, 2)), np.empty((n, 2))
    angle, w, dw = pose[2], twist[2], acc[2]
    c, s = math.cos(angle), math.sin(angle)
    x_o, z_o = base[2], base[3]
    ox, oz = c * x_o - s * z_o, s * x_o + c * z_o
    px, pz = pose[0] + ox, pose[1] + oz
    vx, vz = twist[0] - w * oz, twist[1] + w * ox
    ax, az = acc[0] - dw * oz - w * w * ox, acc[1] + dw * ox - w * w * oz
    joints[0, 0], joints[0, 1] = px, pz
    joint_v[0, 0], joint_v[0, 1] = vx, vz
    joint_a[0, 0], joint_a[0, 1] = ax, az
    for i in range(n):
        angle += q[i]
        w += dq[i]
        dw += ddq[i]
        c, s = math.cos(angle), math.sin(angle)
        udx, udz = -w * s, w * c
        uddx, uddz = -dw * s - w * w * c, dw * c - w * w * s
        d, length = links[i, 3], links[i, 2]
        cogs[i, 0], cogs[i, 1] = px + d * c, pz + d * s
        cog_v[i, 0], cog_v[i, 1] = vx + d * udx, vz + d * udz
        cog_a[i, 0], cog_a[i, 1] = ax + d * uddx, az + d * uddz
        px, pz = px + length * c, pz + length * s
        vx, vz = vx + length * udx, vz + length * udz
        ax, az = ax + length * uddx, az + length * uddz
        angles[i], rates[i], accels[i] = angle, w, dw
        joints[i + 1, 0], joints[i + 1, 1] = px, pz
        joint_v[i + 1, 0], joint_v[i + 1, 1] = vx, vz
        joint_a[i + 1, 0], joint_a[i + 1, 1] = ax, az
    return angles, rates, accels, joints, joint_v, joint_a, cogs, cog_v, cog_a


@jit
def generalized_forces(base, links, base_xz, base_acc, joints, cogs, cog_a, accels, fe_x, fe_z, g):
    """Q (3+n) by the inward recursion. Link i needs the net force F_i = m_i (a_ci - g) and
    moment I_i dw_i; with f_i the force link i-1 exerts on link i at joint i and tau_i the
    motor torque there, from the tip (f_{n+1} = -F_e, tau_{n+1} = 0):
        f_i = F_i + f_{i+1}
        tau_i = I_i dw_i + tau_{i+1} + (c_i - p_i) x F_i + (p_{i+1} - p_i) x f_{i+1}
    and the base needs Q_xz = m_B (a_B - g) + f_1, Q_pitch = I_B dw_B + tau_1 + (p_1 - r_B) x f_1."""
    n = links.shape[0]
    out = np.empty(3 + n)
    fx, fz = -fe_x, -fe_z
    torque = 0.0
    for i in range(n - 1, -1, -1):
        px, pz = joints[i, 0], joints[i, 1]
        nx, nz = joints[i + 1, 0], joints[i + 1, 1]
        cx, cz = cogs[i, 0], cogs[i, 1]
        m = links[i, 0]
        link_x, link_z = m * cog_a[i, 0], m * (cog_a[i, 1] + g)
        torque += (links[i, 1] * accels[i] + (cx - px) * link_z - (cz - pz) * link_x
                   + (nx - px) * fz - (nz - pz) * fx)
        fx, fz = fx + link_x, fz + link_z
        out[3 + i] = torque
    lever_x, lever_z = joints[0, 0] - base_xz[0], joints[0, 1] - base_xz[1]
    out[0] = base[0] * base_acc[0] + fx
    out[1] = base[0] * (base_acc[1] + g) + fz
    out[2] = base[1] * base_acc[2] + out[3] + lever_x * fz - lever_z * fx
    return out


@jit
def composite_base(base, links, base_xz, cogs):
    """H_b = [[M, 0, k_x], [0, M, k_z], [k_x, k_z, I]] of Eq 5, (k_x, k_z) = M perp(r_G - r_B),
    I = I_B + sum I_i + m_i |c_i - r_B|^2; returns (k_x, k_z, I)."""
    first_x = first_z = 0.0
    inertia = base[1]
    for i in range(links.shape[0]):
        rx, rz = cogs[i, 0] - base_xz[0], cogs[i, 1] - base_xz[1]
        m = links[i, 0]
        first_x += m * rx
        first_z += m * rz
        inertia += links[i, 1] + m * (rx * rx + rz * rz)
    return -first_z, first_x, inertia


@jit
def system_cog(base, links, base_xz, cogs):
    """Whole-system CoG r_G [m]."""
    x, z = base[0] * base_xz[0], base[0] * base_xz[1]
    for i in range(links.shape[0]):
        x += links[i, 0] * cogs[i, 0]
        z += links[i, 0] * cogs[i, 1]
    return x / base[5], z / base[5]


@jit
def momentum(base, links, base_xz, twist, cogs, cog_v, rates):
    """(p_x, p_z, K_B): p = sum m v, K_B = sum m (c - r_B) x v + I w (the definition behind Eq 6)."""
    px, pz, k = base[0] * twist[0], base[0] * twist[1], base[1] * twist[2]
    for i in range(links.shape[0]):
        m = links[i, 0]
        px += m * cog_v[i, 0]
        pz += m * cog_v[i, 1]
        k += m * ((cogs[i, 0] - base_xz[0]) * cog_v[i, 1] - (cogs[i, 1] - base_xz[1]) * cog_v[i, 0]) \
            + links[i, 1] * rates[i]
    return np.array([px, pz, k])


@jit
def zero_acceleration_terms(base, links, pose, twist, q, dq):
    """(x_e_ddot_0, h_dot_0) of Eqs 27 and 28 from the forward recursion at zero acceleration:
    x_e_ddot_0 = J_b_dot x_b_dot + J_dot q_dot; h_dot_0 = H_b_dot x_b_dot + H_bm_dot q_dot, the
    rate of (p, K about the base CoG) when xi_ddot = 0, K_dot = sum m_i [(v_i - v_B) x v_i + (c_i - r_B) x a_i]."""
    n = links.shape[0]
    _, _, _, _, _, joint_a, cogs, cog_v, cog_a = forward(base, links, pose, twist, np.zeros(3), q, dq, np.zeros(n))
    px = pz = k = 0.0
    for i in range(n):
        m = links[i, 0]
        vx, vz, ax, az = cog_v[i, 0], cog_v[i, 1], cog_a[i, 0], cog_a[i, 1]
        px += m * ax
        pz += m * az
        k += m * ((vx - twist[0]) * vz - (vz - twist[1]) * vx + (cogs[i, 0] - pose[0]) * az
                  - (cogs[i, 1] - pose[1]) * ax)
    return joint_a[n].copy(), np.array([px, pz, k])


@jit
def base_acceleration(base, links, pose, q, twist, dq, u1, u2, ddq, wind_x, wind_z, ee_x, ee_z):
    """x_b_ddot from the first block row of Eq 5 (_base_row)."""
    return _base_row(base, links, np.concatenate((pose, q, twist, dq)), u1, u2, ddq, wind_x, wind_z, ee_x, ee_z)


@jit
def _base_row(base, links, y, u1, u2, ddq, wind_x, wind_z, ee_x, ee_z):
    """x_b_ddot from the first block row of Eq 5, for the state vector y. The base rows of the inverse dynamics of
    the links moved with q_ddot while the base is held (x_b_ddot = 0) are
    H_bm q_ddot + c_b + g_b - J_b^T F_e; H_b (the composite body) is solved in closed form,
    the rotation first from the moment about the system CoG, then the translation."""
    n = links.shape[0]
    pose, q, twist, dq = y[:3], y[3:3 + n], y[3 + n:6 + n], y[6 + n:]
    _, _, accels, joints, _, _, cogs, _, cog_a = forward(base, links, pose, twist, np.zeros(3), q, dq, ddq)
    held = generalized_forces(base, links, pose[:2], np.zeros(3), joints, cogs, cog_a, accels, ee_x, ee_z, base[4])
    kx, kz, inertia = composite_base(base, links, pose[:2], cogs)
    rhs_x = -u1 * math.sin(pose[2]) + wind_x - held[0]
    rhs_z = u1 * math.cos(pose[2]) + wind_z - held[1]
    rhs_m = u2 - held[2]
    total = base[5]
    angular = (rhs_m - (kx * rhs_x + kz * rhs_z) / total) / (inertia - (kx * kx + kz * kz) / total)
    return (rhs_x - kx * angular) / total, (rhs_z - kz * angular) / total, angular


@jit
def _derivative(base, links, y, u1, u2, ddq, wind_x, wind_z, ee_x, ee_z):
    n = links.shape[0]
    out = np.empty(6 + 2 * n)
    out[:3 + n] = y[3 + n:]
    out[3 + n:6 + n] = _base_row(base, links, y, u1, u2, ddq, wind_x, wind_z, ee_x, ee_z)
    out[6 + n:] = ddq
    return out


@jit
def rk4_step(base, links, pose, q, twist, dq, u1, u2, ddq, wind_x, wind_z, ee_x, ee_z, dt):
    """Classical 4th-order Runge-Kutta over dt with every input held (zero-order hold);
    returns the state vector y at the end of the step."""
    y = np.concatenate((pose, q, twist, dq))
    k1 = _derivative(base, links, y, u1, u2, ddq, wind_x, wind_z, ee_x, ee_z)
    k2 = _derivative(base, links, y + 0.5 * dt * k1, u1, u2, ddq, wind_x, wind_z, ee_x, ee_z)
    k3 = _derivative(base, links, y + 0.5 * dt * k2, u1, u2, ddq, wind_x, wind_z, ee_x, ee_z)
    k4 = _derivative(base, links, y + dt * k3, u1, u2, ddq, wind_x, wind_z, ee_x, ee_z)
    return y + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


@jit
def observe(base, links, pose, q, twist, dq, u1, u2, ddq, wind_x, wind_z, ee_x, ee_z):
    """(base acceleration, joint torques, end-effector, its velocity, system CoG, momentum)
    of the state while these inputs act on it."""
    n = links.shape[0]
    acc = np.array(base_acceleration(base, links, pose, q, twist, dq, u1, u2, ddq, wind_x, wind_z, ee_x, ee_z))
    _, rates, accels, joints, joint_v, _, cogs, cog_v, cog_a = forward(base, links, pose, twist, acc, q, dq, ddq)
    tau = generalized_forces(base, links, pose[:2], acc, joints, cogs, cog_a, accels, ee_x, ee_z, base[4])[3:]
    cog = system_cog(base, links, pose[:2], cogs)
    return (acc, tau, joints[n].copy(), joint_v[n].copy(), np.array([cog[0], cog[1]]),
            momentum(base, links, pose[:2], twist, cogs, cog_v, rates))


@jit
def torque_map(base, links, pose, q, twist, dq, u1, u2, ddq, wind_x, wind_z, ee_x, ee_z):
    """(A, b) with the joint torques tau = A q_ddot + b of the state under these inputs: affine,
    since the base acceleration of Eq 5 is (`ddq` is not used; the argument list is observe's)."""
    n = links.shape[0]
    unit = np.zeros(n)
    b = observe(base, links, pose, q, twist, dq, u1, u2, unit, wind_x, wind_z, ee_x, ee_z)[1]
    a = np.empty((n, n))
    for j in range(n):
        unit[:] = 0.0
        unit[j] = 1.0
        a[:, j] = observe(base, links, pose, q, twist, dq, u1, u2, unit, wind_x, wind_z, ee_x, ee_z)[1] - b
    return a, b


@jit
def snapshot(base, links, pose, q):
    """(ee, J_b, J, H_b, H_bm, cogs) of a configuration (paper Eqs 3, 5, 6):
    J_b = [I | perp(p_e - r_B)], J column j = perp(p_e - p_j),
    H_bm column j = (perp(sum_{i>=j} m_i (c_i - p_j)), sum_{i>=j} I_i + m_i (c_i - r_B).(c_i - p_j)),
    by suffix sums over links i >= j of the mass, the first moment sum m c, and the pieces of
    sum m (c - r_B).(c - p_j) = sum m (c - r_B).c - p_j . sum m (c - r_B)."""
    n = links.shape[0]
    zero = np.zeros(n)
    _, _, _, joints, _, _, cogs, _, _ = forward(base, links, pose, np.zeros(3), np.zeros(3), q, zero, zero)
    bx, bz = pose[0], pose[1]
    ex, ez = joints[n, 0], joints[n, 1]
    kx, kz, inertia = composite_base(base, links, pose[:2], cogs)
    hbm, jm = np.empty((3, n)), np.empty((2, n))
    mass = mom_x = mom_z = rel_x = rel_z = rel_c = rot = 0.0
    for j in range(n - 1, -1, -1):
        m = links[j, 0]
        cx, cz = cogs[j, 0], cogs[j, 1]
        rx, rz = cx - bx, cz - bz
        mass += m
        mom_x += m * cx
        mom_z += m * cz
        rel_x += m * rx
        rel_z += m * rz
        rel_c += m * (rx * cx + rz * cz)
        rot += links[j, 1]
        jx, jz = joints[j, 0], joints[j, 1]
        hbm[0, j] = -(mom_z - mass * jz)
        hbm[1, j] = mom_x - mass * jx
        hbm[2, j] = rot + rel_c - (jx * rel_x + jz * rel_z)
        jm[0, j] = -(ez - jz)
        jm[1, j] = ex - jx
    total = base[5]
    hb = np.array([[total, 0.0, kx], [0.0, total, kz], [kx, kz, inertia]])
    jb = np.array([[1.0, 0.0, -(ez - bz)], [0.0, 1.0, ex - bx]])
    return np.array([ex, ez]), jb, jm, hb, hbm, cogs
