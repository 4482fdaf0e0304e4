"""The URDF generated from the plant parameters is the plant: pinocchio loads it, its joint
positions are the generalized coordinates, and its mass matrix, inverse dynamics and
end-effector position equal the project's own (the oracle's Jacobian H and the chain
recursion) at random states."""

from __future__ import annotations

import xml.etree.ElementTree as ElementTree

import numpy as np
import pytest

pin = pytest.importorskip('pinocchio')

from uam_sim.models.planar.newton_euler import forward_recursion, inverse_dynamics, positions  # noqa: E402
from uam_sim.models.planar.urdf import END_EFFECTOR, joint_names, link_names, urdf  # noqa: E402
from uam_sim.params import JointLimits, UamParams  # noqa: E402

from model_states import params_for, random_state  # noqa: E402
from oracle import dynamics as dyn  # noqa: E402


@pytest.mark.parametrize('n', [1, 2, 3, 6])
def test_urdf_is_the_plant(n):
    # Both sides are exact rigid-body algorithms in double precision; 1e-9 allows rounding only.
    params = params_for(n)
    model = pin.buildModelFromXML(urdf(params))
    model.gravity.linear = np.array([0.0, 0.0, -params.gravity])
    data = model.createData()
    assert model.nq == model.nv == 3 + n
    assert tuple(model.names[1:]) == joint_names(n)
    ee_frame = model.getFrameId(END_EFFECTOR)
    rng = np.random.default_rng(2000 + n)
    for _ in range(20):
        base_pose, q, twist, dq = random_state(rng, n)
        xi, xi_dot, xi_ddot = np.concatenate([base_pose, q]), np.concatenate([twist, dq]), rng.normal(size=3 + n)
        mass = pin.crba(model, data, xi)
        mass = np.triu(mass) + np.triu(mass, 1).T
        np.testing.assert_allclose(mass, dyn.mass_matrix(params, base_pose, q), rtol=0, atol=1e-9)
        motion = forward_recursion(params, base_pose, twist, xi_ddot[:3], q, dq, xi_ddot[3:])
        np.testing.assert_allclose(pin.rnea(model, data, xi, xi_dot, xi_ddot), inverse_dynamics(params, motion),
                                   rtol=0, atol=1e-9)
        pin.framesForwardKinematics(model, data, xi)
        chain = positions(params, base_pose, q)
        tip = data.oMf[ee_frame].translation
        np.testing.assert_allclose(tip, [chain.ee[0], 0.0, chain.ee[1]], rtol=0, atol=1e-12)
        for i, link in enumerate(link_names(n)[1:]):
            origin = data.oMf[model.getFrameId(link)].translation
            np.testing.assert_allclose(origin, [chain.joints[i][0], 0.0, chain.joints[i][1]], rtol=0, atol=1e-12)


def test_urdf_names_every_body_once():
    robot = ElementTree.fromstring(urdf(params_for(3)))
    links = [link.get('name') for link in robot.iter('link')]
    joints = [joint.get('name') for joint in robot.iter('joint')]
    assert len(set(links)) == len(links) and len(set(joints)) == len(joints)
    assert set(link_names(3)) | {END_EFFECTOR, 'world'} <= set(links)
    assert [j.get('name') for j in robot.iter('joint') if j.get('type') != 'fixed'] == list(joint_names(3))


def test_the_joint_limits_are_in_the_urdf():
    params = UamParams(joint_limits=JointLimits(position=[[-3.0, 0.0], None], velocity=5.55, torque=[7.3, None]))
    joints = {j.get('name'): j.find('limit').attrib for j in ElementTree.fromstring(urdf(params)).iter('joint')
              if j.find('limit') is not None}
    assert joints['joint_1'] == {'lower': '-3.0', 'upper': '0.0', 'effort': '7.3', 'velocity': '5.55'}
    assert joints['joint_2'] == {'lower': '-1000000000.0', 'upper': '1000000000.0', 'effort': '1000000000.0',
                                 'velocity': '5.55'}
    model = pin.buildModelFromXML(urdf(params))
    assert model.lowerPositionLimit[3] == -3.0 and model.upperPositionLimit[3] == 0.0
