"""The CLIK arithmetic, compiled with numba (`cache=True`): both algorithms, the momentum
the controller believes in, and the singularity-robust solve (paper Sec 3).

Every equation is here once; the controller classes (velocity_clik.py,
acceleration_clik.py, controller.py) hold the state between steps and document the
algorithms, momentum.py and singularity.py are the typed entry points of the pieces.
Model parameters are the (base, links) arrays of uam_sim.model.newton_euler.chain;
`gains` = (K_P, K_D, momentum gain, singular threshold [m^2] on the arm's manipulability, damping,
null-space gain); `null_space` the secondary task's code (NULL_SPACE).
Every algorithm returns (q, q_dot, q_ddot, error, |error|, w of the matrix it inverts, w_arm,
singular, h, known force, known moment, base velocity).
"""

from __future__ import annotations

import math

import numba
import numpy as np

from uam_sim.model import kernels as model

jit = numba.njit(cache=True)

# clik.null_space: the names, and the codes the kernels take (a name's index).
NULL_SPACE = ('none', 'manipulability', 'reaction')
NO_TASK, MANIPULABILITY, REACTION = range(len(NULL_SPACE))


@jit
def known_wrench(base, links, pose, cogs, u1, u2):
    """(f_ext, m_ext) of Eqs 15-16 with these masses: f_ext = (-U1 sin pitch, U1 cos pitch - M g),
    m_ext = U2 - g sum m_i (c_i - r_B)_x (about the base CoG)."""
    pitch, g = pose[2], base[4]
    force = np.array([-u1 * math.sin(pitch), u1 * math.cos(pitch) - base[5] * g])
    first_moment_x = np.dot(np.ascontiguousarray(links[:, 0]), cogs[:, 0] - pose[0])
    return force, u2 - first_moment_x * g


@jit
def advance_momentum(h, force, moment, velocity, dt):
    """One step of Eq 14 with the forces and base velocity v_B of the previous step:
    p_k = p_k-1 + f_ext dt, K_k = K_k-1 + (-v_B x p_k-1 + m_ext) dt."""
    px, pz, k = h[0], h[1], h[2]
    moving_point = -(velocity[0] * pz - velocity[1] * px)
    return np.array([px + force[0] * dt, pz + force[1] * dt, k + (moving_point + moment) * dt])


@jit
def correct_momentum(h, measured, gain, dt):
    """h pulled toward a momentum computed from measurements (Eq 6) at rate `gain` [1/s]."""
    return h + min(gain * dt, 1.0) * (measured - h)


@jit
def _norm(v):
    """||v||, by the BLAS dot product as numpy.linalg.norm computes it (a plain sum of squares
    can differ in the last bit)."""
    return math.sqrt(np.dot(v, v))


@jit
def _solve(a, b):
    """np.linalg.solve, giving NaN for a non-finite system as numpy does (numba's raises)."""
    if not (np.isfinite(a).all() and np.isfinite(b).all()):
        return np.full(b.shape, np.nan)
    return np.linalg.solve(a, b)


@jit
def _manipulability(gram):
    """w = sqrt(det(A A^T)) from the Gram matrix A A^T (0 where rounding makes det negative; NaN for
    a non-finite one, where numba's det raises)."""
    if not np.isfinite(gram).all():
        return np.nan
    d = np.linalg.det(gram)
    return math.sqrt(d) if d > 0.0 else 0.0


@jit
def arm_singular(jm, threshold):
    """(w_arm, singular): the manipulability sqrt(det(J J^T)) of the arm's own Jacobian, and whether
    it is below the threshold (or not a number): the one singularity measure of every algorithm."""
    gram = jm @ jm.T
    if not np.isfinite(gram).all():
        return np.nan, True
    w = _manipulability(gram)
    return w, not w >= threshold


@jit
def robust_solve(a, b, damped, damping):
    """Minimum-norm solution A^T (A A^T)^-1 b of A x = b, with the manipulability
    w = sqrt(det(A A^T)); damped least squares A^T (A A^T + lambda^2 I)^-1 b when `damped`
    (the arm singular). Returns (x, w): NaN for a non-finite system (a diverged state), where
    numba's solve raises."""
    gram = a @ a.T
    if not (np.isfinite(gram).all() and np.isfinite(b).all()):
        return np.full(a.shape[1], np.nan), _manipulability(gram)
    w = _manipulability(gram)
    if damped:
        gram = gram + damping ** 2 * np.eye(gram.shape[0])
    return a.T @ np.linalg.solve(gram, b), w


@jit
def _pinv(a, damped, damping):
    """A^+ = A^T (A A^T)^-1 (full row rank), or A^T (A A^T + lambda^2 I)^-1 when damped; NaN for a
    non-finite A."""
    gram = a @ a.T
    if not np.isfinite(gram).all():
        return np.full(a.T.shape, np.nan)
    if damped:
        gram = gram + damping ** 2 * np.eye(gram.shape[0])
    return a.T @ np.linalg.inv(gram)


@jit
def _arm_manipulability(m_base, m_links, pose, q):
    jm = model.snapshot(m_base, m_links, pose, q)[2]
    return _manipulability(jm @ jm.T)


@jit
def _arm_offset_cost(m_base, m_links, pose, q):
    """1/2 d^2, d [m] the horizontal distance of the arm's CoG from the base CoG: the lever of the
    arm's weight on the base (the moment the hover controller holds against, g sum m_i d)."""
    cogs = model.snapshot(m_base, m_links, pose, q)[5]
    masses = np.ascontiguousarray(m_links[:, 0])
    d = np.dot(masses, cogs[:, 0] - pose[0]) / masses.sum()
    return 0.5 * d * d


@jit
def preferred_rate(m_base, m_links, pose, q, task, gain):
    """The secondary task's joint rate q_dot_0 = gain * (+grad w_arm | -grad 1/2 d^2) [rad/s], the
    gradient by central differences (1e-6 rad): toward postures away from a singularity, or with
    the arm's CoG under the base."""
    n = q.shape[0]
    gradient = np.empty(n)
    step = 1e-6
    for j in range(n):
        up, down = q.copy(), q.copy()
        up[j] += step
        down[j] -= step
        if task == MANIPULABILITY:
            rise = _arm_manipulability(m_base, m_links, pose, up) - _arm_manipulability(m_base, m_links, pose, down)
        else:
            rise = _arm_offset_cost(m_base, m_links, pose, down) - _arm_offset_cost(m_base, m_links, pose, up)
        gradient[j] = rise / (2.0 * step)
    return gain * gradient


@jit
def _begin(m_base, m_links, pose, twist, q, dq, h, have_last, last_force, last_moment, last_velocity, gain, dt):
    """Eq 14 with the previous step's known wrench, the model terms at q, and the optional
    pull of h toward Eq 6 with the measured base velocity."""
    if have_last:
        h = advance_momentum(h, last_force, last_moment, last_velocity, dt)
    ee, jb, jm, hb, hbm, cogs = model.snapshot(m_base, m_links, pose, q)
    if gain > 0.0:
        xi_dot = np.concatenate((twist, dq))
        h = correct_momentum(h, np.hstack((hb, hbm)) @ xi_dot, gain, dt)
    return h, ee, jb, jm, hb, hbm, cogs


@jit
def velocity_step(m_base, m_links, g_base, g_links, pose, twist, u1, u2, x_des, v_des, a_des, q, dq, h,
                  have_last, last_force, last_moment, last_velocity, gains, from_momentum, null_space, dt):
    """Velocity level with the Generalized Jacobian (Eqs 10, 20):
    J_gen = J - J_b H_b^-1 H_bm, q_dot = J_gen^+ (x_dot_e,des - J_b H_b^-1 h + K_P e);
    the plant applies q_ddot = (q_dot - q_dot_prev) / dt, and q advances by the same trapezoid."""
    n = q.shape[0]
    h, ee, jb, jm, hb, hbm, cogs = _begin(m_base, m_links, pose, twist, q, dq, h, have_last, last_force,
                                          last_moment, last_velocity, gains[2], dt)
    columns = np.empty((3, n + 1))
    columns[:, :n] = hbm
    columns[:, n] = h
    hb_inv = _solve(hb, columns)
    j_gen = jm - jb @ np.ascontiguousarray(hb_inv[:, :n])
    error = x_des - ee
    rhs = v_des - jb @ np.ascontiguousarray(hb_inv[:, n]) + gains[0] * error
    w_arm, singular = arm_singular(jm, gains[3])
    dq_new, w = robust_solve(j_gen, rhs, singular, gains[4])
    if null_space != NO_TASK:
        # The secondary task in the null space of J_gen, which leaves the end-effector's motion as it
        # is: q_dot += N q_dot_0, N = I - J_gen^+ J_gen (docs/controllers.md, "Null-space task").
        projector = np.eye(n) - _pinv(j_gen, singular, gains[4]) @ j_gen
        dq_new = dq_new + projector @ preferred_rate(m_base, m_links, pose, q, null_space, gains[5])
    ddq = (dq_new - dq) / dt
    force, moment = known_wrench(g_base, g_links, pose, cogs, u1, u2)
    q_new = q + 0.5 * dt * (dq + dq_new)
    return q_new, dq_new, ddq, error, _norm(error), w, w_arm, singular, h, force, moment, twist[:2].copy()


@jit
def acceleration_step(m_base, m_links, g_base, g_links, pose, twist, u1, u2, x_des, v_des, a_des, q, dq, h,
                      have_last, last_force, last_moment, last_velocity, gains, from_momentum, null_space, dt):
    """Acceleration level (Eqs 21-28): solve [H_b H_bm; J_b J] (x_b_ddot, q_ddot) = (z1, z2) with
    z1 = h_dot - h_dot_0, h_dot = (f_ext, m_ext - v_B x p), z2 = x_ddot_e,des - x_ddot_e,0 + K_P e + K_D e_dot;
    the base velocity measured, or by Eq 26 from the propagated momentum; q, q_dot integrated
    exactly with the constant q_ddot."""
    n = q.shape[0]
    h, ee, jb, jm, hb, hbm, cogs = _begin(m_base, m_links, pose, twist, q, dq, h, have_last, last_force,
                                          last_moment, last_velocity, gains[2], dt)
    if from_momentum:
        velocity = _solve(hb, h - hbm @ dq)
    else:
        velocity = twist.copy()
    p = hb @ velocity + hbm @ dq
    force, moment = known_wrench(g_base, g_links, pose, cogs, u1, u2)
    h_dot = np.array([force[0], force[1], moment - (velocity[0] * p[1] - velocity[1] * p[0])])
    ee_acc0, h_dot0 = model.zero_acceleration_terms(m_base, m_links, pose, velocity, q, dq)
    error = x_des - ee
    error_rate = v_des - jb @ velocity - jm @ dq
    z2 = a_des - ee_acc0 + gains[0] * error + gains[1] * error_rate
    stacked = np.empty((5, 3 + n))
    stacked[:3, :3], stacked[:3, 3:], stacked[3:, :3], stacked[3:, 3:] = hb, hbm, jb, jm
    w_arm, singular = arm_singular(jm, gains[3])
    solution, w = robust_solve(stacked, np.concatenate((h_dot - h_dot0, z2)), singular, gains[4])
    if null_space != NO_TASK:
        # The secondary task in the null space of the stacked matrix (the momentum and end-effector
        # equations both kept): the joint rate pulled toward q_dot_0 at the rate K_D.
        projector = np.eye(3 + n) - _pinv(stacked, singular, gains[4]) @ stacked
        preferred = np.zeros(3 + n)
        preferred[3:] = gains[1] * (preferred_rate(m_base, m_links, pose, q, null_space, gains[5]) - dq)
        solution = solution + projector @ preferred
    ddq = solution[3:].copy()
    q_new = q + dt * dq + 0.5 * dt ** 2 * ddq
    return (q_new, dq + dt * ddq, ddq, error, _norm(error), w, w_arm, singular, h, force, moment,
            velocity[:2].copy())


@jit
def fixed_base_step(m_base, m_links, g_base, g_links, pose, twist, u1, u2, x_des, v_des, a_des, q, dq, h,
                    have_last, last_force, last_moment, last_velocity, gains, from_momentum, null_space, dt):
    """Baseline, not in the paper: the CLIK of an arm on a fixed base, q_dot = J^+ (x_dot_e,des + K_P e),
    J the arm's own Jacobian. It sees where the base is (x_e from the measured pose) but not that it
    moves, nor that the arm moves it: no J_b, no H_b, no momentum. Integrated as the velocity level."""
    h, ee, jb, jm, hb, hbm, cogs = _begin(m_base, m_links, pose, twist, q, dq, h, have_last, last_force,
                                          last_moment, last_velocity, gains[2], dt)
    error = x_des - ee
    w_arm, singular = arm_singular(jm, gains[3])
    dq_new, w = robust_solve(jm, v_des + gains[0] * error, singular, gains[4])
    force, moment = known_wrench(g_base, g_links, pose, cogs, u1, u2)
    q_new = q + 0.5 * dt * (dq + dq_new)
    return (q_new, dq_new, (dq_new - dq) / dt, error, _norm(error), w, w_arm, singular, h, force, moment,
            twist[:2].copy())


@jit
def frozen_step(m_base, m_links, g_base, g_links, pose, twist, u1, u2, x_des, v_des, a_des, q, dq, h,
                have_last, last_force, last_moment, last_velocity, gains, from_momentum, null_space, dt):
    """Baseline, not in the paper: the arm held at its start posture (q_dot = 0); only the hover
    controller acts. The error and the arm's manipulability are reported as for the others."""
    h, ee, jb, jm, hb, hbm, cogs = _begin(m_base, m_links, pose, twist, q, dq, h, have_last, last_force,
                                          last_moment, last_velocity, gains[2], dt)
    error = x_des - ee
    w_arm, singular = arm_singular(jm, gains[3])
    force, moment = known_wrench(g_base, g_links, pose, cogs, u1, u2)
    return (q.copy(), np.zeros_like(dq), -dq / dt, error, _norm(error), w_arm, w_arm, singular, h, force, moment,
            twist[:2].copy())
