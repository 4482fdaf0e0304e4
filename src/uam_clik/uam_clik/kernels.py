"""The CLIK arithmetic, compiled with numba (`cache=True`): both algorithms, the baselines, the
momentum the controller believes in, and the singularity-robust solve (paper Sec 3).

Every equation is here once, free of any model's dimensions: a kernel asks the model it believes
in for its terms through uam_sim.models.compiled (`terms`, `zero_acceleration_terms`,
`known_wrench`, `momentum_rate`, `arm_offset_cost`), which numba resolves by the model's type, so
the same kernel serves every plant model. The controller classes (velocity_clik.py,
acceleration_clik.py, baselines.py, controller.py) hold the state between steps and document the
algorithms. Inputs and outputs are the named tuples below, which cross the call from Python as
plain tuples (uam_sim.compiled_tuples: each step kernel names them on entry and returns
`plain(Step(...))`); `model` and `gravity` are a model's compiled data (e.g. the planar model's
PlanarChain): the controller's perturbed model, and the one whose masses its known gravity force
uses; `actuation` the model's actuation array (its base controller's command).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba
import numpy as np

from uam_clik.trajectory import Reference
from uam_sim.compiled_tuples import plain
from uam_sim.models import compiled as model_terms, registry, servo  # noqa: F401 (registry: every model's implementations)
from uam_sim.models.compiled import ModelTerms
from uam_sim.sensors.noise import BaseState

jit = numba.njit(cache=True)

# clik.null_space: the names, and the codes the kernels take (a name's index).
NULL_SPACE = ('none', 'manipulability', 'reaction', 'joint_limits')
NO_TASK, MANIPULABILITY, REACTION, JOINT_LIMITS = range(len(NULL_SPACE))


class Gains(NamedTuple):
    """The numbers of a CLIK (uam_clik.params.ClikParams)."""

    kp: float                    # K_P [1/s] (velocity) or [1/s^2] (acceleration)
    kd: float                    # K_D [1/s]
    momentum_gain: float         # [1/s] pull of h toward Eq 6 with the measured base velocity
    singular_threshold: float    # [m^2] on the arm's manipulability sqrt(det(J J^T))
    damping: float               # lambda of damped least squares
    null_space_gain: float       # k of the secondary task's joint rate


class Options(NamedTuple):
    """The choices of a CLIK (uam_clik.params.ClikParams)."""

    base_velocity_from_momentum: bool   # acceleration level: Eq 26 instead of the measurement
    null_space: int                     # the secondary task's code (NULL_SPACE)
    task_rows: np.ndarray               # (t,) int64: the model's task rows tracked (ClikParams.task_rows);
                                        # the reference arrives with these rows only
    joint_limits: np.ndarray            # (n, 5) the limits the CLIK keeps within (servo.limits_array: lower,
                                        # upper [rad], ...; inf for none); the joint-limit task reads the first two


class Memory(NamedTuple):
    """What a step hands the next: the momentum of Eq 14, and the known wrench and base twist
    it advances with (`valid` false before the first step)."""

    h: np.ndarray          # (m,) momentum about the base CoG
    wrench: np.ndarray     # (m,) the known wrench of the step
    twist: np.ndarray      # (b,) the base twist the step used
    valid: bool


class Step(NamedTuple):
    """One step of a CLIK: its joint command, diagnostics and memory (a Memory's plain tuple)."""

    q: np.ndarray                # joint angles at the end of the step [rad]
    dq: np.ndarray               # joint rates at the end of the step [rad/s]
    ddq: np.ndarray              # joint accelerations over the step [rad/s^2]
    error: np.ndarray            # x_e,des - x_e as the controller sees it [m]
    error_norm: float            # ||error|| [m]
    manipulability: float        # sqrt(det(A A^T)) of the matrix A it inverts
    arm_manipulability: float    # sqrt(det(J J^T)) [m^2]
    singular: bool               # arm_manipulability below the threshold: damped least squares used
    memory: tuple                # a Memory's fields


@jit
def known_wrench_of(model, pose, cogs, actuation):
    """The model's known wrench (uam_sim.models.compiled.known_wrench), callable from Python."""
    return model_terms.known_wrench(model, pose, cogs, actuation)


@jit
def advance_momentum(model, memory, dt):
    """One step of Eq 14 with the known wrench and base twist of the previous step:
    h_k = h_k-1 + h_dot dt, h_dot the wrench with the moving point's term (-v_B x p for K)."""
    return memory.h + dt * model_terms.momentum_rate(model, memory.wrench, memory.twist, memory.h)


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
def _gram(a):
    """The smaller Gram matrix of A: A A^T (A has no more rows than columns: a task the joints can
    meet, the paper's case), else A^T A (more task coordinates than joints: a 2-link arm's position
    in space). Its determinant is the product of A's squared singular values either way."""
    if a.shape[0] <= a.shape[1]:
        return a @ a.T
    return a.T @ a


@jit
def arm_singular(jm, threshold):
    """(w_arm, singular): the manipulability sqrt(det(J J^T)) (sqrt(det(J^T J)) for more task rows than
    joints) of the arm's own Jacobian, and whether it is below the threshold (or not a number): the one
    singularity measure of every algorithm."""
    gram = _gram(jm)
    if not np.isfinite(gram).all():
        return np.nan, True
    w = _manipulability(gram)
    return w, not w >= threshold


@jit
def robust_solve(a, b, damped, damping):
    """Minimum-norm solution A^T (A A^T)^-1 b of A x = b, with the manipulability
    w = sqrt(det(A A^T)); damped least squares A^T (A A^T + lambda^2 I)^-1 b when `damped`
    (the arm singular). With more rows than columns, the least-squares solution (A^T A)^-1 A^T b
    ((A^T A + lambda^2 I)^-1 A^T b damped), w = sqrt(det(A^T A)): A^+ b either way. Returns (x, w): NaN
    for a non-finite system (a diverged state), where numba's solve raises."""
    gram = _gram(a)
    if not (np.isfinite(gram).all() and np.isfinite(b).all()):
        return np.full(a.shape[1], np.nan), _manipulability(gram)
    w = _manipulability(gram)
    if damped:
        gram = gram + damping ** 2 * np.eye(gram.shape[0])
    if a.shape[0] <= a.shape[1]:
        return a.T @ np.linalg.solve(gram, b), w
    return np.linalg.solve(gram, a.T @ b), w


@jit
def _pinv(a, damped, damping):
    """A^+ = A^T (A A^T)^-1 (full row rank) or (A^T A)^-1 A^T (full column rank), the Gram matrix
    + lambda^2 I when damped; NaN for a non-finite A."""
    gram = _gram(a)
    if not np.isfinite(gram).all():
        return np.full(a.T.shape, np.nan)
    if damped:
        gram = gram + damping ** 2 * np.eye(gram.shape[0])
    if a.shape[0] <= a.shape[1]:
        return a.T @ np.linalg.inv(gram)
    return np.linalg.inv(gram) @ a.T


@jit
def _arm_manipulability(model, pose, q, rows):
    return _manipulability(_gram(_tracked(model_terms.terms(model, pose, q), rows).jm))


@jit
def joint_range_gradient(q, limits):
    """grad w [1/rad] of the joint-range function w(q) = -1/(2n) sum_i ((q_i - qbar_i) / (q_iM - q_im))^2
    (Liegeois 1977; Siciliano et al., Robotics, Eq 3.57), qbar_i the middle of joint i's range
    [q_im, q_iM] = limits[i, 0:2]: it is largest with every joint mid-range. A joint without a finite range
    adds nothing."""
    n = q.shape[0]
    gradient = np.zeros(n)
    for i in range(n):
        low, high = limits[i, 0], limits[i, 1]
        if math.isfinite(low) and math.isfinite(high):
            gradient[i] = -(q[i] - 0.5 * (low + high)) / (n * (high - low) ** 2)
    return gradient


@jit
def preferred_rate(model, pose, q, task, gain, rows, limits):
    """The secondary task's joint rate q_dot_0 = gain * (+grad w_arm | -grad 1/2 d^2 | +grad w) [rad/s]:
    toward postures away from a singularity (by central differences, 1e-6 rad), with the arm's CoG under
    the base (d its horizontal offset from the base CoG, the lever of the arm's weight that the hover
    controller holds against; central differences too), or toward the middle of the joints' ranges in
    `limits` (w of joint_range_gradient, analytic)."""
    if task == JOINT_LIMITS:
        return gain * joint_range_gradient(q, limits)
    n = q.shape[0]
    gradient = np.empty(n)
    step = 1e-6
    for j in range(n):
        up, down = q.copy(), q.copy()
        up[j] += step
        down[j] -= step
        if task == MANIPULABILITY:
            rise = _arm_manipulability(model, pose, up, rows) - _arm_manipulability(model, pose, down, rows)
        else:
            rise = (model_terms.arm_offset_cost(model, pose, model_terms.terms(model, pose, down).cogs)
                    - model_terms.arm_offset_cost(model, pose, model_terms.terms(model, pose, up).cogs))
        gradient[j] = rise / (2.0 * step)
    return gain * gradient


@jit
def _named(measured, reference, memory, gains, options):
    """The plain tuples a step kernel takes, named (uam_sim.compiled_tuples)."""
    return BaseState(*measured), Reference(*reference), Memory(*memory), Gains(*gains), Options(*options)


@jit
def _result(q, dq, ddq, error, w, w_arm, singular, h, wrench, twist):
    """A step's Step as a plain tuple, its Memory too."""
    return plain(Step(q, dq, ddq, error, _norm(error), w, w_arm, singular, plain(Memory(h, wrench, twist, True))))


@jit
def _tracked(terms, rows):
    """The terms with the end-effector rows the CLIK tracks (the momentum rows and the CoGs whole)."""
    if rows.shape[0] == terms.ee.shape[0]:
        return terms
    return ModelTerms(terms.ee[rows], np.ascontiguousarray(terms.jb[rows]), np.ascontiguousarray(terms.jm[rows]),
                      terms.hb, terms.hbm, terms.cogs)


@jit
def _terms_and_momentum(model, measured, q, dq, memory, gain, dt, rows):
    """Eq 14 with the previous step's known wrench and twist, the model terms at q (the tracked task
    rows), and the optional pull of h toward Eq 6 with the measured base twist: (h, terms)."""
    h = advance_momentum(model, memory, dt) if memory.valid else memory.h
    terms = _tracked(model_terms.terms(model, measured.base_pose, q), rows)
    if gain > 0.0:
        xi_dot = np.concatenate((measured.base_twist, dq))
        h = correct_momentum(h, np.hstack((terms.hb, terms.hbm)) @ xi_dot, gain, dt)
    return h, terms


@jit
def velocity_step(model, gravity, measured, actuation, reference, q, dq, memory, gains, options, dt):
    """Velocity level with the Generalized Jacobian (Eqs 10, 20):
    J_gen = J - J_b H_b^-1 H_bm, q_dot = J_gen^+ (x_dot_e,des - J_b H_b^-1 h + K_P e);
    the plant applies q_ddot = (q_dot - q_dot_prev) / dt, and q advances by the same trapezoid."""
    measured, reference, memory, gains, options = _named(measured, reference, memory, gains, options)
    n = q.shape[0]
    pose, twist = measured.base_pose, measured.base_twist
    h, t = _terms_and_momentum(model, measured, q, dq, memory, gains.momentum_gain, dt, options.task_rows)
    columns = np.empty((t.hb.shape[0], n + 1))
    columns[:, :n] = t.hbm
    columns[:, n] = h
    hb_inv = _solve(t.hb, columns)
    j_gen = t.jm - t.jb @ np.ascontiguousarray(hb_inv[:, :n])
    error = reference.position - t.ee
    rhs = reference.velocity - t.jb @ np.ascontiguousarray(hb_inv[:, n]) + gains.kp * error
    w_arm, singular = arm_singular(t.jm, gains.singular_threshold)
    dq_new, w = robust_solve(j_gen, rhs, singular, gains.damping)
    if options.null_space != NO_TASK:
        # The secondary task in the null space of J_gen, which leaves the end-effector's motion as it
        # is: q_dot += N q_dot_0, N = I - J_gen^+ J_gen (docs/controllers.md, "Null-space task").
        projector = np.eye(n) - _pinv(j_gen, singular, gains.damping) @ j_gen
        dq_new = dq_new + projector @ preferred_rate(model, pose, q, options.null_space, gains.null_space_gain,
                                                     options.task_rows, options.joint_limits)
    ddq = (dq_new - dq) / dt
    wrench = model_terms.known_wrench(gravity, pose, t.cogs, actuation)
    q_new = q + 0.5 * dt * (dq + dq_new)
    return _result(q_new, dq_new, ddq, error, w, w_arm, singular, h, wrench, twist.copy())


@jit
def acceleration_step(model, gravity, measured, actuation, reference, q, dq, memory, gains, options, dt):
    """Acceleration level (Eqs 21-28): solve [H_b H_bm; J_b J] (x_b_ddot, q_ddot) = (z1, z2) with
    z1 = h_dot - h_dot_0, h_dot the known wrench with the moving point's term,
    z2 = x_ddot_e,des - x_ddot_e,0 + K_P e + K_D e_dot; the base twist measured, or by Eq 26 from
    the propagated momentum; q, q_dot integrated exactly with the constant q_ddot."""
    measured, reference, memory, gains, options = _named(measured, reference, memory, gains, options)
    n = q.shape[0]
    pose = measured.base_pose
    h, t = _terms_and_momentum(model, measured, q, dq, memory, gains.momentum_gain, dt, options.task_rows)
    if options.base_velocity_from_momentum:
        twist = _solve(t.hb, h - t.hbm @ dq)
    else:
        twist = measured.base_twist.copy()
    p = t.hb @ twist + t.hbm @ dq
    wrench = model_terms.known_wrench(gravity, pose, t.cogs, actuation)
    h_dot = model_terms.momentum_rate(model, wrench, twist, p)
    ee_acc0, h_dot0 = model_terms.zero_acceleration_terms(model, pose, twist, q, dq)
    if options.task_rows.shape[0] != ee_acc0.shape[0]:
        ee_acc0 = ee_acc0[options.task_rows]
    error = reference.position - t.ee
    error_rate = reference.velocity - t.jb @ twist - t.jm @ dq
    z2 = reference.acceleration - ee_acc0 + gains.kp * error + gains.kd * error_rate
    m, b = t.hb.shape
    tasks = t.jb.shape[0]
    w_arm, singular = arm_singular(t.jm, gains.singular_threshold)
    if tasks > n:
        # More task coordinates than joints (docs/controllers.md, "Tasks the arm cannot span"): the
        # momentum rows are the plant's dynamics and hold exactly, x_b_ddot = H_b^-1 (z1 - H_bm q_ddot),
        # and the task rows in least squares, J_gen q_ddot = z2 - J_b H_b^-1 z1.
        columns = np.empty((m, n + 1))
        columns[:, :n] = t.hbm
        columns[:, n] = h_dot - h_dot0
        hb_inv = _solve(t.hb, columns)
        j_gen = t.jm - t.jb @ np.ascontiguousarray(hb_inv[:, :n])
        ddq, w = robust_solve(j_gen, z2 - t.jb @ np.ascontiguousarray(hb_inv[:, n]), singular, gains.damping)
        q_new = q + dt * dq + 0.5 * dt ** 2 * ddq
        return _result(q_new, dq + dt * ddq, ddq, error, w, w_arm, singular, h, wrench, twist)
    stacked = np.empty((m + tasks, b + n))
    stacked[:m, :b], stacked[:m, b:], stacked[m:, :b], stacked[m:, b:] = t.hb, t.hbm, t.jb, t.jm
    solution, w = robust_solve(stacked, np.concatenate((h_dot - h_dot0, z2)), singular, gains.damping)
    if options.null_space != NO_TASK:
        # The secondary task in the null space of the stacked matrix (the momentum and end-effector
        # equations both kept): the joint rate pulled toward q_dot_0 at the rate K_D.
        projector = np.eye(b + n) - _pinv(stacked, singular, gains.damping) @ stacked
        preferred = np.zeros(b + n)
        preferred[b:] = gains.kd * (preferred_rate(model, pose, q, options.null_space, gains.null_space_gain,
                                                   options.task_rows, options.joint_limits) - dq)
        solution = solution + projector @ preferred
    ddq = solution[b:].copy()
    q_new = q + dt * dq + 0.5 * dt ** 2 * ddq
    return _result(q_new, dq + dt * ddq, ddq, error, w, w_arm, singular, h, wrench, twist)


@jit
def with_residual(q, dq, out_dq, out_ddq, residual, rate, dt):
    """(q [rad], q_dot [rad/s], q_ddot [rad/s^2]) at the end of a step of dt [s] from (q, dq), with `residual`
    added to the command of a step that gave out_dq / out_ddq: to its rate when `rate`, ramped over the step as
    the velocity level integrates its own (q + dt (q_dot + q_dot_new) / 2), else to its acceleration, held
    (servo.held_motion, as the acceleration level integrates); a zero residual at the algorithm's own level
    changes no bit. A learned policy's correction (uam_gym): the per-node CLIK and the batched engine call it."""
    if rate:
        new_dq = out_dq + residual
        return q + 0.5 * dt * (dq + new_dq), new_dq, (new_dq - dq) / dt
    ddq = out_ddq + residual
    new_q, new_dq = servo.held_motion(q, dq, ddq, dt)
    return new_q, new_dq, ddq


@jit
def fixed_base_step(model, gravity, measured, actuation, reference, q, dq, memory, gains, options, dt):
    """Baseline, not in the paper: the CLIK of an arm on a fixed base, q_dot = J^+ (x_dot_e,des + K_P e),
    J the arm's own Jacobian. It sees where the base is (x_e from the measured pose) but not that it
    moves, nor that the arm moves it: no J_b, no H_b, no momentum. Integrated as the velocity level."""
    measured, reference, memory, gains, options = _named(measured, reference, memory, gains, options)
    h, t = _terms_and_momentum(model, measured, q, dq, memory, gains.momentum_gain, dt, options.task_rows)
    error = reference.position - t.ee
    w_arm, singular = arm_singular(t.jm, gains.singular_threshold)
    dq_new, w = robust_solve(t.jm, reference.velocity + gains.kp * error, singular, gains.damping)
    wrench = model_terms.known_wrench(gravity, measured.base_pose, t.cogs, actuation)
    q_new = q + 0.5 * dt * (dq + dq_new)
    return _result(q_new, dq_new, (dq_new - dq) / dt, error, w, w_arm, singular, h, wrench,
                   measured.base_twist.copy())


@jit
def frozen_step(model, gravity, measured, actuation, reference, q, dq, memory, gains, options, dt):
    """Baseline, not in the paper: the arm held at its start posture (q_dot = 0); only the hover
    controller acts. The error and the arm's manipulability are reported as for the others."""
    measured, reference, memory, gains, options = _named(measured, reference, memory, gains, options)
    h, t = _terms_and_momentum(model, measured, q, dq, memory, gains.momentum_gain, dt, options.task_rows)
    error = reference.position - t.ee
    w_arm, singular = arm_singular(t.jm, gains.singular_threshold)
    wrench = model_terms.known_wrench(gravity, measured.base_pose, t.cogs, actuation)
    return _result(q.copy(), np.zeros_like(dq), -dq / dt, error, w_arm, w_arm, singular, h, wrench,
                   measured.base_twist.copy())
