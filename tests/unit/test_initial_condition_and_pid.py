"""The initial configuration (Sec 4) and the PID hover controller (Eq 2)."""

from __future__ import annotations

import numpy as np
import pytest

from uam_sim.control.pid_hover import PidGains, PidHover
from uam_sim.models.base import PlantInputs
from uam_sim.models.planar.initial_condition import InitialConditionError, initial_condition, solve_initial_condition
from uam_sim.models.planar.model import PlanarModel
from uam_sim.models.start import InitialParams
from uam_sim.params import ArmParams, ParameterError, UamParams

from oracle.dynamics import gravity_forces
from oracle.kinematics import configuration, system_cog

START = (-0.12941, -0.49902)


@pytest.mark.parametrize('n', [2, 3])
def test_start_posture_is_aligned_and_in_equilibrium(n):
    params = UamParams(arm=ArmParams.uniform(n))
    ic = solve_initial_condition(params, START)
    config = configuration(params, ic.base_pose, ic.q)
    np.testing.assert_allclose(config.ee, START, atol=1e-9)
    assert abs(system_cog(params, config)[0] - ic.base_pose[0]) <= 0.005
    jm = PlanarModel(params).terms(ic.base_pose, ic.q).jm
    assert np.sqrt(np.linalg.det(jm @ jm.T)) > 1e-3
    assert ic.actuation[0] == pytest.approx(params.total_mass * 9.81)
    assert ic.actuation[1] == pytest.approx(gravity_forces(params, ic.base_pose, ic.q)[2], abs=1e-15)
    # Hover: with the feed-forward the system stays put (drift < 1e-9 m over 1 s).
    plant = PlanarModel(params)
    state = plant.at_rest(ic.base_pose, ic.q, ic.actuation)
    for _ in range(1000):
        state = plant.step(state, PlantInputs(ic.actuation, np.zeros(n), np.zeros(2), np.zeros(2)), 1e-3)
    assert np.max(np.abs(state.base_pose - ic.base_pose)) < 1e-9


def test_two_link_alignment_closed_form():
    # With a_i = l_i / 2, equal masses and x_o = 0, alignment means 3 cos th1 + cos th2 = 0.
    # START is that posture rounded to 10 um, which leaves ~2e-5 here (1e-7 m of CoG offset).
    ic = solve_initial_condition(UamParams(), START)
    th1, th2 = ic.q[0], ic.q[0] + ic.q[1]
    assert abs(3 * np.cos(th1) + np.cos(th2)) < 1e-4
    np.testing.assert_allclose(np.degrees(th1), -75.0, atol=1e-2)


def test_out_of_reach_and_unalignable_starts_fail_clearly():
    with pytest.raises(InitialConditionError, match=r'out of reach: 0\.9\d+ m from joint 1, arm reach 0\.500 m'):
        solve_initial_condition(UamParams(), (0.0, -1.0))
    # Straight below joint 1 at 0.3 m: reachable, but a 2-link arm can only put the CoG
    # under the base there with the elbow folded, which is far from aligned.
    with pytest.raises(InitialConditionError, match='no joint configuration puts the end-effector'):
        solve_initial_condition(UamParams(), (0.25, -0.3))


def test_pid_equilibrium_and_signs():
    pid = PidHover(PidGains(), 47.088, 0.01)
    assert pid.update([0.0, 0.0, 0.0], [0.0, 0.0, 0.0], 1e-3).actuation.tolist() == [47.088, 0.01]
    pid = PidHover(PidGains(), 47.088, 0.0)
    u1, u2 = pid.update([0.0, 0.1, 0.02], [0.0, 0.5, 0.3], 1e-3).actuation
    # Above the reference and rising: less thrust; pitched and pitching up: negative torque.
    assert u1 == pytest.approx(47.088 - 37 * 0.1 - 18 * 0.5 - 8 * 0.1e-3)
    assert u2 == pytest.approx(-40 * 0.02 - 3 * 0.3 - 35 * 0.02e-3)
    pid.update([0.0, 0.1, 0.02], [0.0, 0.0, 0.0], 1e-3)
    assert pid.integral_z == pytest.approx(0.2e-3)


def test_the_base_position_loop_tilts_toward_the_reference():
    # x beyond the reference (or moving away from it): a larger pitch reference, i.e. a more
    # negative torque, which by m x_ddot = -U1 sin(pitch) pushes the base back toward -x.
    plain = PidHover(PidGains(), 47.088, 0.0)
    loop = PidHover(PidGains(control_x=True), 47.088, 0.0, x_ref=0.1)
    # The paper: x ignored.
    assert plain.update([0.3, 0.0, 0.0], [0.2, 0.0, 0.0], 1e-3).actuation.tolist() == [47.088, 0.0]
    _, u2 = loop.update([0.3, 0.0, 0.0], [0.2, 0.0, 0.0], 1e-3).actuation
    tilt = 0.2 * 0.2 + 0.3 * 0.2
    assert u2 == pytest.approx(40 * tilt + 35 * tilt * 1e-3)
    far = PidHover(PidGains(control_x=True), 47.088, 0.0)
    _, u2 = far.update([-50.0, 0.0, 0.0], [0.0, 0.0, 0.0], 1e-3).actuation
    assert u2 == pytest.approx(-(40 + 35e-3) * 0.3)     # the tilt asked for is clipped at max_tilt
    with pytest.raises(ParameterError, match=r'pid.max_tilt: 2 is outside the allowed range \[0, 1\]'):
        PidGains(max_tilt=2.0)
    with pytest.raises(ParameterError, match="pid.control_x: expected true or false, got 'yes'"):
        PidGains(control_x='yes')


def test_a_given_posture_is_the_solved_one_and_must_reach_the_start():
    params = UamParams()
    solved = solve_initial_condition(params, InitialParams().ee_start)
    given = initial_condition(params, InitialParams(q=tuple(solved.q)))
    assert given.actuation.tolist() == solved.actuation.tolist()
    np.testing.assert_array_equal(given.q, solved.q)
    assert initial_condition(params, InitialParams()).q.tolist() == solved.q.tolist()
    moved = r'initial.q: puts the end-effector at \(-0.088928, -0.509946\), not at initial.ee_start'
    with pytest.raises(ParameterError, match=moved):
        initial_condition(params, InitialParams(q=(solved.q[0] + 0.1, solved.q[1])))
    with pytest.raises(ParameterError, match='initial.q: expected 2 joint angles'):
        initial_condition(params, InitialParams(q=(0.1, 0.2, 0.3)))
