"""The spatial plant's arithmetic, compiled (numba, `cache=True`): the floating base and its serial
arm as recursions over the flat arrays of SpatialChain (chain.py); the equations are in
docs/spatial_model.md, the typed entry points in model.py.

Conventions. World frame z up, gravity (0, 0, -g). Base pose (p, quat): p the base CoG in the world,
quat = (w, x, y, z) the unit quaternion of R, which maps base axes to world axes. Base twist
(v, omega_b): v = dp/dt in world axes, omega_b the angular velocity in base axes. Every quantity
inside the recursions is in world axes: omega_w = R omega_b, and its rate alpha_w = R d(omega_b)/dt
(R_dot omega_b = R [omega_b]x omega_b = 0). Generalized forces dual to (v, omega_b, q_dot): the force
in world axes, R^T times the moment about the base CoG, the joint torques.

The workspace (`workspace`): `rot` (n+1, 3, 3) the bodies' rotations (0 the base), `inertia` (n+1, 3, 3)
their inertias about their CoGs in world axes, `vec` (SLOTS, n+1, 3) their vectors by the slot
constants below, `tmp` (TMP, 3) scratch vectors, `held` (6+n) and a 3x3; a step allocates it once and
its stages reuse it: the functions of the stages (positions to base_acceleration) allocate nothing.
"""

from __future__ import annotations

import math

import numba
import numpy as np

jit = numba.njit(cache=True)

ORIGIN, COG, AXIS, OMEGA, VELOCITY, ALPHA, ACCELERATION = range(7)
SLOTS = 7
TMP = 16
PRISMATIC = 1


@jit
def workspace(n):
    """(rot, inertia, vec, tmp, held (6+n), I_G (3, 3)) for n joints (the module docstring)."""
    return (np.empty((n + 1, 3, 3)), np.empty((n + 1, 3, 3)), np.zeros((SLOTS, n + 1, 3)), np.empty((TMP, 3)),
            np.empty(6 + n), np.empty((3, 3)))


@jit
def cross(a, b, out):
    x = a[1] * b[2] - a[2] * b[1]
    y = a[2] * b[0] - a[0] * b[2]
    z = a[0] * b[1] - a[1] * b[0]
    out[0], out[1], out[2] = x, y, z


@jit
def dot3(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@jit
def add_parallel_axis(inertia, mass, r):
    """inertia += mass ([r]x^T [r]x): a point mass at r from the reference point."""
    rr = dot3(r, r)
    for j in range(3):
        for k in range(3):
            inertia[j, k] += mass * ((rr if j == k else 0.0) - r[j] * r[k])


@jit
def matvec(m, x, out):
    a = m[0, 0] * x[0] + m[0, 1] * x[1] + m[0, 2] * x[2]
    b = m[1, 0] * x[0] + m[1, 1] * x[1] + m[1, 2] * x[2]
    c = m[2, 0] * x[0] + m[2, 1] * x[1] + m[2, 2] * x[2]
    out[0], out[1], out[2] = a, b, c


@jit
def tmatvec(m, x, out):
    """out = m^T x."""
    matvec(m.T, x, out)


@jit
def quaternion_matrix(quat, out):
    """R of the unit quaternion (w, x, y, z)."""
    w, x, y, z = quat[0], quat[1], quat[2], quat[3]
    out[0, 0], out[0, 1], out[0, 2] = 1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y)
    out[1, 0], out[1, 1], out[1, 2] = 2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x)
    out[2, 0], out[2, 1], out[2, 2] = 2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y)


@jit
def exp_product(quat, theta, out):
    """out = quat (x) Exp(theta): the attitude turned by the rotation vector theta in base axes."""
    angle = math.sqrt(theta[0] * theta[0] + theta[1] * theta[1] + theta[2] * theta[2])
    if angle < 1e-4:   # sin(a/2)/a and cos(a/2) by their series, exact to double precision here
        a2 = angle * angle
        s, c = 0.5 - a2 / 48.0 + a2 * a2 / 3840.0, 1.0 - a2 / 8.0 + a2 * a2 / 384.0
    else:
        s, c = math.sin(0.5 * angle) / angle, math.cos(0.5 * angle)
    bx, by, bz = s * theta[0], s * theta[1], s * theta[2]
    w, x, y, z = quat[0], quat[1], quat[2], quat[3]
    out[0] = w * c - x * bx - y * by - z * bz
    out[1] = w * bx + x * c + y * bz - z * by
    out[2] = w * by - x * bz + y * c + z * bx
    out[3] = w * bz + x * by - y * bx + z * c


@jit
def dexp_inverse(theta, omega, out):
    """d(theta)/dt for R = R_0 Exp(theta) turning at omega (base axes, R^T R_dot = [omega]x): the inverse
    of SO(3)'s right Jacobian, omega + theta x omega / 2 + c(|theta|) theta x (theta x omega),
    c = (1 - (a/2) cot(a/2)) / a^2."""
    a2 = theta[0] * theta[0] + theta[1] * theta[1] + theta[2] * theta[2]
    if a2 < 1e-4:
        c = 1.0 / 12.0 + a2 / 720.0 + a2 * a2 / 30240.0
    else:
        a = math.sqrt(a2)
        c = (1.0 - 0.5 * a / math.tan(0.5 * a)) / a2
    a, b, d = theta[0], theta[1], theta[2]
    tx, ty, tz = b * omega[2] - d * omega[1], d * omega[0] - a * omega[2], a * omega[1] - b * omega[0]
    out[0] = omega[0] + 0.5 * tx + c * (b * tz - d * ty)
    out[1] = omega[1] + 0.5 * ty + c * (d * tx - a * tz)
    out[2] = omega[2] + 0.5 * tz + c * (a * ty - b * tx)


@jit
def joint_rotation(axis, angle, placement, out):
    """out = placement Rot(axis, angle) (Rodrigues)."""
    s, c = math.sin(angle), math.cos(angle)
    v = 1.0 - c
    x, y, z = axis[0], axis[1], axis[2]
    r00, r01, r02 = c + v * x * x, v * x * y - s * z, v * x * z + s * y
    r10, r11, r12 = v * x * y + s * z, c + v * y * y, v * y * z - s * x
    r20, r21, r22 = v * x * z - s * y, v * y * z + s * x, c + v * z * z
    for i in range(3):
        a, b, d = placement[i, 0], placement[i, 1], placement[i, 2]
        out[i, 0] = a * r00 + b * r10 + d * r20
        out[i, 1] = a * r01 + b * r11 + d * r21
        out[i, 2] = a * r02 + b * r12 + d * r22


@jit
def world_inertia(rotation, local, out):
    """out = R I R^T."""
    for j in range(3):
        for k in range(j, 3):
            total = 0.0
            for a in range(3):
                row = rotation[j, 0] * local[0, a] + rotation[j, 1] * local[1, a] + rotation[j, 2] * local[2, a]
                total += row * rotation[k, a]
            out[j, k] = total
            out[k, j] = total


@jit
def positions(chain, p, quat, q, rot, inertia, vec, tmp):
    """Every body's rotation, world inertia, frame origin and CoG, every joint's axis (world)."""
    n = q.shape[0]
    quaternion_matrix(quat, rot[0])
    world_inertia(rot[0], chain.base_inertia, inertia[0])
    for k in range(3):
        vec[ORIGIN, 0, k] = p[k]
        vec[COG, 0, k] = p[k]
    offset = tmp[0]
    for i in range(n):
        parent, placement, placed = rot[i], chain.placement_rot[i], rot[i + 1]
        for r in range(3):
            for c in range(3):
                placed[r, c] = (parent[r, 0] * placement[0, c] + parent[r, 1] * placement[1, c]
                                + parent[r, 2] * placement[2, c])
        matvec(parent, chain.placement_pos[i], offset)
        axis, origin = vec[AXIS, i + 1], vec[ORIGIN, i + 1]
        matvec(placed, chain.axes[i], axis)
        slide = q[i] if chain.kinds[i] == PRISMATIC else 0.0
        for k in range(3):
            origin[k] = vec[ORIGIN, i, k] + offset[k] + slide * axis[k]
        if chain.kinds[i] != PRISMATIC:
            joint_rotation(chain.axes[i], q[i], placed, placed)
        world_inertia(placed, chain.inertias[i], inertia[i + 1])
        matvec(placed, chain.cogs[i], offset)
        for k in range(3):
            vec[COG, i + 1, k] = origin[k] + offset[k]


@jit
def motion(chain, v, omega_b, acc, alpha_w, dq, ddq, rot, vec, tmp):
    """Angular velocities and accelerations, the frame origins' velocities and accelerations (world),
    outward from the base, after `positions`; `acc`, `alpha_w` the base's (world)."""
    n = dq.shape[0]
    matvec(rot[0], omega_b, vec[OMEGA, 0])
    for k in range(3):
        vec[VELOCITY, 0, k] = v[k]
        vec[ALPHA, 0, k] = alpha_w[k]
        vec[ACCELERATION, 0, k] = acc[k]
    r, wr, wwr, ar, wa = tmp[0], tmp[1], tmp[2], tmp[3], tmp[4]
    for i in range(n):
        w, alpha, axis = vec[OMEGA, i], vec[ALPHA, i], vec[AXIS, i + 1]
        for k in range(3):
            r[k] = vec[ORIGIN, i + 1, k] - vec[ORIGIN, i, k]
        cross(w, r, wr)
        cross(w, wr, wwr)
        cross(alpha, r, ar)
        cross(w, axis, wa)
        rate, accel = dq[i], ddq[i]
        prismatic = chain.kinds[i] == PRISMATIC
        for k in range(3):
            velocity = vec[VELOCITY, i, k] + wr[k]
            acceleration = vec[ACCELERATION, i, k] + wwr[k] + ar[k]
            if prismatic:
                velocity += rate * axis[k]
                acceleration += 2.0 * rate * wa[k] + accel * axis[k]
                vec[OMEGA, i + 1, k] = w[k]
                vec[ALPHA, i + 1, k] = alpha[k]
            else:
                vec[OMEGA, i + 1, k] = w[k] + rate * axis[k]
                vec[ALPHA, i + 1, k] = alpha[k] + rate * wa[k] + accel * axis[k]
            vec[VELOCITY, i + 1, k] = velocity
            vec[ACCELERATION, i + 1, k] = acceleration


@jit
def body_mass(chain, body):
    return chain.base[0] if body == 0 else chain.masses[body - 1]


@jit
def point_acceleration(vec, body, point, tmp, out):
    """The acceleration of `point` (world) fixed in `body`, after `motion` (tmp[5:7] scratch)."""
    r, t = tmp[5], tmp[6]
    for k in range(3):
        r[k] = point[k] - vec[ORIGIN, body, k]
    cross(vec[OMEGA, body], r, t)
    cross(vec[OMEGA, body], t, out)
    cross(vec[ALPHA, body], r, t)
    for k in range(3):
        out[k] += t[k] + vec[ACCELERATION, body, k]


@jit
def point_velocity(vec, body, point, out):
    r = np.empty(3)
    r[:] = point - vec[ORIGIN, body]
    cross(vec[OMEGA, body], r, out)
    out += vec[VELOCITY, body]


@jit
def end_effector(chain, rot, vec, out):
    n = rot.shape[0] - 1
    matvec(rot[n], chain.ee, out)
    for k in range(3):
        out[k] += vec[ORIGIN, n, k]


@jit
def inverse_dynamics(chain, rot, inertia, vec, tmp, gravity, ee_force, out):
    """The recursive Newton-Euler inward pass, after `motion`: out = (the force on the base (world),
    the moment about the base CoG (world), the joint torques) that produce the motion under gravity
    and the force `ee_force` (world) on the end-effector. With F_i, N_i what body i-1 exerts on body i
    at (about) its frame origin:
        F_i = m_i (a_ci - g) + F_{i+1},
        N_i = I_i alpha_i + w_i x I_i w_i + (c_i - o_i) x m_i (a_ci - g) + N_{i+1} + (o_{i+1} - o_i) x F_{i+1},
    from the tip F_{n+1} = -F_e at the end-effector."""
    n = rot.shape[0] - 1
    tip, f, m, t, iw = tmp[0], tmp[1], tmp[2], tmp[3], tmp[4]
    end_effector(chain, rot, vec, tip)
    for k in range(3):
        f[k] = -ee_force[k]
        m[k] = 0.0
    for body in range(n, -1, -1):
        origin, cog = vec[ORIGIN, body], vec[COG, body]
        lever = tmp[7]
        for k in range(3):
            lever[k] = tip[k] - origin[k]
        cross(lever, f, t)
        for k in range(3):
            m[k] += t[k]
        mass = body_mass(chain, body)
        point_acceleration(vec, body, cog, tmp, t)
        t[2] += gravity
        for k in range(3):
            t[k] *= mass                       # m (a_c - g)
            f[k] += t[k]
            lever[k] = cog[k] - origin[k]
        cross(lever, t, t)
        matvec(inertia[body], vec[ALPHA, body], lever)
        matvec(inertia[body], vec[OMEGA, body], iw)
        for k in range(3):
            m[k] += t[k] + lever[k]
        cross(vec[OMEGA, body], iw, t)
        for k in range(3):
            m[k] += t[k]
            tip[k] = origin[k]
        if body > 0:
            axis = vec[AXIS, body]
            out[5 + body] = dot3(axis, f) if chain.kinds[body - 1] == PRISMATIC else dot3(axis, m)
    for k in range(3):
        out[k] = f[k]
        out[3 + k] = m[k]


@jit
def composite(chain, inertia, vec, s, out):
    """The whole system as one rigid body: fills s = sum m_i (c_i - p_B) and `out` with I_G (world)
    about the system CoG G = p_B + s / M; returns M."""
    n = vec.shape[1] - 1
    total = chain.base[2]
    for k in range(3):
        s[k] = 0.0
    for body in range(1, n + 1):
        for k in range(3):
            s[k] += chain.masses[body - 1] * (vec[COG, body, k] - vec[COG, 0, k])
    out[:, :] = 0.0
    for body in range(n + 1):
        mass = body_mass(chain, body)
        rx, ry, rz = (vec[COG, body, 0] - vec[COG, 0, 0] - s[0] / total, vec[COG, body, 1] - vec[COG, 0, 1]
                      - s[1] / total, vec[COG, body, 2] - vec[COG, 0, 2] - s[2] / total)
        rr = rx * rx + ry * ry + rz * rz
        out[0, 0] += inertia[body, 0, 0] + mass * (rr - rx * rx)
        out[1, 1] += inertia[body, 1, 1] + mass * (rr - ry * ry)
        out[2, 2] += inertia[body, 2, 2] + mass * (rr - rz * rz)
        out[0, 1] += inertia[body, 0, 1] - mass * rx * ry
        out[0, 2] += inertia[body, 0, 2] - mass * rx * rz
        out[1, 2] += inertia[body, 1, 2] - mass * ry * rz
    out[1, 0], out[2, 0], out[2, 1] = out[0, 1], out[0, 2], out[1, 2]
    return total


@jit
def solve3(a, b, out):
    """out = a^-1 b for a symmetric positive definite 3x3 a (Cholesky)."""
    l00 = math.sqrt(a[0, 0])
    l10 = a[1, 0] / l00
    l20 = a[2, 0] / l00
    l11 = math.sqrt(a[1, 1] - l10 * l10)
    l21 = (a[2, 1] - l20 * l10) / l11
    l22 = math.sqrt(a[2, 2] - l20 * l20 - l21 * l21)
    y0 = b[0] / l00
    y1 = (b[1] - l10 * y0) / l11
    y2 = (b[2] - l20 * y0 - l21 * y1) / l22
    out[2] = y2 / l22
    out[1] = (y1 - l21 * out[2]) / l11
    out[0] = (y0 - l10 * out[1] - l20 * out[2]) / l00


@jit
def base_acceleration(chain, p, quat, v, omega_b, q, dq, ddq, wrench, wind, ee_force, work, out):
    """(dv/dt, d(omega_b)/dt) into out (6): the base's row of the dynamics with the arm's q_ddot
    prescribed. The inverse dynamics of the arm moved by q_ddot with the base held (zero base
    acceleration) gives the base's share H_bm q_ddot + c_b + g_b - J_b^T F_e as (f_h, n_h); the
    composite body then obeys M u - s x alpha = f, s x u + I_B alpha = n (I_B about the base CoG),
    with f = R F_body + F_wind - f_h and n = R M_body - n_h; solved as alpha = I_G^-1 (n - s x f / M),
    u = (f + s x alpha) / M (I_G about the system CoG). `wrench` (6) is the rotors' force and moment
    about the base CoG in base axes, `wind` the force on the base CoG and `ee_force` (world)."""
    rot, inertia, vec, tmp, held, system = work
    zero, force, moment, t, alpha, s = tmp[8], tmp[9], tmp[10], tmp[11], tmp[12], tmp[13]
    zero[:] = 0.0
    positions(chain, p, quat, q, rot, inertia, vec, tmp)
    motion(chain, v, omega_b, zero, zero, dq, ddq, rot, vec, tmp)
    inverse_dynamics(chain, rot, inertia, vec, tmp, chain.base[1], ee_force, held)
    matvec(rot[0], wrench[0:3], force)
    matvec(rot[0], wrench[3:6], moment)
    total = composite(chain, inertia, vec, s, system)
    for k in range(3):
        force[k] += wind[k] - held[k]
        moment[k] -= held[3 + k]
    cross(s, force, t)
    for k in range(3):
        t[k] = moment[k] - t[k] / total
    solve3(system, t, alpha)
    cross(s, alpha, t)
    for k in range(3):
        out[k] = (force[k] + t[k]) / total
    tmatvec(rot[0], alpha, t)
    for k in range(3):
        out[3 + k] = t[k]


@jit
def rk4_step(chain, pose, twist, q, dq, wrench, ddq, wind, ee_force, dt):
    """Classical 4th-order Runge-Kutta over dt with every input held, the attitude on SO(3) by
    Runge-Kutta-Munthe-Kaas: R = R_0 Exp(theta), theta integrated from 0 with d(theta)/dt =
    J_r(theta)^-1 omega_b (dexp_inverse), the end quaternion re-normalized. Returns (pose 7, twist 6, q, dq)."""
    n = q.shape[0]
    work = workspace(n)
    # the stage state y = (p, theta, v, omega_b) (12) and (q, dq), and their rates k per stage
    # (the rates of stage -1, read by stage 0 with h = 0, are the zeros of the last row before it is written)
    y, rates, joints, joint_rates = np.empty(12), np.zeros((4, 12)), np.empty(2 * n), np.zeros((4, n))
    quat, acc = np.empty(4), np.empty(6)
    fractions = (0.0, 0.5, 0.5, 1.0)
    for stage in range(4):
        h = fractions[stage] * dt
        last = rates[stage - 1]
        for k in range(3):
            y[k] = pose[k] + h * last[k]
            y[3 + k] = h * last[3 + k]
            y[6 + k] = twist[k] + h * last[6 + k]
            y[9 + k] = twist[3 + k] + h * last[9 + k]
        for i in range(n):
            joints[i] = q[i] + h * joint_rates[stage - 1, i]
            joints[n + i] = dq[i] + h * ddq[i]
        exp_product(pose[3:7], y[3:6], quat)
        base_acceleration(chain, y[0:3], quat, y[6:9], y[9:12], joints[:n], joints[n:], ddq, wrench, wind, ee_force,
                          work, acc)
        k_stage = rates[stage]
        for k in range(3):
            k_stage[k] = y[6 + k]
            k_stage[6 + k] = acc[k]
            k_stage[9 + k] = acc[3 + k]
        dexp_inverse(y[3:6], y[9:12], k_stage[3:6])
        for i in range(n):
            joint_rates[stage, i] = joints[n + i]
    sixth = dt / 6.0
    out = np.empty(13 + 2 * n)
    for k in range(12):
        y[k] = sixth * (rates[0, k] + 2.0 * rates[1, k] + 2.0 * rates[2, k] + rates[3, k])
    for k in range(3):
        out[k] = pose[k] + y[k]
        out[7 + k] = twist[k] + y[6 + k]
        out[10 + k] = twist[3 + k] + y[9 + k]
    exp_product(pose[3:7], y[3:6], quat)
    norm = math.sqrt(quat[0] * quat[0] + quat[1] * quat[1] + quat[2] * quat[2] + quat[3] * quat[3])
    for k in range(4):
        out[3 + k] = quat[k] / norm
    for i in range(n):
        out[13 + i] = q[i] + sixth * (joint_rates[0, i] + 2.0 * joint_rates[1, i] + 2.0 * joint_rates[2, i]
                                      + joint_rates[3, i])
        out[13 + n + i] = dq[i] + dt * ddq[i]
    return out


@jit
def observe(chain, pose, twist, q, dq, wrench, ddq, wind, ee_force):
    """(base acceleration (6), joint torques, end-effector, its velocity, system CoG, momentum (P, L_B))
    of the state while these inputs act on it: P = sum m v_c, L_B = sum (c - p_B) x m v_c + I_w w about
    the base CoG (world axes, the rows of H_b, H_bm)."""
    n = q.shape[0]
    work = workspace(n)
    rot, inertia, vec, tmp, generalized, system = work
    p, quat, v, w = pose[0:3], pose[3:7], twist[0:3], twist[3:6]
    acc = np.empty(6)
    base_acceleration(chain, p, quat, v, w, q, dq, ddq, wrench, wind, ee_force, work, acc)
    alpha = np.empty(3)
    matvec(rot[0], acc[3:6], alpha)
    motion(chain, v, w, acc[0:3], alpha, dq, ddq, rot, vec, tmp)
    inverse_dynamics(chain, rot, inertia, vec, tmp, chain.base[1], ee_force, generalized)
    ee, ee_v, s = np.empty(3), np.empty(3), np.empty(3)
    end_effector(chain, rot, vec, ee)
    point_velocity(vec, n, ee, ee_v)
    total = composite(chain, inertia, vec, s, system)
    h = np.zeros(6)
    vc, t, lever = np.empty(3), np.empty(3), np.empty(3)
    for body in range(n + 1):
        mass = body_mass(chain, body)
        point_velocity(vec, body, vec[COG, body], vc)
        vc *= mass
        h[0:3] += vc
        lever[:] = vec[COG, body] - p
        cross(lever, vc, t)
        h[3:6] += t
        matvec(inertia[body], vec[OMEGA, body], t)
        h[3:6] += t
    return acc, generalized[6:].copy(), ee, ee_v, p + s / total, h


@jit
def crba(chain, pose, q):
    """The composite-rigid-body algorithm: (ee, J_b, J, H_b, H_bm, link CoGs, H_mm). Subtree k (links k..n)
    as one body of mass M_k, CoG C_k, inertia I_k about C_k (world); joint k's unit rate moves it with
    the momentum p_k = M_k a_k x (C_k - o_k), L_k = I_k a_k about C_k (revolute) or p_k = M_k a_k, L_k = 0
    (prismatic); then H_mm[j, k] = a_j . (L_k + (C_k - o_j) x p_k) (revolute j) or a_j . p_k (prismatic j)
    for j <= k, and H_bm column k = (p_k, L_k + (C_k - p_B) x p_k). The momentum rows (P, L_B) are in
    world axes: H_b = [[M I, -[s]x R], [[s]x, I_B R]] for the twist (v, omega_b)."""
    n = q.shape[0]
    rot, body_inertias, vec, tmp, _, _ = workspace(n)
    positions(chain, pose[0:3], pose[3:7], q, rot, body_inertias, vec, tmp)
    hbm, hmm, hb = np.empty((6, n)), np.empty((n, n)), np.zeros((6, 6))
    mass, cog, inertia = 0.0, np.zeros(3), np.zeros((3, 3))
    momentum, angular, t, r, column, e = np.empty(3), np.empty(3), np.empty(3), np.empty(3), np.empty(3), np.zeros(3)
    new_cog = np.empty(3)
    for body in range(n, -1, -1):
        m_i = body_mass(chain, body)
        merged = mass + m_i
        if merged > 0.0:
            new_cog[:] = (mass * cog + m_i * vec[COG, body]) / merged
        else:
            new_cog[:] = vec[COG, body]
        # I about the new CoG: the subtree's and the body's, each moved there by parallel axes
        r[:] = cog - new_cog
        add_parallel_axis(inertia, mass, r)
        r[:] = vec[COG, body] - new_cog
        add_parallel_axis(inertia, m_i, r)
        inertia += body_inertias[body]
        mass = merged
        cog[:] = new_cog
        if body == 0:
            break
        axis = vec[AXIS, body]
        if chain.kinds[body - 1] == PRISMATIC:
            momentum[:] = mass * axis
            angular[:] = 0.0
        else:
            r[:] = cog - vec[ORIGIN, body]
            cross(axis, r, momentum)
            momentum *= mass
            matvec(inertia, axis, angular)
        k = body - 1
        hbm[0:3, k] = momentum
        r[:] = cog - pose[0:3]
        cross(r, momentum, t)
        hbm[3:6, k] = angular + t
        for j in range(k + 1):
            if chain.kinds[j] == PRISMATIC:
                hmm[j, k] = dot3(vec[AXIS, j + 1], momentum)
            else:
                r[:] = cog - vec[ORIGIN, j + 1]
                cross(r, momentum, t)
                hmm[j, k] = dot3(vec[AXIS, j + 1], angular + t)
            hmm[k, j] = hmm[j, k]
    s = mass * (cog - pose[0:3])
    base_rot = rot[0]
    for k in range(3):
        e[:] = 0.0
        e[k] = 1.0
        hb[k, k] = mass         # v = e_k: P = M e_k, L_B = s x e_k
        cross(s, e, t)
        hb[3:6, k] = t
        matvec(base_rot, e, column)   # omega_b = e_k: the whole turns about u = R e_k through p_B
        cross(column, s, t)     # P = u x s
        hb[0:3, 3 + k] = t
        matvec(inertia, column, angular)
        cross(s, t, momentum)   # L_B = I_G u + (G - p_B) x P
        hb[3:6, 3 + k] = angular + momentum / mass
    ee = np.empty(3)
    end_effector(chain, rot, vec, ee)
    jb, jm = np.zeros((3, 6)), np.empty((3, n))
    r[:] = ee - pose[0:3]
    for k in range(3):
        jb[k, k] = 1.0
        e[:] = 0.0
        e[k] = 1.0
        matvec(base_rot, e, column)
        cross(column, r, t)
        jb[:, 3 + k] = t
    for k in range(n):
        axis = vec[AXIS, k + 1]
        if chain.kinds[k] == PRISMATIC:
            jm[:, k] = axis
        else:
            r[:] = ee - vec[ORIGIN, k + 1]
            cross(axis, r, t)
            jm[:, k] = t
    return ee, jb, jm, hb, hbm, vec[COG, 1:].copy(), hmm


@jit
def mass_matrix(chain, pose, q):
    """The joint-space mass matrix (6+n, 6+n) for (v, omega_b, q_dot): the momentum rows of crba with
    the angular ones turned into base axes (R^T), the generalized forces' convention."""
    n = q.shape[0]
    _, _, _, hb, hbm, _, hmm = crba(chain, pose, q)
    rot = np.empty((3, 3))
    quaternion_matrix(pose[3:7], rot)
    out = np.empty((6 + n, 6 + n))
    for c in range(6 + n):
        for r in range(3):
            out[r, c] = hb[r, c] if c < 6 else hbm[r, c - 6]
            angular = 0.0
            for k in range(3):
                angular += rot[k, r] * (hb[3 + k, c] if c < 6 else hbm[3 + k, c - 6])
            out[3 + r, c] = angular
    for j in range(n):
        for c in range(6):
            out[6 + j, c] = out[c, 6 + j]
        for k in range(n):
            out[6 + j, 6 + k] = hmm[j, k]
    return out


@jit
def bias(chain, pose, twist, q, dq, gravity):
    """The generalized forces (6+n) of zero accelerations at this velocity: c + g (the base's moment
    in base axes)."""
    n = q.shape[0]
    rot, inertia, vec, tmp, out, _ = workspace(n)
    positions(chain, pose[0:3], pose[3:7], q, rot, inertia, vec, tmp)
    zero = np.zeros(3)
    motion(chain, twist[0:3], twist[3:6], zero, zero, dq, np.zeros(n), rot, vec, tmp)
    inverse_dynamics(chain, rot, inertia, vec, tmp, gravity, zero, out)
    t = np.empty(3)
    tmatvec(rot[0], out[3:6], t)
    out[3:6] = t
    return out


@jit
def zero_acceleration_terms(chain, pose, twist, q, dq):
    """(x_e_ddot_0 (3), h_dot_0 (6)): the end-effector's acceleration and the rate of (P, L_B) when
    every generalized acceleration is zero (the drift terms J_dot xi_dot and H_dot xi_dot):
    P_dot = sum m a_c, L_B_dot = sum m (v_c - v_B) x v_c + (c - p_B) x m a_c + w x I_w w."""
    n = q.shape[0]
    rot, inertia, vec, tmp, _, _ = workspace(n)
    p = pose[0:3]
    positions(chain, p, pose[3:7], q, rot, inertia, vec, tmp)
    zero = np.zeros(3)
    motion(chain, twist[0:3], twist[3:6], zero, zero, dq, np.zeros(n), rot, vec, tmp)
    ee, a = np.empty(3), np.empty(3)
    end_effector(chain, rot, vec, ee)
    point_acceleration(vec, n, ee, tmp, a)
    h = np.zeros(6)
    vc, ac, t, lever = np.empty(3), np.empty(3), np.empty(3), np.empty(3)
    for body in range(n + 1):
        mass = body_mass(chain, body)
        point_velocity(vec, body, vec[COG, body], vc)
        point_acceleration(vec, body, vec[COG, body], tmp, ac)
        h[0:3] += mass * ac
        cross(vc - twist[0:3], vc, t)
        h[3:6] += mass * t
        lever[:] = vec[COG, body] - p
        cross(lever, ac, t)
        h[3:6] += mass * t
        matvec(inertia[body], vec[OMEGA, body], lever)
        cross(vec[OMEGA, body], lever, t)
        h[3:6] += t
        matvec(inertia[body], vec[ALPHA, body], t)
        h[3:6] += t
    return a, h
