"""The two CLIK algorithms at single states: the equations they must satisfy, and
their behaviour at a singular configuration."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from scipy.optimize import brentq

from uam_bringup.analysis.score import score_recording
from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.running.runner import run_scenario
from uam_clik.algorithms import CONTROLLERS, make_clik
from uam_clik.controller import ClikController, arm_threshold
from uam_clik.kernels import joint_range_gradient
from uam_clik.momentum import known_wrench
from uam_clik.params import ALGORITHMS, ClikParams
from uam_clik.singularity import manipulability, robust_solve
from uam_clik.trajectory import Reference
from uam_sim.models.planar.snapshot import snapshot
from uam_sim.models.registry import make_model
from uam_sim.params import JointLimits, ModelErrorParams, ParameterError, UamParams
from uam_sim.sensors.noise import BaseState

from model_states import params_for, random_state
from oracle import dynamics as dyn, kinematics as kin

DT = 1e-3


@pytest.mark.parametrize('n', [2, 3])
def test_snapshot_matches_the_jacobian_built_terms(n):
    params = params_for(n)
    rng = np.random.default_rng(n)
    for _ in range(20):
        base_pose, q, _, _ = random_state(rng, n)
        terms = snapshot(params, base_pose, q)
        h = dyn.mass_matrix(params, base_pose, q)
        jb, jm = kin.ee_jacobians(params, base_pose, q)
        np.testing.assert_allclose(np.hstack([terms.hb, terms.hbm]), h[:3], atol=1e-13)
        np.testing.assert_allclose(np.hstack([terms.jb, terms.jm]), np.hstack([jb, jm]), atol=1e-14)
        np.testing.assert_allclose(terms.cogs, kin.configuration(params, base_pose, q).cogs, atol=1e-15)


def _controller(algorithm, params, q, dq, **overrides):
    clik = make_clik(ClikParams(algorithm=algorithm, **overrides), params, ModelErrorParams(mode='none'), None, q, DT)
    clik.dq = np.asarray(dq, dtype=float).copy()
    return clik


@pytest.mark.parametrize('n', [2, 3])
def test_acceleration_solution_satisfies_eqs_21_and_22(n):
    # z1 and z2 rebuilt here from the Jacobian-built H, H_dot and the kinematic bias term
    # (none of the controller's code): the returned q_ddot with the x_b_ddot of Eq 21 must
    # satisfy Eq 22. With random errors of O(1) m, z2 is O(100) m/s^2 and the rounding of a
    # 5x5 solve is ~1e-13 relative; the bound is 1e-9 absolute plus 1e-10 relative.
    params = params_for(n)
    rng = np.random.default_rng(30 + n)
    for _ in range(10):
        base_pose, q, twist, dq = random_state(rng, n)
        reference = (rng.normal(size=2), rng.normal(size=2), rng.normal(size=2))
        u1, u2 = 47.0 + rng.normal(), rng.normal()
        # Random postures include near-singular ones: the exact solve is what is tested here.
        clik = _controller('acceleration', params, q, dq, kp=100.0, kd=20.0, singular_threshold=0.0)
        out = clik.step(BaseState(base_pose, twist), np.array([u1, u2]), Reference(*reference))

        xi_dot = np.concatenate([twist, dq])
        h = dyn.mass_matrix(params, base_pose, q)
        h_dot0 = (dyn.mass_matrix_rate(params, base_pose, q, twist, dq) @ xi_dot)[:3]
        p = (h[:3] @ xi_dot)[:2]
        force_x, force_z, moment = known_wrench(params, base_pose, kin.configuration(params, base_pose, q).cogs,
                                                np.array([u1, u2]))
        z1 = np.array([force_x, force_z, moment - kin.cross(twist[:2], p)]) - h_dot0
        jb, jm = kin.ee_jacobians(params, base_pose, q)
        ee = kin.configuration(params, base_pose, q).ee
        z2 = (reference[2] - kin.ee_bias_acceleration(params, base_pose, q, twist, dq)
              + 100.0 * (reference[0] - ee) + 20.0 * (reference[1] - jb @ twist - jm @ dq))
        base_acc = np.linalg.solve(h[:3, :3], z1 - h[:3, 3:] @ out.ddq)                 # Eq 21
        np.testing.assert_allclose(jb @ base_acc + jm @ out.ddq, z2, rtol=1e-10, atol=1e-9)  # Eq 22
        if n == 3:
            # Redundant: the minimum-norm solution lies in the row space of Eq 23's matrix.
            stacked = np.vstack([h[:3], np.hstack([jb, jm])])
            x = np.concatenate([base_acc, out.ddq])
            np.testing.assert_allclose(x, np.linalg.pinv(stacked) @ (stacked @ x), atol=1e-9)
        np.testing.assert_allclose(out.dq, dq + DT * out.ddq, atol=1e-15)


@pytest.mark.parametrize('n', [2, 3])
def test_velocity_solution_reproduces_the_commanded_ee_velocity(n):
    # Exact model and the true momentum h: the base then moves with x_b_dot = H_b^-1 (h - H_bm q_dot)
    # (Eq 9) and the end-effector with Eq 3; that must be the commanded velocity (K_P = 0).
    params = params_for(n)
    rng = np.random.default_rng(40 + n)
    for _ in range(10):
        base_pose, q, _, _ = random_state(rng, n)
        momentum = rng.normal(size=3)
        v_des = rng.normal(size=2)
        clik = _controller('velocity', params, q, np.zeros(n), kp=0.0, singular_threshold=0.0)
        clik.h = momentum.copy()
        out = clik.step(BaseState(base_pose, np.zeros(3)), np.array([47.0, 0.0]), Reference(np.zeros(2), v_des,
                        np.zeros(2)))
        h = dyn.mass_matrix(params, base_pose, q)
        twist = np.linalg.solve(h[:3, :3], momentum - h[:3, 3:] @ out.dq)
        np.testing.assert_allclose(kin.ee_velocity(params, base_pose, q, twist, out.dq), v_des, atol=1e-11)
        np.testing.assert_allclose(dyn.momentum(params, base_pose, q, twist, out.dq), momentum, atol=1e-12)
        if n == 3:
            # Minimum norm: no component in the null space of J_gen.
            j_gen = kin.ee_jacobians(params, base_pose, q)[1] - kin.ee_jacobians(params, base_pose, q)[0] @ \
                np.linalg.solve(h[:3, :3], h[:3, 3:])
            np.testing.assert_allclose(out.dq, np.linalg.pinv(j_gen) @ (j_gen @ out.dq), atol=1e-10)


def test_momentum_propagation_follows_eq14():
    params = params_for(2)
    clik = _controller('velocity', params, np.array([-1.3, -1.1]), np.zeros(2))
    pose, twist = np.array([0.0, 0.0, 0.1]), np.array([0.2, -0.1, 0.0])
    reference = (clik.q * 0 + np.array([-0.1, -0.5]), np.zeros(2), np.zeros(2))
    clik.step(BaseState(pose, twist), np.array([50.0, 0.3]), Reference(*reference))
    cogs = snapshot(params, pose, np.array([-1.3, -1.1])).cogs
    force_x, force_z, moment = known_wrench(params, pose, cogs, np.array([50.0, 0.3]))
    clik.step(BaseState(pose, twist), np.array([50.0, 0.3]), Reference(*reference))
    # p_1 = f_0 dt; K_1 = (-v_B x p_0 + m_0) dt with p_0 = 0.
    np.testing.assert_allclose(clik.h, [force_x * DT, force_z * DT, moment * DT], atol=1e-15)
    assert force_z == pytest.approx(50.0 * np.cos(0.1) - params.total_mass * params.gravity)


def _singular_configuration(params):
    """q2 where det(J_gen) = 0 near the straight arm, with q1 fixed."""
    def det_jgen(q2):
        q = np.array([-1.3, q2])
        terms = snapshot(params, np.zeros(3), q)
        return np.linalg.det(terms.jm - terms.jb @ np.linalg.solve(terms.hb, terms.hbm))
    return np.array([-1.3, brentq(det_jgen, -0.6, 0.6, xtol=1e-15)])


@pytest.mark.parametrize('algorithm', ALGORITHMS)
def test_one_singularity_measure_for_every_algorithm(algorithm):
    # The arm's own manipulability sqrt(det(J J^T)) = l1 l2 |sin q2| for two links, against one
    # threshold, 0.05 (L/2)^2: |sin q2| < 0.05. At the configuration where J_gen loses rank (the
    # velocity level's inverse would blow up), every algorithm flags the step and stays finite.
    params = params_for(2)
    lengths = params.arm.lengths
    q = _singular_configuration(params)
    clik = _controller(algorithm, params, q, np.zeros(2), kp=100.0, kd=20.0)
    reference = (snapshot(params, np.zeros(3), q).ee + np.array([0.01, 0.0]), np.array([0.1, 0.0]), np.zeros(2))
    out = clik.step(BaseState(np.zeros(3), np.zeros(3)), np.array([47.088, 0.0]), Reference(*reference))
    assert out.arm_manipulability == pytest.approx(lengths[0] * lengths[1] * abs(np.sin(q[1])), rel=1e-12)
    assert out.arm_manipulability < arm_threshold(ClikParams(), make_model(params)) == 0.05 * (sum(lengths) / 2) ** 2
    assert out.singular and np.all(np.isfinite(out.dq)) and np.all(np.isfinite(out.ddq))
    # Away from the singularity the same controller uses the plain inverse.
    regular = _controller(algorithm, params, np.array([-1.3, -1.1]), np.zeros(2)).step(
        (np.zeros(3), np.zeros(3)), (47.088, 0.0), reference)
    assert not regular.singular and regular.arm_manipulability == pytest.approx(
        lengths[0] * lengths[1] * abs(np.sin(-1.1)), rel=1e-12)


def test_robust_solve():
    a = np.array([[1.0, 2.0], [2.0, 4.0]])
    b = np.array([1.0, 0.0])
    solution = robust_solve(a, b, damped=True, damping=0.1)
    assert solution.manipulability == 0.0 and np.all(np.isfinite(solution.x))
    np.testing.assert_allclose(solution.x, a.T @ np.linalg.solve(a @ a.T + 0.01 * np.eye(2), b))
    square = np.array([[2.0, 1.0], [0.5, 3.0]])
    regular = robust_solve(square, b, damped=False, damping=0.1)
    np.testing.assert_allclose(regular.x, np.linalg.solve(square, b), atol=1e-14)
    assert manipulability(square) == pytest.approx(abs(np.linalg.det(square)))
    wide = np.array([[1.0, 0.0, 1.0], [0.0, 1.0, 1.0]])
    np.testing.assert_allclose(robust_solve(wide, b, False, 0.1).x, np.linalg.pinv(wide) @ b, atol=1e-14)
    nan = robust_solve(np.full((2, 2), np.nan), b, False, 0.1)
    assert np.all(np.isnan(nan.x)) and np.isnan(nan.manipulability)


@pytest.mark.parametrize('n', [2, 3])
def test_the_fixed_base_baseline_inverts_the_arm_jacobian_alone(n):
    # J dq = x_dot_des + K_P e with J the arm's own Jacobian (Eq 3's second block) and x_e from the
    # measured base pose: the base's motion, H_b and the momentum play no part.
    params = params_for(n)
    rng = np.random.default_rng(60 + n)
    for _ in range(5):
        base_pose, q, _, _ = random_state(rng, n)
        x_des, v_des = rng.normal(size=2) * 0.1, rng.normal(size=2)
        clik = _controller('fixed_base', params, q, np.zeros(n), kp=50.0, singular_threshold=0.0)
        clik.h = rng.normal(size=3)
        out = clik.step(BaseState(base_pose, rng.normal(size=3)), np.array([47.0, 0.0]), Reference(x_des, v_des,
                        np.zeros(2)))
        error = x_des - kin.configuration(params, base_pose, q).ee
        np.testing.assert_allclose(out.error, error, atol=1e-14)
        np.testing.assert_allclose(kin.ee_jacobians(params, base_pose, q)[1] @ out.dq, v_des + 50.0 * error,
                                   atol=1e-11)


def test_the_frozen_baseline_holds_the_start_posture():
    params = params_for(2)
    q0 = np.array([-1.3, -1.1])
    clik = _controller('frozen', params, q0, np.zeros(2))
    pose = np.array([0.05, -0.02, 0.1])
    reference = (np.array([-0.1, -0.5]), np.array([0.3, 0.0]), np.zeros(2))
    for _ in range(3):
        out = clik.step(BaseState(pose, np.array([0.2, 0.0, 0.1])), np.array([47.0, 0.0]), Reference(*reference))
        np.testing.assert_array_equal(out.q, q0)
        assert not out.dq.any() and not out.ddq.any() and not out.singular
    np.testing.assert_allclose(out.error, reference[0] - kin.configuration(params, pose, q0).ee, atol=1e-14)
    assert out.manipulability == pytest.approx(manipulability(kin.ee_jacobians(params, pose, q0)[1]))


def test_one_registry_names_the_algorithms():
    assert ALGORITHMS == tuple(CONTROLLERS) == ('velocity', 'acceleration', 'fixed_base', 'frozen')
    for name, cls in CONTROLLERS.items():
        assert issubclass(cls, ClikController) and cls.algorithm == name
    with pytest.raises(ParameterError, match="clik.algorithm: 'jerk' is not one of velocity, acceleration, "
                                             "fixed_base, frozen"):
        ClikParams(algorithm='jerk')
    with pytest.raises(TypeError, match='abstract'):
        ClikController(ClikParams(), UamParams(), UamParams(), np.zeros(2), 1e-3)  # type: ignore[abstract]


def _joint_range_function(q, ranges):
    """w(q) = -1/(2n) sum ((q_i - qbar_i) / (q_iM - q_im))^2 over the finite ranges (Siciliano, Eq 3.57)."""
    finite = np.isfinite(ranges).all(axis=1)
    middle, span = ranges[finite].mean(axis=1), ranges[finite, 1] - ranges[finite, 0]
    return -float((((q[finite] - middle) / span) ** 2).sum()) / (2 * len(q))


def test_the_joint_range_gradient_is_the_functions():
    """kernels.joint_range_gradient against central differences of w written here, a free joint adding
    nothing and the gradient pointing to each range's middle."""
    rng = np.random.default_rng(70)
    for n in (1, 3, 6):
        ranges = np.sort(rng.uniform(-3.0, 3.0, (n, 2)), axis=1)
        ranges[0] = (-np.inf, np.inf)
        q = rng.uniform(-3.0, 3.0, n)
        gradient = joint_range_gradient(q, ranges)
        numeric = [(_joint_range_function(q + e, ranges) - _joint_range_function(q - e, ranges)) / 2e-6
                   for e in 1e-6 * np.eye(n)]
        np.testing.assert_allclose(gradient, numeric, rtol=1e-6, atol=1e-12)
        assert gradient[0] == 0.0
        assert (np.sign(gradient[1:]) == np.sign(ranges[1:].mean(axis=1) - q[1:])).all()


def test_the_joint_limit_task_needs_limits_it_respects():
    with pytest.raises(ParameterError, match="clik.null_space: 'joint_limits' keeps the joints within the position "
                                             'ranges the CLIK respects; give plant.joint_limits.position'):
        _controller('velocity', params_for(3), np.zeros(3), np.zeros(3), null_space='joint_limits')
    limited = dataclasses.replace(params_for(3), joint_limits=JointLimits(position=((-2.0, 2.0),) * 3).sized(3))
    with pytest.raises(ParameterError, match="clik.null_space: 'joint_limits'"):
        _controller('velocity', limited, np.zeros(3), np.zeros(3), null_space='joint_limits', respect_limits=False)


@pytest.mark.parametrize('algorithm', ['velocity', 'acceleration'])
@pytest.mark.parametrize('task', ['manipulability', 'reaction', 'joint_limits'])
def test_the_null_space_task_leaves_the_end_effector_alone(algorithm, task):
    """With the same state and reference, the task changes the joint command only by a motion
    J_gen sees nothing of (the Generalized Jacobian of the oracle's H and J), and that motion
    goes the task's way: up the arm's manipulability, toward the arm's CoG under the base, or
    toward the middle of the joints' ranges (wide ones, so that no command meets a limit)."""
    ranges = ((-5.0, 4.0), (-4.5, 5.0), (-6.0, 3.5))
    params = dataclasses.replace(params_for(3), joint_limits=JointLimits(position=ranges).sized(3))
    rng = np.random.default_rng(50)
    for _ in range(10):
        base_pose, q, twist, dq = random_state(rng, 3)
        q[1:] = rng.uniform(0.4, 2.6, 2) * rng.choice([-1, 1], 2)    # away from straight or folded
        reference = (rng.normal(size=2), rng.normal(size=2), rng.normal(size=2))
        outs = {}
        for name in ('none', task):
            clik = _controller(algorithm, params, q, dq, singular_threshold=0.0, null_space=name,
                               null_space_gain=100.0)
            outs[name] = clik.step(BaseState(base_pose, twist), np.array([47.0, 0.0]), Reference(*reference))
        h = dyn.mass_matrix(params, base_pose, q)
        jb, jm = kin.ee_jacobians(params, base_pose, q)
        j_gen = jm - jb @ np.linalg.solve(h[:3, :3], h[:3, 3:])
        field = 'dq' if algorithm == 'velocity' else 'ddq'
        change = getattr(outs[task], field) - getattr(outs['none'], field)
        assert np.linalg.norm(change) > 1e-6
        np.testing.assert_allclose(j_gen @ change, 0.0, atol=1e-9 * max(1.0, np.linalg.norm(change)))
        if algorithm == 'velocity':
            def w(angles, base_pose=base_pose):
                j = kin.ee_jacobians(params, base_pose, angles)[1]
                return np.sqrt(np.linalg.det(j @ j.T))

            def offset(angles, base_pose=base_pose):
                cogs, masses = kin.configuration(params, base_pose, angles).cogs, np.array(params.arm.masses)
                return abs(masses @ (cogs[:, 0] - base_pose[0]) / masses.sum())
            step = 1e-4 * change / np.linalg.norm(change)
            if task == 'manipulability':
                assert w(q + step) > w(q)
            elif task == 'reaction':
                assert offset(q + step) < offset(q)
            else:
                assert _joint_range_function(q + step, np.array(ranges)) > _joint_range_function(q, np.array(ranges))


@pytest.mark.parametrize('algorithm', ['fixed_base', 'frozen'])
def test_the_baselines_have_no_null_space_task(algorithm):
    with pytest.raises(ParameterError, match="clik.null_space: 'manipulability' needs clik.algorithm velocity or "
                                             f"acceleration, got '{algorithm}'"):
        ClikParams(algorithm=algorithm, null_space='manipulability')
    with pytest.raises(ParameterError, match="clik.null_space: 'sideways' is not one of none, manipulability"):
        ClikParams(null_space='sideways')


def test_what_the_null_space_tasks_buy_on_the_3dof_circle():
    """Fig 13 (acceleration level, 3-DOF, every disturbance): the manipulability task keeps the arm
    farther from singular postures, the reaction task lowers the pitch disturbance and the
    hover controller's torque, both at the tracking error of the paper's algorithm."""
    def run(*overrides):
        record = run_scenario(load_scenario('config/scenarios/fig13_acc_3dof.yaml', overrides))
        return record.topics['uam/clik_status']['arm_manipulability'], score_recording(record.recording())
    w, plain = run()
    w_task, manipulable = run('clik.null_space=manipulability')
    _, reacting = run('clik.null_space=reaction', 'clik.null_space_gain=1000')
    assert w_task.min() > 1.4 * w.min()
    assert reacting.base['max_abs_pitch'] < 0.75 * plain.base['max_abs_pitch']
    assert reacting.effort['u2']['rms'] < 0.75 * plain.effort['u2']['rms']
    for score in (manipulable, reacting):
        assert score.phases['path'].rmse < 1.1 * plain.phases['path'].rmse
