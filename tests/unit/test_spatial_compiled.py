"""The spatial model's compiled interface (uam_sim.models.compiled, spatial/compiled.py), called from a
kernel as the CLIK's are: the same terms as SpatialModel.terms, and the momentum's rate it predicts from
the known wrench equal to H_b xi_b_dot + H_bm q_ddot + h_dot_0 of the plant's own base acceleration."""

from __future__ import annotations

import numpy as np
import pytest
from numba import njit

from uam_sim.models import compiled
from uam_sim.models.base import PlantInputs, PlantState
from uam_sim.models.spatial.model import SpatialModel, pitch_pose
from uam_sim.models.start import InitialParams
from uam_sim.params import UamParams


@njit(cache=True)   # compiled once per version of the sources (tools/env.sh's numba cache folder)
def through_the_interface(chain, pose, twist, q, dq, actuation):
    terms = compiled.terms(chain, pose, q)
    ee_drift, h_drift = compiled.zero_acceleration_terms(chain, pose, twist, q, dq)
    wrench = compiled.known_wrench(chain, pose, terms.cogs, actuation)
    p = terms.hb[0:3] @ twist + terms.hbm[0:3] @ dq
    return (terms, ee_drift, h_drift, wrench, compiled.momentum_rate(chain, wrench, twist, p),
            compiled.arm_offset_cost(chain, pose, terms.cogs))


def test_the_compiled_interface_predicts_the_plant():
    model = SpatialModel(UamParams())
    rng = np.random.default_rng(5)
    pose = pitch_pose(0.2, 1.0, 0.0)
    pose[3:] = pose[3:] + rng.normal(scale=0.1, size=4)
    pose[3:] /= np.linalg.norm(pose[3:])
    state = PlantState(pose, rng.normal(size=6), rng.uniform(-2.0, 0.0, 2), rng.normal(size=2))
    actuation = np.array([50.0, 0.2, -0.3, 0.1])
    ddq = rng.normal(size=2)
    terms, _, h_drift, _, rate, cost = through_the_interface(model.chain, state.base_pose, state.base_twist, state.q,
                                                             state.dq, actuation)
    expected = model.terms(state.base_pose, state.q)
    for ours, theirs in zip(terms, expected, strict=True):
        np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-14)
    seen = model.observe(state, PlantInputs(actuation, ddq, np.zeros(3), np.zeros(3)))
    predicted = terms.hb @ seen.base_acceleration + terms.hbm @ ddq + h_drift
    np.testing.assert_allclose(predicted, rate, rtol=0, atol=1e-10)
    arm_cog = model.chain.masses @ terms.cogs / model.chain.masses.sum()
    assert cost == pytest.approx(0.5 * np.sum((arm_cog[:2] - state.base_pose[:2]) ** 2), rel=1e-12)


def test_the_hover_command_balances_the_weight():
    model = SpatialModel(UamParams())
    start = model.initial_condition(InitialParams())
    state = model.at_rest(start.base_pose, start.q, start.actuation)
    seen = model.observe(state, PlantInputs(start.actuation, np.zeros(2), np.zeros(3), np.zeros(3)))
    np.testing.assert_allclose(seen.base_acceleration, 0.0, atol=1e-12)
    np.testing.assert_allclose(model.terms(start.base_pose, start.q).ee, [-0.12941, 0.0, -0.49902], atol=1e-9)
    wrench = through_the_interface(model.chain, state.base_pose, state.base_twist, state.q, state.dq,
                                   start.actuation)[3]
    np.testing.assert_allclose(wrench, 0.0, atol=1e-12)
