"""The plant's step: conservation laws, Newton's law of the whole system, hover at rest."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from uam_sim.models.base import PlantInputs, PlantState
from uam_sim.models.planar.model import PlanarModel
from uam_sim.models.planar.newton_euler import forward_recursion, inverse_dynamics

from model_states import params_for, random_state
from oracle import dynamics as dyn, kinematics as kin
from oracle.dynamics import thrust_wrench

DT = 1e-3


def _joint_motion(n: int, t: float) -> np.ndarray:
    """A smooth, non-trivial prescribed joint acceleration [rad/s^2]."""
    k = np.arange(1, n + 1)
    return 2.0 * np.sin(1.3 * k * t + 0.4 * k) - 1.0 * np.cos(0.7 * t * k)


@pytest.mark.parametrize('n', [2, 3])
def test_base_acceleration_matches_the_full_equation_of_motion(n):
    # The plant's scalar base row against H^-1 of the Jacobian-built mass matrix and the
    # Newton-Euler bias/gravity/force terms: independent formulations of Eq 5's first row.
    params = params_for(n)
    plant = PlanarModel(params)
    rng = np.random.default_rng(n)
    for _ in range(20):
        base_pose, q, twist, dq = random_state(rng, n)
        inputs = PlantInputs(np.array([rng.uniform(0, 80), rng.normal()]), rng.normal(size=n), rng.normal(size=2),
                             rng.normal(size=2))
        h = dyn.mass_matrix(params, base_pose, q)
        motion = forward_recursion(params, base_pose, twist, np.zeros(3), q, dq, inputs.ddq)
        rhs = thrust_wrench(inputs.actuation[0], inputs.actuation[1], base_pose[2])
        rhs[:2] += inputs.wind_force
        rhs -= inverse_dynamics(params, motion, inputs.ee_force)[:3]
        expected = np.linalg.solve(h[:3, :3], rhs)
        got = plant.base_acceleration(PlantState(base_pose, twist, q, dq), inputs)
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-12)


def _free_floating_run(n: int, seconds: float):
    params = dataclasses.replace(params_for(n), gravity=0.0)
    plant = PlanarModel(params)
    rng = np.random.default_rng(40 + n)
    base_pose, q, twist, dq = random_state(rng, n)
    state = PlantState(base_pose, 0.3 * twist, q, 0.5 * dq)
    history = [state]
    for k in range(int(round(seconds / DT))):
        state = plant.step(state, PlantInputs(np.zeros(2), _joint_motion(n, k * DT), np.zeros(2), np.zeros(2)), DT)
        history.append(state)
    return params, history


def _momenta(params, history):
    return np.array([dyn.momentum_from_bodies(params, s.base_pose, s.q, s.base_twist, s.dq) for s in history])


@pytest.mark.parametrize('n', [2, 3])
def test_free_floating_conserves_momentum(n):
    # No gravity, thrust, wind or contact: any prescribed joint motion over 8 s keeps the
    # linear momentum and the angular momentum about a fixed point, K_O = K_B + (r_B - O) x p.
    # RK4 at dt = 1e-3 has a local error ~dt^5 |y^(5)| ~ 1e-14 per step; 8000 steps with
    # momenta of order 1 stay below 1e-10, while dropping any coupling term breaks this by O(1).
    params, history = _free_floating_run(n, 8.0)
    h = _momenta(params, history)
    p = h[:, :2]
    np.testing.assert_allclose(p, np.broadcast_to(p[0], p.shape), rtol=0, atol=1e-10)
    bases = np.array([s.base_pose[:2] for s in history])
    k_fixed = h[:, 2] + kin.cross(bases, p)
    np.testing.assert_allclose(k_fixed, k_fixed[0], rtol=0, atol=1e-10)
    assert np.ptp(h[:, 2]) > 1e-3, 'K about the moving base CoG is not conserved; the test must see it move'
    # Eq 12: K_B changes only by -v_B x p (trapezoidal integral, error ~dt^2 |d2/dt2 (v_B x p)| T).
    vb = np.array([s.base_twist[:2] for s in history])
    rate = -kin.cross(vb, p)
    k_transported = h[0, 2] + np.concatenate([[0.0], np.cumsum(0.5 * (rate[1:] + rate[:-1]) * DT)])
    np.testing.assert_allclose(h[:, 2], k_transported, rtol=0, atol=1e-5)


def test_whole_system_newton_step_by_step():
    # The total linear momentum changes by the external forces: thrust + gravity + wind +
    # end-effector force. Thrust turns with the pitch inside a step, so the step's impulse is
    # compared with the trapezoidal rule, whose error is dt^2/12 |d2/dt2 U1 (-sin, cos)(pitch)|
    # <= dt^2/12 U1 (|pitch_acc| + pitch_rate^2); the bound is twice that, plus rounding.
    params = params_for(2)
    plant = PlanarModel(params)
    rng = np.random.default_rng(7)
    state = PlantState(np.array([0.0, 0.0, 0.05]), np.array([0.1, -0.2, 0.3]), np.array([-1.4, 0.6]),
                       np.array([0.5, -0.4]))
    for _ in range(300):
        inputs = PlantInputs(np.array([47.0 + rng.normal(), rng.normal(0, 0.2)]), rng.normal(size=2),
                             rng.normal(size=2), rng.normal(size=2))
        new = plant.step(state, inputs, DT)
        p0 = dyn.momentum_from_bodies(params, state.base_pose, state.q, state.base_twist, state.dq)[:2]
        p1 = dyn.momentum_from_bodies(params, new.base_pose, new.q, new.base_twist, new.dq)[:2]
        thrust = 0.5 * (thrust_wrench(inputs.actuation[0], 0, state.base_pose[2])
                        + thrust_wrench(inputs.actuation[0], 0, new.base_pose[2]))[:2]
        external = thrust + np.array([0.0, -params.total_mass * params.gravity]) + inputs.wind_force + inputs.ee_force
        pitch_acc = plant.base_acceleration(state, inputs)[2]
        bound = 2 * DT ** 2 / 12 * inputs.actuation[0] * (abs(pitch_acc) + state.base_twist[2] ** 2) + 1e-9
        np.testing.assert_allclose((p1 - p0) / DT, external, rtol=0, atol=bound)
        state = new


def _rk4_full(params, xi, xi_dot, dt):
    def f(y):
        n3 = len(y) // 2
        acc = dyn.forward_dynamics(params, y[:3], y[3:n3], y[n3:n3 + 3], y[n3 + 3:], np.zeros(n3))
        return np.concatenate([y[n3:], acc])

    y = np.concatenate([xi, xi_dot])
    k1 = f(y)
    k2 = f(y + 0.5 * dt * k1)
    k3 = f(y + 0.5 * dt * k2)
    k4 = f(y + dt * k3)
    y = y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return y[:len(xi)], y[len(xi):]


@pytest.mark.parametrize('n', [2, 3])
def test_full_forward_dynamics_conserves_energy(n):
    # Every degree of freedom free, zero torques, gravity on: kinetic + potential energy is
    # conserved. Over 2 s of RK4 at dt = 1e-3 the drift is ~1e-10 of the energy scale (a few
    # hundred J once the system has fallen); a wrong Coriolis or gravity term drifts by O(1) J.
    params = params_for(n)
    base_pose, q, twist, dq = random_state(np.random.default_rng(60 + n), n)
    xi, xi_dot = np.concatenate([base_pose, q]), np.concatenate([twist, 2.0 * dq])
    e0 = dyn.energy(params, xi[:3], xi[3:], xi_dot[:3], xi_dot[3:])
    energies = []
    for _ in range(2000):
        xi, xi_dot = _rk4_full(params, xi, xi_dot, DT)
        energies.append(dyn.energy(params, xi[:3], xi[3:], xi_dot[:3], xi_dot[3:]))
    kinetic_scale = 0.5 * params.total_mass * (params.gravity * 2.0) ** 2
    assert np.max(np.abs(np.array(energies) - e0)) < 1e-8 * kinetic_scale
    assert xi_dot[1] < -15.0  # it really fell for 2 s


def test_hover_feed_forward_holds_the_system_at_rest():
    # U1 = M g and U2 = the gravity moment about the base CoG (the hover feed-forward):
    # with the joints still and no disturbance nothing moves. Only rounding (~1e-16 g)
    # can act, which over 8 s moves the base by ~1e-13 m; the bound is 1e-9 m.
    params = params_for(2)
    plant = PlanarModel(params)
    q = np.array([-1.2, -0.5])   # CoG not under the base: U2 must balance a gravity moment
    state = plant.at_rest(np.zeros(3), q, ())
    u2 = dyn.gravity_forces(params, state.base_pose, q)[2]
    assert abs(u2) > 0.1
    inputs = PlantInputs(np.array([params.total_mass * params.gravity, u2]), np.zeros(2), np.zeros(2), np.zeros(2))
    for _ in range(8000):
        state = plant.step(state, inputs, DT)
    assert np.max(np.abs(state.base_pose)) < 1e-9
    assert np.max(np.abs(state.base_twist)) < 1e-9


def test_observation_torques_reproduce_the_motion():
    # tau published with the state: fed to the full forward dynamics together with the base
    # wrench, it gives back the commanded joint accelerations and the base acceleration.
    params = params_for(3)
    plant = PlanarModel(params)
    rng = np.random.default_rng(5)
    base_pose, q, twist, dq = random_state(rng, 3)
    state = PlantState(base_pose, twist, q, dq)
    inputs = PlantInputs(np.array([45.0, 0.2]), rng.normal(size=3), rng.normal(size=2), rng.normal(size=2))
    obs = plant.observe(state, inputs)
    wrench = thrust_wrench(inputs.actuation[0], inputs.actuation[1], base_pose[2])
    wrench[:2] += inputs.wind_force
    acc = dyn.forward_dynamics(params, base_pose, q, twist, dq, np.concatenate([wrench, obs.tau]), inputs.ee_force)
    np.testing.assert_allclose(acc, np.concatenate([obs.base_acceleration, inputs.ddq]), atol=1e-9)
    np.testing.assert_allclose(obs.ee_velocity, kin.ee_velocity(params, base_pose, q, twist, dq), atol=1e-12)
    np.testing.assert_allclose(obs.momentum, dyn.momentum(params, base_pose, q, twist, dq), atol=1e-12)
