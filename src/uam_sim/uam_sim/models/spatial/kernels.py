"""The spatial plant's arithmetic, compiled (numba, `cache=True`): the floating base and its serial
arm as recursions over the flat arrays of SpatialChain (chain.py); the equations are in
docs/spatial_model.md, the typed entry points in model.py.

Conventions. World frame z up, gravity (0, 0, -g). Base pose (p, quat): p the base CoG in the world,
quat = (w, x, y, z) the unit quaternion of R, which maps base axes to world axes. Base twist
(v, omega_b): v = dp/dt in world axes, omega_b the angular velocity in base axes. Every quantity
inside the recursions is in world axes: omega_w = R omega_b, and its rate alpha_w = R d(omega_b)/dt
(R_dot omega_b = R [omega_b]x omega_b = 0). Generalized forces dual to (v, omega_b, q_dot): the force
in world axes, R^T times the moment about the base CoG, the joint torques.

The workspace: `rot` (n+1, 3, 3) the bodies' rotations (0 the base), `vec` (SLOTS, n+1, 3) their
vectors by the slot constants below; a step allocates it once and its stages reuse it.
"""

from __future__ import annotations

import math

import numba
import numpy as np

jit = numba.njit(cache=True)

ORIGIN, COG, AXIS, OMEGA, VELOCITY, ALPHA, ACCELERATION = range(7)
SLOTS = 7
PRISMATIC = 1


@jit
def workspace(n):
    return np.empty((n + 1, 3, 3)), np.zeros((SLOTS, n + 1, 3))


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
def add_body_inertia(chain, rot, body, inertia):
    """inertia += I_w of `body` about its CoG (world axes): R I R^T."""
    local = chain.base_inertia if body == 0 else chain.inertias[body - 1]
    r = rot[body]
    for j in range(3):
        for k in range(3):
            total = 0.0
            for a in range(3):
                for b in range(3):
                    total += r[j, a] * local[a, b] * r[k, b]
            inertia[j, k] += total


@jit
def matvec(m, x, out):
    a = m[0, 0] * x[0] + m[0, 1] * x[1] + m[0, 2] * x[2]
    b = m[1, 0] * x[0] + m[1, 1] * x[1] + m[1, 2] * x[2]
    c = m[2, 0] * x[0] + m[2, 1] * x[1] + m[2, 2] * x[2]
    out[0], out[1], out[2] = a, b, c


@jit
def tmatvec(m, x, out):
    """out = m^T x."""
    a = m[0, 0] * x[0] + m[1, 0] * x[1] + m[2, 0] * x[2]
    b = m[0, 1] * x[0] + m[1, 1] * x[1] + m[2, 1] * x[2]
    c = m[0, 2] * x[0] + m[1, 2] * x[1] + m[2, 2] * x[2]
    out[0], out[1], out[2] = a, b, c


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
    t = np.empty(3)
    cross(theta, omega, t)
    tx, ty, tz = t[0], t[1], t[2]
    cross(theta, t, t)
    out[0] = omega[0] + 0.5 * tx + c * t[0]
    out[1] = omega[1] + 0.5 * ty + c * t[1]
    out[2] = omega[2] + 0.5 * tz + c * t[2]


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
def positions(chain, p, quat, q, rot, vec):
    """Every body's rotation, frame origin and CoG, every joint's axis (world)."""
    n = q.shape[0]
    quaternion_matrix(quat, rot[0])
    vec[ORIGIN, 0, :] = p
    vec[COG, 0, :] = p
    placed = np.empty((3, 3))
    offset = np.empty(3)
    for i in range(n):
        parent = rot[i]
        for r in range(3):
            for c in range(3):
                placed[r, c] = (parent[r, 0] * chain.placement_rot[i, 0, c] + parent[r, 1] * chain.placement_rot[i, 1, c]
                                + parent[r, 2] * chain.placement_rot[i, 2, c])
        matvec(parent, chain.placement_pos[i], offset)
        axis = vec[AXIS, i + 1]
        matvec(placed, chain.axes[i], axis)
        origin = vec[ORIGIN, i + 1]
        origin[:] = vec[ORIGIN, i] + offset
        if chain.kinds[i] == PRISMATIC:
            rot[i + 1, :, :] = placed
            origin += q[i] * axis
        else:
            joint_rotation(chain.axes[i], q[i], placed, rot[i + 1])
        matvec(rot[i + 1], chain.cogs[i], offset)
        vec[COG, i + 1, :] = origin + offset


@jit
def motion(chain, v, omega_b, acc, alpha_w, dq, ddq, rot, vec):
    """Angular velocities and accelerations, the frame origins' velocities and accelerations (world),
    outward from the base, after `positions`; `acc`, `alpha_w` the base's (world)."""
    n = dq.shape[0]
    matvec(rot[0], omega_b, vec[OMEGA, 0])
    vec[VELOCITY, 0, :] = v
    vec[ALPHA, 0, :] = alpha_w
    vec[ACCELERATION, 0, :] = acc
    r, t = np.empty(3), np.empty(3)
    for i in range(n):
        w, alpha, axis = vec[OMEGA, i], vec[ALPHA, i], vec[AXIS, i + 1]
        r[:] = vec[ORIGIN, i + 1] - vec[ORIGIN, i]
        cross(w, r, t)
        vec[VELOCITY, i + 1, :] = vec[VELOCITY, i] + t
        cross(w, t, t)                        # w x (w x r)
        vec[ACCELERATION, i + 1, :] = vec[ACCELERATION, i] + t
        cross(alpha, r, t)
        vec[ACCELERATION, i + 1, :] += t
        cross(w, axis, t)                     # w x axis
        if chain.kinds[i] == PRISMATIC:
            vec[VELOCITY, i + 1, :] += dq[i] * axis
            vec[ACCELERATION, i + 1, :] += 2.0 * dq[i] * t + ddq[i] * axis
            vec[OMEGA, i + 1, :] = w
            vec[ALPHA, i + 1, :] = alpha
        else:
            vec[OMEGA, i + 1, :] = w + dq[i] * axis
            vec[ALPHA, i + 1, :] = alpha + dq[i] * t + ddq[i] * axis


@jit
def body_inertia(chain, rot, body, x, out):
    """out = I_w x, the world inertia of `body` (0 the base) about its CoG applied to x."""
    local = chain.base_inertia if body == 0 else chain.inertias[body - 1]
    t = np.empty(3)
    tmatvec(rot[body], x, t)
    matvec(local, t, out)
    matvec(rot[body], out, out)


@jit
def body_mass(chain, body):
    return chain.base[0] if body == 0 else chain.masses[body - 1]


@jit
def point_acceleration(vec, body, point, out):
    """The acceleration of `point` (world) fixed in `body`, after `motion`."""
    r, t = np.empty(3), np.empty(3)
    r[:] = point - vec[ORIGIN, body]
    cross(vec[OMEGA, body], r, t)
    cross(vec[OMEGA, body], t, out)
    cross(vec[ALPHA, body], r, t)
    out += t + vec[ACCELERATION, body]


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
    out += vec[ORIGIN, n]


@jit
def inverse_dynamics(chain, rot, vec, gravity, ee_force, out):
    """The recursive Newton-Euler inward pass, after `motion`: out = (the force on the base (world),
    the moment about the base CoG (world), the joint torques) that produce the motion under gravity
    and the force `ee_force` (world) on the end-effector. With F_i, N_i what body i-1 exerts on body i
    at (about) its frame origin:
        F_i = m_i (a_ci - g) + F_{i+1},
        N_i = I_i alpha_i + w_i x I_i w_i + (c_i - o_i) x m_i (a_ci - g) + N_{i+1} + (o_{i+1} - o_i) x F_{i+1},
    from the tip F_{n+1} = -F_e at the end-effector."""
    n = rot.shape[0] - 1
    tip, f, m, t, iw, lever = np.empty(3), np.empty(3), np.empty(3), np.empty(3), np.empty(3), np.empty(3)
    end_effector(chain, rot, vec, tip)
    f[:] = -ee_force
    m[:] = 0.0
    for body in range(n, -1, -1):
        lever[:] = tip - vec[ORIGIN, body]
        cross(lever, f, t)
        m += t
        mass = body_mass(chain, body)
        point_acceleration(vec, body, vec[COG, body], t)
        t[2] += gravity
        t *= mass                              # m (a_c - g)
        f += t
        lever[:] = vec[COG, body] - vec[ORIGIN, body]
        cross(lever, t, t)
        m += t
        body_inertia(chain, rot, body, vec[ALPHA, body], t)
        m += t
        body_inertia(chain, rot, body, vec[OMEGA, body], iw)
        cross(vec[OMEGA, body], iw, t)
        m += t
        tip[:] = vec[ORIGIN, body]
        if body > 0:
            axis = vec[AXIS, body]
            out[5 + body] = dot3(axis, f) if chain.kinds[body - 1] == PRISMATIC else dot3(axis, m)
    out[0:3] = f
    out[3:6] = m


@jit
def composite(chain, rot, vec, inertia):
    """The whole system as one rigid body: returns (M, s = sum m_i (c_i - p_B)) and fills `inertia`
    with I_G (world) about the system CoG G = p_B + s / M."""
    n = rot.shape[0] - 1
    total = chain.base[2]
    s = np.zeros(3)
    for body in range(1, n + 1):
        s += chain.masses[body - 1] * (vec[COG, body] - vec[COG, 0])
    inertia[:, :] = 0.0
    r = np.empty(3)
    for body in range(n + 1):
        r[:] = vec[COG, body] - vec[COG, 0] - s / total
        add_body_inertia(chain, rot, body, inertia)
        add_parallel_axis(inertia, body_mass(chain, body), r)
    return total, s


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
def base_acceleration(chain, p, quat, v, omega_b, q, dq, ddq, wrench, wind, ee_force, rot, vec, out):
    """(dv/dt, d(omega_b)/dt) into out (6): the base's row of the dynamics with the arm's q_ddot
    prescribed. The inverse dynamics of the arm moved by q_ddot with the base held (zero base
    acceleration) gives the base's share H_bm q_ddot + c_b + g_b - J_b^T F_e as (f_h, n_h); the
    composite body then obeys M u - s x alpha = f, s x u + I_B alpha = n (I_B about the base CoG),
    with f = R F_body + F_wind - f_h and n = R M_body - n_h; solved as alpha = I_G^-1 (n - s x f / M),
    u = (f + s x alpha) / M (I_G about the system CoG). `wrench` (6) is the rotors' force and moment
    about the base CoG in base axes, `wind` the force on the base CoG and `ee_force` (world)."""
    n = q.shape[0]
    positions(chain, p, quat, q, rot, vec)
    zero = np.zeros(3)
    motion(chain, v, omega_b, zero, zero, dq, ddq, rot, vec)
    held = np.empty(6 + n)
    inverse_dynamics(chain, rot, vec, chain.base[1], ee_force, held)
    force, moment, t = np.empty(3), np.empty(3), np.empty(3)
    matvec(rot[0], wrench[0:3], force)
    force += wind - held[0:3]
    matvec(rot[0], wrench[3:6], moment)
    moment -= held[3:6]
    inertia = np.empty((3, 3))
    total, s = composite(chain, rot, vec, inertia)
    cross(s, force, t)
    alpha = np.empty(3)
    solve3(inertia, moment - t / total, alpha)
    cross(s, alpha, t)
    out[0:3] = (force + t) / total
    tmatvec(rot[0], alpha, t)
    out[3:6] = t


@jit
def rk4_step(chain, pose, twist, q, dq, wrench, ddq, wind, ee_force, dt):
    """Classical 4th-order Runge-Kutta over dt with every input held, the attitude on SO(3) by
    Runge-Kutta-Munthe-Kaas: R = R_0 Exp(theta), theta integrated from 0 with d(theta)/dt =
    dexp^-1_theta(omega_b), the end quaternion re-normalized. Returns (pose 7, twist 6, q, dq)."""
    n = q.shape[0]
    rot, vec = workspace(n)
    p0, quat0, v0, w0 = pose[0:3], pose[3:7], twist[0:3], twist[3:6]
    kp, kt, kv, kw, kq = np.empty((4, 3)), np.empty((4, 3)), np.empty((4, 3)), np.empty((4, 3)), np.empty((4, n))
    p, theta, v, w, qs, dqs = np.empty(3), np.zeros(3), np.empty(3), np.empty(3), np.empty(n), np.empty(n)
    quat, acc = np.empty(4), np.empty(6)
    fractions = (0.0, 0.5, 0.5, 1.0)
    for stage in range(4):
        if stage == 0:
            p[:], v[:], w[:], qs[:], dqs[:] = p0, v0, w0, q, dq
        else:
            h = fractions[stage] * dt
            last = stage - 1
            p[:] = p0 + h * kp[last]
            theta[:] = h * kt[last]
            v[:] = v0 + h * kv[last]
            w[:] = w0 + h * kw[last]
            qs[:] = q + h * kq[last]
            dqs[:] = dq + h * ddq
        exp_product(quat0, theta, quat)
        base_acceleration(chain, p, quat, v, w, qs, dqs, ddq, wrench, wind, ee_force, rot, vec, acc)
        kp[stage, :] = v
        dexp_inverse(theta, w, kt[stage])
        kq[stage, :] = dqs
        kv[stage, :] = acc[0:3]
        kw[stage, :] = acc[3:6]
    sixth = dt / 6.0
    out = np.empty(13 + 2 * n)
    out[0:3] = p0 + sixth * (kp[0] + 2.0 * kp[1] + 2.0 * kp[2] + kp[3])
    theta[:] = sixth * (kt[0] + 2.0 * kt[1] + 2.0 * kt[2] + kt[3])
    exp_product(quat0, theta, quat)
    out[3:7] = quat / math.sqrt(np.dot(quat, quat))
    out[7:10] = v0 + sixth * (kv[0] + 2.0 * kv[1] + 2.0 * kv[2] + kv[3])
    out[10:13] = w0 + sixth * (kw[0] + 2.0 * kw[1] + 2.0 * kw[2] + kw[3])
    out[13:13 + n] = q + sixth * (kq[0] + 2.0 * kq[1] + 2.0 * kq[2] + kq[3])
    out[13 + n:] = dq + dt * ddq
    return out


@jit
def observe(chain, pose, twist, q, dq, wrench, ddq, wind, ee_force):
    """(base acceleration (6), joint torques, end-effector, its velocity, system CoG, momentum (P, L_B))
    of the state while these inputs act on it: P = sum m v_c, L_B = sum (c - p_B) x m v_c + I_w w about
    the base CoG (world axes, the rows of H_b, H_bm)."""
    n = q.shape[0]
    rot, vec = workspace(n)
    p, quat, v, w = pose[0:3], pose[3:7], twist[0:3], twist[3:6]
    acc = np.empty(6)
    base_acceleration(chain, p, quat, v, w, q, dq, ddq, wrench, wind, ee_force, rot, vec, acc)
    alpha = np.empty(3)
    matvec(rot[0], acc[3:6], alpha)
    motion(chain, v, w, acc[0:3], alpha, dq, ddq, rot, vec)
    generalized = np.empty(6 + n)
    inverse_dynamics(chain, rot, vec, chain.base[1], ee_force, generalized)
    ee, ee_v = np.empty(3), np.empty(3)
    end_effector(chain, rot, vec, ee)
    point_velocity(vec, n, ee, ee_v)
    inertia = np.empty((3, 3))
    total, s = composite(chain, rot, vec, inertia)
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
        body_inertia(chain, rot, body, vec[OMEGA, body], t)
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
    rot, vec = workspace(n)
    positions(chain, pose[0:3], pose[3:7], q, rot, vec)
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
        add_body_inertia(chain, rot, body, inertia)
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
    rot, vec = workspace(n)
    positions(chain, pose[0:3], pose[3:7], q, rot, vec)
    zero = np.zeros(3)
    motion(chain, twist[0:3], twist[3:6], zero, zero, dq, np.zeros(n), rot, vec)
    out = np.empty(6 + n)
    inverse_dynamics(chain, rot, vec, gravity, zero, out)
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
    rot, vec = workspace(n)
    p = pose[0:3]
    positions(chain, p, pose[3:7], q, rot, vec)
    zero = np.zeros(3)
    motion(chain, twist[0:3], twist[3:6], zero, zero, dq, np.zeros(n), rot, vec)
    ee, a = np.empty(3), np.empty(3)
    end_effector(chain, rot, vec, ee)
    point_acceleration(vec, n, ee, a)
    h = np.zeros(6)
    vc, ac, t, lever = np.empty(3), np.empty(3), np.empty(3), np.empty(3)
    for body in range(n + 1):
        mass = body_mass(chain, body)
        point_velocity(vec, body, vec[COG, body], vc)
        point_acceleration(vec, body, vec[COG, body], ac)
        h[0:3] += mass * ac
        cross(vc - twist[0:3], vc, t)
        h[3:6] += mass * t
        lever[:] = vec[COG, body] - p
        cross(lever, ac, t)
        h[3:6] += mass * t
        body_inertia(chain, rot, body, vec[OMEGA, body], lever)
        cross(vec[OMEGA, body], lever, t)
        h[3:6] += t
        body_inertia(chain, rot, body, vec[ALPHA, body], t)
        h[3:6] += t
    return a, h
