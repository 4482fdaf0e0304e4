"""Dynamics (Eqs 5-7, 27-28): inertia matrix properties, independent formulations,
finite differences, and Lagrange's equations."""

from __future__ import annotations

import numpy as np
import pytest

from uam_sim.models.planar.newton_euler import forward_recursion, inverse_dynamics, zero_acceleration_terms
from uam_sim.models.planar.snapshot import snapshot

from model_states import along, gradient, params_for, random_state
from oracle import dynamics as dyn, kinematics as kin

NS = [1, 2, 3, 6]


@pytest.mark.parametrize('n', NS)
def test_mass_matrix_symmetric_positive_definite(n):
    params = params_for(n)
    rng = np.random.default_rng(100 + n)
    for _ in range(50):
        base_pose, q, _, _ = random_state(rng, n)
        h = dyn.mass_matrix(params, base_pose, q)
        np.testing.assert_allclose(h, h.T, rtol=0, atol=1e-14)
        assert np.linalg.eigvalsh(h).min() > 0
    # Translating the whole system by x or z moves the total mass: H_b[:2, :2] = M I.
    np.testing.assert_allclose(h[:2, :2], params.total_mass * np.eye(2), atol=1e-14)


@pytest.mark.parametrize('n', NS)
def test_mass_matrix_two_formulations(n):
    # Jacobian sum (dynamics.mass_matrix) against the Newton-Euler composite: column k of
    # H is the inverse dynamics of a unit acceleration of coordinate k, at rest, without gravity.
    # Both are exact; 1e-10 leaves room only for rounding (entries are O(1)).
    params = params_for(n)
    rng = np.random.default_rng(200 + n)
    for _ in range(20):
        base_pose, q, _, _ = random_state(rng, n)
        columns = [inverse_dynamics(params, forward_recursion(params, base_pose, np.zeros(3), e[:3], q,
                                                              np.zeros(n), e[3:]), gravity=False)
                   for e in np.eye(3 + n)]
        h = dyn.mass_matrix(params, base_pose, q)
        np.testing.assert_allclose(np.array(columns).T, h, rtol=0, atol=1e-10)
        # The composite body (snapshot.py: total mass, first moment, inertia about r_B), which the
        # CLIK controllers use for H_b.
        np.testing.assert_allclose(snapshot(params, base_pose, q).hb, h[:3, :3], rtol=0, atol=1e-10)


@pytest.mark.parametrize('n', NS)
def test_momentum_is_the_sum_over_bodies(n):
    # Eq 6 (H_b x_b_dot + H_bm q_dot) against the definition p = sum m v, K_B = sum m (c - r_B) x v + I w.
    params = params_for(n)
    rng = np.random.default_rng(300 + n)
    for _ in range(20):
        state = random_state(rng, n)
        np.testing.assert_allclose(dyn.momentum(params, *state), dyn.momentum_from_bodies(params, *state),
                                   rtol=0, atol=1e-12)


@pytest.mark.parametrize('n', [1, 2, 3])
def test_mass_matrix_rate_matches_finite_differences(n):
    params = params_for(n)
    rng = np.random.default_rng(400 + n)
    for _ in range(5):
        base_pose, q, twist, dq = random_state(rng, n)
        xi, xi_dot = np.concatenate([base_pose, q]), np.concatenate([twist, dq])

        def mass(x):
            return dyn.mass_matrix(params, x[:3], x[3:])

        fd = along(mass, xi, xi_dot)
        np.testing.assert_allclose(dyn.mass_matrix_rate(params, base_pose, q, twist, dq), fd, atol=1e-7)


@pytest.mark.parametrize('n', [1, 2, 3])
def test_momentum_rate_at_zero_acceleration(n):
    # Eq 28: h_dot_0 from the forward recursion equals H_dot_top xi_dot, and the finite
    # difference of the momentum along a motion with xi_ddot = 0.
    params = params_for(n)
    rng = np.random.default_rng(500 + n)
    for _ in range(5):
        base_pose, q, twist, dq = random_state(rng, n)
        _, h_dot0 = zero_acceleration_terms(params, base_pose, twist, q, dq)
        h_dot = dyn.mass_matrix_rate(params, base_pose, q, twist, dq) @ np.concatenate([twist, dq])
        np.testing.assert_allclose(h_dot0, h_dot[:3], atol=1e-12)
        xi, xi_dot = np.concatenate([base_pose, q]), np.concatenate([twist, dq])
        momentum_rate = along(lambda x, twist=twist, dq=dq: dyn.momentum(params, x[:3], x[3:], twist, dq), xi, xi_dot)
        np.testing.assert_allclose(h_dot0, momentum_rate, atol=1e-7)


def _kinetic(params, xi, xi_dot):
    return 0.5 * xi_dot @ dyn.mass_matrix(params, xi[:3], xi[3:]) @ xi_dot


@pytest.mark.parametrize('n', [1, 2, 3])
def test_bias_forces_satisfy_lagrange(n):
    # Lagrange: c = H_dot xi_dot - dT/dxi. The Newton-Euler c and the Jacobian-built H
    # share no code, so agreement checks both. The pitch row differs from H_dot_top xi_dot
    # by dT/dpitch = v_B x p (the moving-point term of Eq 12).
    params = params_for(n)
    rng = np.random.default_rng(600 + n)
    for _ in range(5):
        base_pose, q, twist, dq = random_state(rng, n)
        xi, xi_dot = np.concatenate([base_pose, q]), np.concatenate([twist, dq])
        dt_dxi = gradient(lambda x, xi_dot=xi_dot: _kinetic(params, x, xi_dot), xi)
        expected = dyn.mass_matrix_rate(params, base_pose, q, twist, dq) @ xi_dot - dt_dxi
        np.testing.assert_allclose(dyn.bias_forces(params, base_pose, q, twist, dq), expected, atol=1e-7)
        p = dyn.momentum(params, base_pose, q, twist, dq)[:2]
        np.testing.assert_allclose(dt_dxi[2], -kin.cross(twist[:2], p), atol=1e-7)


@pytest.mark.parametrize('n', [1, 2, 3])
def test_gravity_forces_are_the_potential_gradient(n):
    params = params_for(n)
    rng = np.random.default_rng(700 + n)
    base_pose, q, _, _ = random_state(rng, n)
    xi = np.concatenate([base_pose, q])
    zeros = np.zeros(3 + n)

    def potential(x):
        return dyn.energy(params, x[:3], x[3:], zeros[:3], zeros[3:])

    grad = gradient(potential, xi)
    np.testing.assert_allclose(dyn.gravity_forces(params, base_pose, q), grad, atol=1e-7)


@pytest.mark.parametrize('n', [2, 3])
def test_inverse_and_forward_dynamics_are_inverses(n):
    params = params_for(n)
    rng = np.random.default_rng(800 + n)
    for _ in range(10):
        base_pose, q, twist, dq = random_state(rng, n)
        acc = rng.normal(size=3 + n)
        f_e = rng.normal(size=2)
        motion = forward_recursion(params, base_pose, twist, acc[:3], q, dq, acc[3:])
        generalized = inverse_dynamics(params, motion, f_e)
        np.testing.assert_allclose(dyn.forward_dynamics(params, base_pose, q, twist, dq, generalized, f_e),
                                   acc, atol=1e-9)


def test_ee_force_enters_through_the_jacobian_transpose():
    # Eq 5: an end-effector force F_e adds [J_b J]^T F_e to the generalized forces.
    params = params_for(3)
    base_pose, q, twist, dq = random_state(np.random.default_rng(9), 3)
    motion = forward_recursion(params, base_pose, twist, np.zeros(3), q, dq, np.zeros(3))
    f_e = np.array([1.5, -0.7])
    jb, jm = kin.ee_jacobians(params, base_pose, q)
    difference = inverse_dynamics(params, motion) - inverse_dynamics(params, motion, f_e)
    np.testing.assert_allclose(difference, np.hstack([jb, jm]).T @ f_e, atol=1e-12)
