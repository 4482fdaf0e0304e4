"""The test double of the plant-model interface (tests/doubles/point_mass.py) is a real model: its
momentum is conserved when nothing acts, its energy changes by the work of its actuation and joint
torques, the registry finds it by its import path, and its frames are its URDF and its kinematics
(the graph test runs it end to end: tests/graph/test_model_double.py)."""

from __future__ import annotations

import numpy as np
import pytest

from uam_sim.models.base import PlantInputs
from uam_sim.models.registry import make_model, model_class
from uam_sim.params import ParameterError, UamParams

from doubles.point_mass import PointMassModel, kinematics

DOUBLE = 'doubles.point_mass:PointMassModel'


def _momentum_and_cog(model: PointMassModel, state) -> tuple[np.ndarray, np.ndarray]:
    observation = model.observe(state, PlantInputs(np.zeros(2), np.zeros(model.n), np.zeros(2), np.zeros(2)))
    return observation.momentum, observation.cog_position


def _energy(model: PointMassModel, state) -> float:
    points, jacobians, _ = kinematics(model.chain, state.base_pose, state.q, state.dq)
    params = model.params
    kinetic = 0.5 * params.uav.mass * state.base_twist @ state.base_twist
    potential = params.gravity * params.uav.mass * state.base_pose[1]
    for mass, point, jacobian in zip(params.arm.masses, points, jacobians, strict=True):
        velocity = state.base_twist + jacobian @ state.dq
        kinetic += 0.5 * mass * velocity @ velocity
        potential += params.gravity * mass * point[1]
    return float(kinetic + potential)


def test_the_registry_resolves_a_model_by_its_import_path():
    assert model_class(DOUBLE) is PointMassModel
    model = make_model(UamParams(model=DOUBLE))
    assert model.dimensions.base_pose == ('x', 'z') and model.dimensions.actuation == ('fx', 'fz')
    with pytest.raises(ParameterError, match=r"plant.model: 'doubles.point_mass:Nothing': module "
                                             r"doubles.point_mass has no Nothing"):
        model_class('doubles.point_mass:Nothing')
    with pytest.raises(ParameterError,
                       match=r"plant.model: 'spherical' is not one of planar, spatial, or an import path"):
        model_class('spherical')


def test_with_nothing_acting_the_momentum_and_the_centre_of_mass_stay():
    # Zero gravity, no actuation: the arm swinging moves the base, not the whole system's CoG.
    model = PointMassModel(UamParams(gravity=0.0))
    state = model.at_rest(np.array([0.1, -0.2]), np.array([-1.2, 0.7]), ())
    _, cog = _momentum_and_cog(model, state)
    for k in range(300):
        ddq = np.array([10.0, -6.0]) * (1.0 if k < 200 else -0.5)
        state = model.step(state, PlantInputs(np.zeros(2), ddq, np.zeros(2), np.zeros(2)), 1e-3)
    momentum, later = _momentum_and_cog(model, state)
    assert np.abs(state.dq).max() > 1.0 and np.abs(state.base_twist).max() > 0.02   # it did move
    np.testing.assert_allclose(momentum, 0.0, atol=1e-12)
    np.testing.assert_allclose(later, cog, atol=1e-9)


def test_the_energy_changes_by_the_work_of_the_actuation_and_the_joint_torques():
    # dE/dt = F . v_B + tau . q_dot: tau from the torque map, so a wrong torque or base equation fails.
    model = PointMassModel(UamParams())
    state = model.at_rest(np.array([0.0, 0.0]), np.array([-1.3, 0.6]), ())
    inputs = PlantInputs(np.array([3.0, 50.0]), np.array([8.0, -5.0]), np.zeros(2), np.zeros(2))
    dt = 1e-4

    def power(s) -> float:
        tau = model.observe(s, inputs).tau
        return float(inputs.actuation @ s.base_twist + tau @ s.dq)

    for _ in range(500):
        state = model.step(state, inputs, dt)    # 50 ms away from rest, so that every term has a rate
    new = model.step(state, inputs, dt)
    work = 0.5 * dt * (power(state) + power(new))
    assert abs(work) > 1e-4
    assert _energy(model, new) - _energy(model, state) == pytest.approx(work, rel=1e-6)


def test_its_frames_are_its_urdf_and_its_kinematics():
    """The viewing methods (uam_sim.models.base.VIEWING): /tf's tree is its URDF's, the end-effector frame
    sits at its end-effector, joint_states names the URDF's movable joints."""
    import xml.etree.ElementTree as ElementTree

    from uam_sim.models.base import WORLD, world_placements
    from uam_sim.params import WindParams
    from uam_sim.recording.standard import check_drawn
    params = UamParams(model=DOUBLE)
    model = PointMassModel(params)
    check_drawn(params)
    rng = np.random.default_rng(5)
    poses, qs = rng.uniform(-1.0, 1.0, (10, 2)), rng.uniform(-np.pi, np.pi, (10, model.n))
    tracks = model.frames(poses, qs)
    robot = ElementTree.fromstring(model.description(WindParams()))
    assert {WORLD, *(t.child for t in tracks)} == {link.get('name') for link in robot.findall('link')}
    assert list(model.joint_names()) == [j.get('name') for j in robot.findall('joint') if j.get('type') != 'fixed']
    placed = world_placements(tracks)
    for k in range(10):
        ee = model.terms(poses[k], qs[k]).ee
        np.testing.assert_allclose(placed['end_effector'][0][k], [ee[0], 0.0, ee[1]], rtol=0, atol=1e-12)
    angle = qs.sum(axis=1)
    np.testing.assert_allclose(placed['end_effector'][1][:, :, 0], np.column_stack([np.cos(angle), 0 * angle,
                                                                                     np.sin(angle)]), atol=1e-12)
    np.testing.assert_allclose(model.ee_orientation(poses, qs)[:, [1, 3]],
                               np.column_stack([-np.sin(angle / 2), np.cos(angle / 2)]), atol=1e-15)
