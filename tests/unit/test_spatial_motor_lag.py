"""The rotors' first-order lag (plant.rotors[i].time_constant; SpatialModel.lag): the thrusts follow
the command as f' = (f_c - f) / tau exactly at the steps, the step's impulse is the lagged thrust's
integral, and a vanishing lag is the ideal rotor."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from uam_sim.models.base import PlantInputs
from uam_sim.models.spatial.model import SpatialModel, pitch_pose
from uam_sim.models.spatial.params import SpatialParams
from uam_sim.models.start import InitialParams
from uam_sim.params import UamParams

DT = 1e-3


def lagged(tau: float, gravity: float = 9.81) -> SpatialModel:
    ideal = SpatialParams.from_planar(UamParams(), gravity=gravity)
    rotors = tuple(dataclasses.replace(rotor, time_constant=tau) for rotor in ideal.rotors)
    return SpatialModel(UamParams(), dataclasses.replace(ideal, rotors=rotors))


def inputs(model: SpatialModel, wrench: np.ndarray) -> PlantInputs:
    return PlantInputs(wrench, np.zeros(model.n), np.zeros(3), np.zeros(3))


def model_start() -> InitialParams:
    return InitialParams()


def test_the_thrusts_follow_a_step_of_the_command_as_a_first_order_lag():
    model = lagged(0.05)
    start = model.initial_condition(model_start())
    state = model.at_rest(start.base_pose, start.q, start.actuation)
    np.testing.assert_allclose(state.actuators, model.allocate(start.actuation).thrusts, rtol=1e-15)
    command = start.actuation + np.array([5.0, 0.1, -0.05, 0.02])
    target, before = model.allocate(command).thrusts, state.actuators.copy()
    for k in range(1, 101):
        state = model.step(state, inputs(model, command), DT)
        expected = target + (before - target) * math.exp(-k * DT / 0.05)
        np.testing.assert_allclose(state.actuators, expected, rtol=0, atol=1e-12)


def test_the_step_impulse_is_the_lagged_thrusts_integral():
    """Without gravity, wind or arm motion, from rest with the rotors idle, a thrust command along base z:
    the vertical momentum after one step is the integral of the lagged total thrust over it,
    f_c (dt - tau (1 - e^(-dt/tau))), and no other force acts."""
    tau = 0.02
    model = lagged(tau, gravity=0.0)
    level = pitch_pose(0.0, 0.0, 0.0)
    q = np.array([-1.2, -0.6])
    state = model.at_rest(level, q, np.zeros(4))
    np.testing.assert_array_equal(state.actuators, 0.0)
    command = np.array([30.0, 0.0, 0.0, 0.0])
    after = model.step(state, inputs(model, command), DT)
    impulse = command[0] * (DT - tau * (1.0 - math.exp(-DT / tau)))
    momentum = model.observe(after, inputs(model, command)).momentum
    np.testing.assert_allclose(momentum[2], impulse, rtol=1e-12)
    # the base starts to turn within the step (the arm's CoG is off the thrust line), tilting the thrust
    # by ~1e-9 rad: the horizontal momentum stays ~1e-9 of the vertical
    np.testing.assert_allclose(momentum[[0, 1]], 0.0, atol=1e-8 * impulse)


def test_a_vanishing_lag_is_the_ideal_rotor():
    ideal, fast = SpatialModel(UamParams()), lagged(1e-9)
    start = ideal.initial_condition(model_start())
    command = start.actuation + np.array([2.0, 0.05, 0.1, -0.02])
    a = ideal.at_rest(start.base_pose, start.q, start.actuation)
    b = fast.at_rest(start.base_pose, start.q, start.actuation)
    for _ in range(200):
        a, b = ideal.step(a, inputs(ideal, command), DT), fast.step(b, inputs(fast, command), DT)
    for x, y in ((a.base_pose, b.base_pose), (a.base_twist, b.base_twist), (a.q, b.q)):
        np.testing.assert_allclose(y, x, rtol=0, atol=1e-9)
    assert a.actuators.size == 0
