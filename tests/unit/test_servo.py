"""The joint servos (uam_sim.models.servo): each rule on its own, the rules together on random
commands, the torque rule against the plant's own inverse dynamics, and a whole run."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.running.runner import run_scenario
from uam_sim.models import servo
from uam_sim.models.base import PlantInputs, PlantState
from uam_sim.models.planar.model import PlanarModel
from uam_sim.params import JointLimits, ParameterError, UamParams

DT = 1e-3
INF = math.inf


def table(lower=-INF, upper=INF, velocity=INF, acceleration=INF, torque=INF) -> np.ndarray:
    return np.array([[lower, upper, velocity, acceleration, torque]])


def one_joint(limits: np.ndarray, q: float, dq: float, ddq: float, braking: bool = False) -> tuple[float, int]:
    out, bits = servo.kinematic(limits, np.array([q]), np.array([dq]), np.array([ddq]), DT, braking)
    return float(out[0]), int(bits[0])


def test_each_kinematic_rule():
    # Velocity: the rate at the end of the step is the limit.
    x, bits = one_joint(table(velocity=5.0), 0.0, 4.0, 2000.0)
    assert 4.0 + x * DT == pytest.approx(5.0, abs=1e-12) and bits == servo.VELOCITY
    # Acceleration.
    assert one_joint(table(acceleration=50.0), 0.0, 0.0, -80.0) == (-50.0, servo.ACCELERATION)
    # End stop: a step that would pass the upper bound stops the joint (rate zero at the end) ...
    x, bits = one_joint(table(upper=1.0), 0.9985, 2.0, 0.0)
    assert 2.0 + x * DT == pytest.approx(0.0, abs=1e-12) and bits == servo.POSITION
    # ... or lands it on the bound when it is too close to stop before it.
    x, bits = one_joint(table(upper=1.0), 0.9995, 2.0, 0.0)
    assert 0.9995 + 2.0 * DT + 0.5 * x * DT ** 2 == pytest.approx(1.0, abs=1e-12) and bits == servo.POSITION
    # A joint resting on its stop is held there; one moving away is free.
    assert one_joint(table(lower=-1.0), -1.0, 0.0, -5.0) == (0.0, servo.POSITION)
    assert one_joint(table(lower=-1.0), -1.0, 0.0, 5.0) == (5.0, 0)
    # The controller's braking envelope: sqrt(2 a d) toward a bound 0.01 rad away at 50 rad/s^2.
    x, bits = one_joint(table(upper=1.0, acceleration=50.0), 0.99, 1.02, 0.0, braking=True)
    assert 1.02 + x * DT == pytest.approx(1.0, abs=1e-12) and bits == servo.POSITION


def test_rules_together_on_random_commands():
    rng = np.random.default_rng(4)
    n = 3
    limits = np.tile([-1.5, 0.5, 4.0, 60.0, INF], (n, 1))
    for _ in range(3000):
        q = rng.uniform(-1.5, 0.5, n)
        dq = rng.uniform(-4.0, 4.0, n)
        ddq = rng.normal(0.0, 200.0, n)
        for braking in (False, True):
            out, bits = servo.kinematic(limits, q, dq, ddq, DT, braking)
            end = q + dq * DT + 0.5 * out * DT ** 2
            stopped = (bits & servo.POSITION) != 0
            # The end stop holds whatever the other rules say; the rest hold unless it overrode them.
            assert np.all(end <= 0.5 + 1e-12) and np.all(end >= -1.5 - 1e-12)
            free = ~stopped
            assert np.all(np.abs(out[free]) <= 60.0 + 1e-9)
            assert np.all(np.abs(dq[free] + out[free] * DT) <= 4.0 + 1e-9)
            untouched = bits == 0
            assert np.array_equal(out[untouched], ddq[untouched])   # bit for bit


@pytest.mark.parametrize('n', [2, 3])
def test_torque_rule_against_the_inverse_dynamics(n):
    """The torque-limited acceleration, put through the plant's own inverse dynamics (observe),
    gives exactly the limit on the limited joints and at most it on the others."""
    params = UamParams() if n == 2 else load_scenario('config/scenarios/fig13_acc_3dof.yaml').plant
    plant = PlanarModel(params)
    rng = np.random.default_rng(n)
    limits = np.tile([-INF, INF, INF, INF, 0.8], (n, 1))
    limited_any = 0
    for _ in range(50):
        state = PlantState(np.array([0.1, 2.0, rng.uniform(-0.2, 0.2)]), rng.normal(0, 0.3, 3),
                           rng.uniform(-2.5, -0.5, n), rng.normal(0, 1.0, n))
        inputs = PlantInputs(np.array([rng.uniform(40, 52), rng.normal(0, 0.5)]), rng.normal(0, 40.0, n),
                             rng.normal(0, 2, 2), rng.normal(0, 2, 2))
        applied, bits = servo.apply(plant, limits, state, inputs, DT)
        tau = plant.observe(state, applied).tau
        limited = (bits & servo.TORQUE) != 0
        limited_any += limited.any()
        assert np.all(np.abs(tau) <= 0.8 + 1e-9)
        np.testing.assert_allclose(np.abs(tau[limited]), 0.8, rtol=1e-9)
        np.testing.assert_array_equal(applied.ddq[~limited], inputs.ddq[~limited])
    assert limited_any > 10


def test_torque_map_is_the_inverse_dynamics():
    plant, rng = PlanarModel(UamParams()), np.random.default_rng(9)
    state = PlantState(np.array([0.0, 1.0, 0.1]), rng.normal(0, 0.3, 3), np.array([-1.2, -0.9]), rng.normal(0, 1, 2))
    inputs = PlantInputs(np.array([47.0, 0.2]), rng.normal(0, 30, 2), np.array([1.0, -0.5]), np.array([-3.0, 0.0]))
    a, b = plant.torque_map(state, inputs)
    np.testing.assert_allclose(a @ inputs.ddq + b, plant.observe(state, inputs).tau, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(a, a.T, atol=1e-12)                 # an effective inertia ...
    assert np.all(np.linalg.eigvalsh(a) > 0)                        # ... positive definite


def test_a_run_with_limits_keeps_them_and_the_controller_stays_with_the_plant():
    """fig12_acc with the velocity and acceleration limits tight enough to act: every recorded
    state keeps them, the plant's servo never has to act (the CLIK kept its commands inside),
    and the CLIK's own joint angles stay the plant's."""
    scenario = load_scenario('config/scenarios/fig12_acc.yaml', [
        'plant.joint_limits.velocity=0.5', 'plant.joint_limits.acceleration=8', 'trajectory.t_post=0.5'])
    state, command, status = (run_scenario(scenario).topics[t] for t in
                              ('uam/state', 'uam/joint_command', 'uam/clik_status'))
    assert np.abs(state['dq']).max() <= 0.5 + 1e-9 and np.abs(state['ddq']).max() <= 8 + 1e-9
    assert (status['saturation'] & servo.VELOCITY).any() and (status['saturation'] & servo.ACCELERATION).any()
    assert not state['saturation'].any()
    np.testing.assert_allclose(command['q'][:-1], state['q'][1:], rtol=0, atol=1e-9)
    # The same limits unknown to the CLIK: now the plant's servo acts.
    unaware = load_scenario('config/scenarios/fig12_acc.yaml', [
        'plant.joint_limits.velocity=0.5', 'plant.joint_limits.acceleration=8', 'trajectory.t_post=0.5',
        'clik.respect_limits=false'])
    topics = run_scenario(unaware).topics
    assert topics['uam/state']['saturation'].any() and not topics['uam/clik_status']['saturation'].any()


def test_no_limits_by_default_and_the_servo_stays_out():
    assert not UamParams().joint_limits.any
    topics = run_scenario(load_scenario('config/scenarios/fig10_vel_impulse.yaml', ['trajectory.t_post=0.1'])).topics
    assert not topics['uam/state']['saturation'].any() and topics['uam/state']['saturation'].shape[1] == 2


@pytest.mark.parametrize('limits, message', [
    ({'velocity': [1.0, 2.0, 3.0]}, 'plant.joint_limits.velocity: expected 2 values (one per joint)'),
    ({'torque': -1.0}, 'plant.joint_limits.torque[0]: -1 is outside the allowed range (0, inf]'),
    ({'position': [[0.0, -1.0], None]}, 'plant.joint_limits.position[0]: the lower limit 0 must be below'),
    ({'position': [1.0, 2.0, 3.0]}, 'plant.joint_limits.position: expected 2 pairs [lower, upper]'),
    ({'acceleration': 'fast'}, 'plant.joint_limits.acceleration: expected 2 values'),
])
def test_bad_limits_are_named(limits, message):
    with pytest.raises(ParameterError, match=re.escape(message)):
        UamParams(joint_limits=JointLimits(**limits))


def test_limit_forms():
    limits = UamParams(joint_limits=JointLimits(position=[-3.0, 0.0], velocity=[None, 2.0], torque=INF)).joint_limits
    assert limits.position == ((-3.0, 0.0), (-3.0, 0.0)) and limits.velocity == (INF, 2.0) and limits.torque == ()
    # A ROS parameter holds the pairs as 2n numbers; they read back as the pairs.
    flat = UamParams(joint_limits=JointLimits(position=(-3.0, 0.0, None, 1.0))).joint_limits
    assert flat.position == ((-3.0, 0.0), (-INF, 1.0))
