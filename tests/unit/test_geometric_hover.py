"""The geometric controller on SE(3) (uam_sim.control.geometric; pid.controller: se3): its start is an
equilibrium, its attitude error is SO(3)'s, it brings a tilted base back, and it flies the spatial
scenarios as the spatial PID does."""

from __future__ import annotations

import math

import numpy as np
import pytest

from uam_bringup.configuration.paths import scenario_dir
from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.running.runner import run_scenario
from uam_sim.control.geometric import GeometricHover, rotation, vee
from uam_sim.control.pid_hover import PidGains
from uam_sim.control.registry import make_hover
from uam_sim.models.base import PlantInputs
from uam_sim.models.planar.model import PlanarModel
from uam_sim.models.spatial.model import SpatialModel
from uam_sim.models.start import InitialParams
from uam_sim.params import ParameterError, UamParams

DT = 1e-3
SE3 = PidGains(controller='se3')


def test_the_start_is_an_equilibrium():
    model = SpatialModel(UamParams())
    start = model.initial_condition(InitialParams())
    command = make_hover(model, SE3, start).update(start.base_pose, np.zeros(6), DT).actuation
    np.testing.assert_allclose(command, start.actuation, rtol=1e-14, atol=1e-14)


def test_the_attitude_error_is_so3s():
    """e_R = vee(R_d^T R - R^T R_d) / 2 is sin(angle) times the axis of R_d^T R: a rotation about one
    axis by 0.3 rad gives sin(0.3) along it, whatever the yaw."""
    for axis in np.eye(3):
        angle = 0.3
        w, xyz = math.cos(angle / 2), math.sin(angle / 2) * axis
        r = rotation(np.array([w, *xyz]))
        np.testing.assert_allclose(0.5 * vee(r - r.T), math.sin(angle) * axis, atol=1e-15)


def test_a_tilted_base_comes_back_level_and_home():
    """The octocopter with its arm still, started 16 degrees off level (about x and y at once): under the
    controller it levels (within 1e-3 rad after 5 s), never strays 10 cm and comes back within 1 cm."""
    model = SpatialModel(UamParams())
    start = model.initial_condition(InitialParams())
    pid = make_hover(model, SE3, start)
    tilt = np.array([math.cos(0.1), math.sin(0.1), math.sin(0.1), 0.0])
    tilt /= np.linalg.norm(tilt)
    w0, v0 = start.base_pose[3], start.base_pose[4:7]
    w1, v1 = tilt[0], tilt[1:]
    quaternion = np.array([w0 * w1 - v0 @ v1, *(w0 * v1 + w1 * v0 + np.cross(v0, v1))])
    state = model.at_rest(np.concatenate([start.base_pose[:3], quaternion]), start.q, start.actuation)
    farthest = 0.0
    for _ in range(5000):
        command = pid.update(state.base_pose, state.base_twist, DT).actuation
        state = model.step(state, PlantInputs(command, np.zeros(model.n), np.zeros(3), np.zeros(3)), DT)
        farthest = max(farthest, float(np.linalg.norm(state.base_pose[:3] - start.base_pose[:3])))
    level = rotation(state.base_pose[3:7])[:, 2]
    assert math.acos(min(1.0, level[2])) < 1e-3
    assert farthest < 0.1 and np.linalg.norm(state.base_pose[:3] - start.base_pose[:3]) < 0.01


def test_the_spatial_hover_flies_under_it():
    record = run_scenario(load_scenario(scenario_dir() / 'spatial_hover.yaml', ['pid.controller=se3']))
    assert record.verdict.completed, record.verdict.reason
    state, reference = record.topics['uam/state'], record.topics['uam/ee_reference']
    error = np.linalg.norm(state['ee_position'] - reference['position'], axis=1)
    assert error.max() < record.scenario.claim.max_error
    assert np.abs(state['base_pose'][:, :3] - state['base_pose'][0, :3]).max() < 0.05


def test_it_refuses_a_model_it_cannot_hold():
    planar = PlanarModel(UamParams())
    with pytest.raises(ParameterError, match='pid.controller: se3 commands the body wrench'):
        make_hover(planar, SE3, planar.initial_condition(InitialParams()))
    with pytest.raises(ParameterError, match="pid.controller: 'lqr' is not one of"):
        make_hover(planar, PidGains(controller='lqr'), planar.initial_condition(InitialParams()))
    assert isinstance(make_hover(SpatialModel(UamParams()), SE3,
                                 SpatialModel(UamParams()).initial_condition(InitialParams())), GeometricHover)
