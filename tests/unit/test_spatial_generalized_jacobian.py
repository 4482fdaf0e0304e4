"""The spatial CLIKs' kinematic identities against pinocchio (tests/unit/oracle/spatial.py), on random
vehicles (1 to 6 joints, revolute and prismatic) and the reference vehicles:

- the momentum rows the CLIKs take (ModelTerms.hb, .hbm: h = H_b xi_b + H_bm q_dot, P and L about the
  base CoG in world axes) are pinocchio's centroidal momentum moved to the base CoG;
- the Generalized Jacobian J* = J - J_b H_b^-1 H_bm (Eq 10 in 3-D): with the base moving so that the
  momentum is zero, xi_b = -H_b^-1 H_bm q_dot, pinocchio's end-effector velocity is J* q_dot and its
  centroidal momentum is zero;
- the velocity-level CLIK's own step: the rates it commands move the free-floating end-effector as it
  wants (x_dot_des + K_P e)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from uam_clik.algorithms import make_clik
from uam_clik.params import ClikParams
from uam_clik.trajectory import Reference
from uam_sim.models.base import PlantState
from uam_sim.models.registry import make_model
from uam_sim.models.spatial.model import SpatialModel
from uam_sim.models.spatial.vehicle import load_vehicle
from uam_sim.models.start import InitialParams
from uam_sim.params import ModelErrorParams, UamParams
from uam_sim.sensors.noise import BaseState

from oracle.spatial import Oracle, random_state, random_vehicle

TOLERANCE = 1e-10
PLANTS = Path(__file__).resolve().parents[2] / 'config' / 'plants'


def pinocchio_velocity(oracle: Oracle, state: PlantState) -> tuple[np.ndarray, np.ndarray]:
    """(end-effector velocity (world axes), momentum (P, L about the base CoG, world axes)) of `state` by pinocchio."""
    pose = state.base_pose
    _, q_pin, v_pin = oracle.coordinates(state)
    model, data = oracle.pin, oracle.data
    pin.forwardKinematics(model, data, q_pin, v_pin)
    pin.updateFramePlacements(model, data)
    velocity = pin.getFrameVelocity(model, data, oracle.ee, pin.LOCAL_WORLD_ALIGNED).linear
    centroidal = pin.computeCentroidalMomentum(model, data, q_pin, v_pin)
    momentum = np.concatenate([centroidal.linear, centroidal.angular + np.cross(data.com[0] - pose[:3],
                                                                                centroidal.linear)])
    return velocity, momentum


def vehicles() -> list[tuple[str, SpatialModel]]:
    rng = np.random.default_rng(31)
    random = [(f'random_{n}_joints', SpatialModel(UamParams(), random_vehicle(rng, n))) for n in range(1, 7)]
    files = [(path.stem, SpatialModel(UamParams(), load_vehicle(path))) for path in sorted(PLANTS.glob('*.yaml'))]
    return random + files


@pytest.mark.parametrize('name, model', vehicles(), ids=lambda value: value if isinstance(value, str) else '')
def test_the_momentum_rows_and_the_generalized_jacobian_are_pinocchio_s(name, model):
    oracle, rng = Oracle(model), np.random.default_rng(8)
    for _ in range(20):
        state = random_state(rng, model)
        terms = model.terms(state.base_pose, state.q)
        _, momentum = pinocchio_velocity(oracle, state)
        np.testing.assert_allclose(terms.hb @ state.base_twist + terms.hbm @ state.dq, momentum, rtol=0,
                                   atol=TOLERANCE * max(1.0, np.abs(momentum).max()))
        # The base as the free-floating system moves it from rest (zero momentum):
        floating = np.linalg.solve(terms.hb, -terms.hbm @ state.dq)
        generalized = terms.jm - terms.jb @ np.linalg.solve(terms.hb, terms.hbm)
        free = PlantState(state.base_pose, floating, state.q, state.dq)
        velocity, momentum = pinocchio_velocity(oracle, free)
        np.testing.assert_allclose(velocity, generalized @ state.dq, rtol=0, atol=TOLERANCE)
        np.testing.assert_allclose(momentum, 0.0, rtol=0, atol=TOLERANCE)


def test_the_velocity_clik_commands_the_end_effector_velocity_it_wants():
    """The velocity-level CLIK's own step (Eq 20 in 3-D, its kernel), at rest with zero momentum, on the
    hexarotor's 6-DOF arm (three task rows, the minimum-norm rates): the free-floating system moved by its
    joint rates has the end-effector velocity x_dot_des + K_P e by pinocchio."""
    plant = UamParams(model='spatial', vehicle=str(PLANTS / 'hexarotor_wx250s.yaml'))
    model = make_model(plant)
    start = model.initial_condition(InitialParams(ee_start=(0.40, -0.50)))
    params = ClikParams(algorithm='velocity')
    clik = make_clik(params, plant, ModelErrorParams(mode='none'), None, start.q, 1e-3)
    ee = model.terms(start.base_pose, start.q).ee
    wanted, offset = np.array([0.05, -0.03, 0.02]), np.array([1e-3, 2e-3, -1e-3])
    out = clik.step(BaseState(start.base_pose, np.zeros(6)), start.actuation,
                    Reference(ee + offset, wanted, np.zeros(3)))
    assert not out.singular
    terms = model.terms(start.base_pose, start.q)
    floating = np.linalg.solve(terms.hb, -terms.hbm @ out.dq)
    velocity, momentum = pinocchio_velocity(Oracle(model), PlantState(start.base_pose, floating, start.q, out.dq))
    np.testing.assert_allclose(velocity, wanted + params.kp * offset, rtol=0, atol=TOLERANCE)
    np.testing.assert_allclose(momentum, 0.0, rtol=0, atol=TOLERANCE)
