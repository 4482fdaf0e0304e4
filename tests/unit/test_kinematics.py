"""Kinematics (Eqs 3, 4): closed-form positions and finite-difference checks of the Jacobians."""

from __future__ import annotations

import numpy as np
import pytest

from uam_sim.models.planar.newton_euler import zero_acceleration_terms
from uam_sim.params import UamParams

from model_states import along, gradient, params_for, random_state
from oracle import kinematics as kin

# Central differences with step h = 1e-6 have truncation error ~h^2 |f'''| ~ 1e-12 and
# rounding error ~eps |f| / h ~ 1e-10, so 1e-8 fails on any wrong term (a wrong term is
# of order 0.01-1) and never on a right one.
FD_TOL = 1e-8


def test_hanging_arm_positions():
    # Base at (1, 2), level; q1 = -pi/2 points link 1 straight down, q2 = 0 keeps link 2 in line.
    params = UamParams()
    config = kin.configuration(params, np.array([1.0, 2.0, 0.0]), np.array([-np.pi / 2, 0.0]))
    np.testing.assert_allclose(config.joints[0], [1.0, 1.9], atol=1e-15)
    np.testing.assert_allclose(config.ee, [1.0, 1.4], atol=1e-15)
    np.testing.assert_allclose(config.cogs, [[1.0, 1.775], [1.0, 1.525]], atol=1e-15)
    # r_G = (4.2 * 2 + 0.3 * 1.775 + 0.3 * 1.525) / 4.8
    np.testing.assert_allclose(kin.system_cog(params, config), [1.0, (8.4 + 0.99) / 4.8], atol=1e-15)


def test_pitch_turns_the_whole_arm_counter_clockwise():
    params = UamParams()
    q = np.array([-np.pi / 2, 0.0])
    ee_level = kin.configuration(params, np.zeros(3), q).ee
    ee_pitched = kin.configuration(params, np.array([0.0, 0.0, 0.3]), q).ee
    np.testing.assert_allclose(ee_pitched, kin.rotation(0.3) @ ee_level, atol=1e-15)
    # Pitching toward +z (counter-clockwise) swings a hanging arm toward +x.
    assert ee_pitched[0] > 0


def _ee(params, xi):
    return kin.configuration(params, xi[:3], xi[3:]).ee


@pytest.mark.parametrize('n', [1, 2, 3, 5])
def test_ee_jacobians_match_finite_differences(n):
    params = params_for(n)
    rng = np.random.default_rng(n)
    for _ in range(5):
        base_pose, q, _, _ = random_state(rng, n)
        xi = np.concatenate([base_pose, q])
        fd = gradient(lambda x: _ee(params, x), xi).T
        jb, jm = kin.ee_jacobians(params, base_pose, q)
        np.testing.assert_allclose(np.hstack([jb, jm]), fd, atol=FD_TOL)


@pytest.mark.parametrize('n', [1, 2, 3])
def test_cog_jacobians_match_finite_differences(n):
    params = params_for(n)
    base_pose, q, _, _ = random_state(np.random.default_rng(10 + n), n)
    xi = np.concatenate([base_pose, q])

    def cogs(x):
        return kin.configuration(params, x[:3], x[3:]).cogs

    fd = np.moveaxis(gradient(cogs, xi), 0, -1)
    np.testing.assert_allclose(kin.cog_jacobians(kin.configuration(params, base_pose, q)), fd, atol=FD_TOL)


@pytest.mark.parametrize('n', [1, 2, 3])
def test_bias_acceleration_matches_finite_differences(n):
    # J_dot xi_dot = d/ds J(xi + s xi_dot) xi_dot at s = 0.
    params = params_for(n)
    rng = np.random.default_rng(20 + n)
    for _ in range(5):
        base_pose, q, twist, dq = random_state(rng, n)
        xi, xi_dot = np.concatenate([base_pose, q]), np.concatenate([twist, dq])

        def jac(x):
            return np.hstack(kin.ee_jacobians(params, x[:3], x[3:]))

        fd = along(jac, xi, xi_dot) @ xi_dot
        np.testing.assert_allclose(kin.ee_bias_acceleration(params, base_pose, q, twist, dq), fd, atol=1e-7)
        # Eq 27: the Newton-Euler forward recursion at zero acceleration gives the same term.
        ee_acc0, _ = zero_acceleration_terms(params, base_pose, twist, q, dq)
        np.testing.assert_allclose(ee_acc0, fd, atol=1e-7)


def test_ee_velocity_is_the_derivative_of_position():
    params = params_for(3)
    base_pose, q, twist, dq = random_state(np.random.default_rng(3), 3)
    xi, xi_dot = np.concatenate([base_pose, q]), np.concatenate([twist, dq])
    fd = along(lambda x: _ee(params, x), xi, xi_dot)
    np.testing.assert_allclose(kin.ee_velocity(params, base_pose, q, twist, dq), fd, atol=FD_TOL)
