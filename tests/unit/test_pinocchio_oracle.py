"""An outside oracle: pinocchio's CRBA, RNEA and ABA on the same planar system.

The planar base is the chain prismatic-x, prismatic-z, revolute, then the arm's
revolute joints. Pinocchio's rotation about +y turns +x toward -z, the opposite of
our angle convention, so every revolute axis is -y: the generalized coordinates
then coincide one to one with ours.
"""

from __future__ import annotations

import numpy as np
import pytest

pin = pytest.importorskip('pinocchio')

from uam_sim.models.planar.newton_euler import forward_recursion, inverse_dynamics  # noqa: E402

from model_states import params_for, random_state  # noqa: E402
from oracle import dynamics as dyn  # noqa: E402

AXIS = np.array([0.0, -1.0, 0.0])


def _inertia(mass, inertia_y, lever_x=0.0):
    # The out-of-plane inertias never enter planar motion; any positive values do.
    return pin.Inertia(mass, np.array([lever_x, 0.0, 0.0]), np.diag([0.01, inertia_y, 0.01]))


def build_model(params):
    model = pin.Model()
    model.gravity.linear = np.array([0.0, 0.0, -params.gravity])
    identity = pin.SE3.Identity()
    jx = model.addJoint(0, pin.JointModelPX(), identity, 'base_x')
    jz = model.addJoint(jx, pin.JointModelPZ(), identity, 'base_z')
    parent = model.addJoint(jz, pin.JointModelRevoluteUnaligned(AXIS), identity, 'base_pitch')
    model.appendBodyToJoint(parent, _inertia(params.uav.mass, params.uav.inertia), identity)
    x_o, z_o = params.uav.joint_offset
    placement = pin.SE3(np.eye(3), np.array([x_o, 0.0, z_o]))
    arm = params.arm
    for i in range(arm.n):
        parent = model.addJoint(parent, pin.JointModelRevoluteUnaligned(AXIS), placement, f'joint_{i + 1}')
        model.appendBodyToJoint(parent, _inertia(arm.masses[i], arm.inertias[i], arm.com_distances[i]), identity)
        placement = pin.SE3(np.eye(3), np.array([arm.lengths[i], 0.0, 0.0]))
    return model


@pytest.mark.parametrize('n', [2, 3])
def test_agrees_with_pinocchio(n):
    # Both are exact rigid-body algorithms in double precision; 1e-9 allows rounding only.
    params = params_for(n)
    model = build_model(params)
    data = model.createData()
    rng = np.random.default_rng(1000 + n)
    for _ in range(25):
        base_pose, q, twist, dq = random_state(rng, n)
        xi, xi_dot = np.concatenate([base_pose, q]), np.concatenate([twist, dq])
        mass = pin.crba(model, data, xi)
        mass = np.triu(mass) + np.triu(mass, 1).T
        np.testing.assert_allclose(dyn.mass_matrix(params, base_pose, q), mass, rtol=0, atol=1e-9)

        nonlinear = pin.rnea(model, data, xi, xi_dot, np.zeros(3 + n))
        ours = inverse_dynamics(params, forward_recursion(params, base_pose, twist, np.zeros(3), q, dq, np.zeros(n)))
        np.testing.assert_allclose(ours, nonlinear, rtol=0, atol=1e-9)

        acc = rng.normal(size=3 + n)
        tau = pin.rnea(model, data, xi, xi_dot, acc)
        np.testing.assert_allclose(
            inverse_dynamics(params, forward_recursion(params, base_pose, twist, acc[:3], q, dq, acc[3:])),
            tau, rtol=0, atol=1e-9)

        generalized = rng.normal(size=3 + n)
        np.testing.assert_allclose(dyn.forward_dynamics(params, base_pose, q, twist, dq, generalized),
                                   pin.aba(model, data, xi, xi_dot, generalized), rtol=0, atol=1e-9)
