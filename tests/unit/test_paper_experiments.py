"""The paper's experiments in-process: discretization error of the exact model, the
closed-loop claims, the impulse responses, determinism and failure verdicts."""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np
import pytest
import yaml

from uam_bringup.analysis.judgement import holds, judge
from uam_bringup.analysis.metrics import ErrorStats, ee_error, impulse_response
from uam_bringup.analysis.report import PAPER_SCENARIOS
from uam_bringup.analysis.score import score_recording
from uam_bringup.configuration.claim import Claim
from uam_bringup.configuration.run_info import RunInfo
from uam_bringup.configuration.scenario import load_scenario, scenario_from_mapping
from uam_bringup.running.runner import run_scenario
from uam_sim.params import ParameterError, to_mapping

from oracle.dynamics import mass_matrix
from oracle.kinematics import ee_jacobians

SCENARIOS = Path(__file__).resolve().parents[2] / 'config' / 'scenarios'
PAPER = PAPER_SCENARIOS


@functools.cache
def paper_run(name: str, *overrides: str):
    return run_scenario(load_scenario(SCENARIOS / f'{name}.yaml', overrides))


def path_and_hold(record):
    steps, e = ee_error(record.topics)
    t = steps * record.scenario.dt
    on_path = t < record.scenario.trajectory.t_path
    return t, e, ErrorStats.of(e[on_path]), ErrorStats.of(e[~on_path])


def _exact_open_loop(algorithm: str, dt: float):
    return run_scenario(scenario_from_mapping({
        'name': 'exact', 'dt': dt, 'wind': {'enabled': False}, 'noise': {'enabled': False},
        'model_error': {'mode': 'none'}, 'clik': {'algorithm': algorithm, 'kp': 0.0, 'kd': 0.0},
        'trajectory': {'t_path': 2.0, 't_post': 0.5}}))


def _total_variation(x: np.ndarray) -> float:
    return float(np.sum(np.linalg.norm(np.diff(x, axis=0), axis=1)))


def _error_bound(record) -> float:
    """Leading-order bound of the open-loop error with the exact model (docs/controllers.md).

    Both schemes are exact at the sample instants and first order in between:
    velocity level: the joint rate ramps over the step (a half-step lag, <= dt/2 max|v_des|)
    and Eq 14 integrates h_dot by the left rectangle rule (|dh| <= dt TV(h_dot)), which
    moves the end-effector by at most T G |dh|, G = max ||J_b H_b^-1||;
    acceleration level: q_ddot is held over the step, so the end-effector acceleration
    departs from the desired one by at most dt (jerk of both) and the position by
    dt T (TV(a_e) + TV(a_des)).
    """
    dt, T = record.scenario.dt, record.scenario.duration
    state, reference = record.topics['uam/state'], record.topics['uam/ee_reference']
    if record.scenario.clik.algorithm == 'velocity':
        gain = max(np.linalg.norm(ee_jacobians(record.scenario.plant, pose, q)[0]
                                  @ np.linalg.inv(mass_matrix(record.scenario.plant, pose, q)[:3, :3]), 2)
                   for pose, q in zip(state['base_pose'][::20], state['q'][::20], strict=True))
        h_dot = np.diff(state['momentum'], axis=0) / dt
        return dt * (0.5 * np.linalg.norm(reference['velocity'], axis=1).max() + T * gain * _total_variation(h_dot))
    ee_acc = np.diff(state['ee_velocity'], axis=0) / dt
    return dt * T * (_total_variation(ee_acc) + _total_variation(reference['acceleration']))


@pytest.mark.parametrize('algorithm', ['velocity', 'acceleration'])
def test_exact_model_open_loop_is_first_order(algorithm):
    # Exact model, no wind, no noise, K_P = K_D = 0: the error comes from the time
    # discretization alone. It stays within the derived bound and halves with the step.
    errors = []
    for dt in (1e-3, 5e-4, 2.5e-4):
        record = _exact_open_loop(algorithm, dt)
        _, e = ee_error(record.topics)
        assert e.max() < _error_bound(record)
        errors.append(e.max())
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    np.testing.assert_allclose(ratios, 2.0, rtol=0.05)
    assert errors[0] < 1e-3


@pytest.mark.parametrize('name, bound', [('fig08_vel', 0.005), ('fig09_vel_3dof', 0.005)])
def test_velocity_level_tracks_under_5mm_most_of_the_time(name, bound):
    _, _, path, hold = path_and_hold(paper_run(name))
    assert path.fraction_under > 0.9 and hold.fraction_under > 0.9
    assert path.max < 2 * bound


def test_acceleration_level_max_error_below_4mm_and_smoother():
    t, e, path, hold = path_and_hold(paper_run('fig12_acc'))
    assert max(path.max, hold.max) < 0.004
    _, e_vel, _, _ = path_and_hold(paper_run('fig08_vel'))
    # Smoother: the step-to-step change of the error is smaller than at velocity level.
    assert np.std(np.diff(e)) < 0.5 * np.std(np.diff(e_vel))


def test_three_dof_acceleration_level_is_acceptable():
    _, _, path, hold = path_and_hold(paper_run('fig13_acc_3dof'))
    assert max(path.max, hold.max) < 0.004


@pytest.mark.parametrize('open_loop, closed_loop', [('fig07_vel_open', 'fig08_vel'), ('fig11_acc_open', 'fig12_acc')])
def test_open_loop_fails_to_track(open_loop, closed_loop):
    _, e_open, path_open, hold_open = path_and_hold(paper_run(open_loop))
    _, _, path_closed, _ = path_and_hold(paper_run(closed_loop))
    assert path_open.max > 10 * path_closed.max
    assert hold_open.max > 0.02            # the error has grown to centimetres
    assert e_open[-1] > e_open[len(e_open) // 4]


def test_acceleration_level_rejects_the_impulse():
    record = paper_run('fig14_acc_impulse')
    t, e, _, _ = path_and_hold(record)
    response = impulse_response(t, e, 7.0)
    assert response.peak > 0.005 and response.settling_time is not None
    assert response.settling_time < 3.0
    assert e[-1] < 1e-4


def test_velocity_level_keeps_a_steady_error_after_the_impulse():
    # The paper reports settling under 0.1 mm; by Eq 14 the unknown impulse stays in the
    # propagated momentum forever, so with P-only feedback the error settles at a few mm
    # instead (docs/controllers.md). The correction toward Eq 6 removes it.
    t, e, _, _ = path_and_hold(paper_run('fig10_vel_impulse'))
    assert impulse_response(t, e, 7.0).settling_time is None
    assert 0.001 < e[-1] < 0.02 and abs(e[-1] - e[-1000]) < 1e-4
    t, e, _, _ = path_and_hold(paper_run('fig10_vel_impulse', 'clik.momentum_gain=5.0'))
    response = impulse_response(t, e, 7.0)
    assert response.settling_time is not None and response.settling_time < 3.0


def test_large_impulse_drives_the_arm_singular_and_the_run_fails():
    record = paper_run('fig10_vel_impulse', 'impulses=[{start: 7.0, peak: 80.0}]', 'trajectory.t_post=3.0')
    assert not record.verdict.completed
    assert 'arm singular from t = 7.' in record.verdict.reason
    for topic in ('uam/joint_command', 'uam/clik_status'):
        for values in record.topics[topic].values():
            assert np.all(np.isfinite(values))


def test_same_seed_same_numbers_other_seed_other_numbers():
    base = {'name': 'short', 'trajectory': {'t_path': 0.5, 't_post': 0.0}}
    a, b = (run_scenario(scenario_from_mapping({**base, 'seed': 3})) for _ in range(2))
    c = run_scenario(scenario_from_mapping({**base, 'seed': 4}))
    for topic, fields in a.topics.items():
        for name, values in fields.items():
            np.testing.assert_array_equal(values, b.topics[topic][name])
    assert not np.array_equal(a.topics['uam/measured']['base_pose'], c.topics['uam/measured']['base_pose'])
    assert not np.array_equal(a.topics['uam/disturbance']['wind_force'], c.topics['uam/disturbance']['wind_force'])


def test_record_layout():
    record = paper_run('fig12_acc')
    n = record.scenario.steps
    for topic in ('uam/state', 'uam/disturbance', 'uam/measured', 'uam/thrust', 'uam/joint_command',
                  'uam/ee_reference', 'uam/clik_status'):
        np.testing.assert_array_equal(record.topics[topic]['step'], np.arange(n + 1))
    assert record.verdict.completed and record.verdict.reason == 'completed'


def test_every_paper_scenario_loads():
    for name in PAPER:
        scenario = load_scenario(SCENARIOS / f'{name}.yaml')
        assert scenario.name == name and scenario.claim.text
        assert scenario.model_error.mode == 'max'
        assert scenario.clik.algorithm == ('velocity' if '_vel' in name else 'acceleration')
        assert scenario.plant.arm.n == (3 if '3dof' in name else 2)


def test_overrides_and_errors():
    scenario = load_scenario(SCENARIOS / 'fig12_acc.yaml', ['clik.kp=50', 'wind.enabled=false'], seed=9)
    assert scenario.clik.kp == 50.0 and not scenario.wind.enabled and scenario.seed == 9
    with pytest.raises(ParameterError, match="clik.algorithm: 'jerk' is not one of velocity, acceleration"):
        load_scenario(SCENARIOS / 'fig12_acc.yaml', ['clik.algorithm=jerk'])
    with pytest.raises(ParameterError, match='unknown key clik.kpp'):
        load_scenario(SCENARIOS / 'fig12_acc.yaml', ['clik.kpp=50'])
    with pytest.raises(ParameterError, match=r'uav.mass: -1 is outside the allowed range'):
        load_scenario(SCENARIOS / 'fig12_acc.yaml', ['plant.uav.mass=-1'])
    with pytest.raises(ParameterError, match='expected key=value'):
        load_scenario(SCENARIOS / 'fig12_acc.yaml', ['clik.kp'])


# The verdict of each paper experiment against the claim in its scenario file (seed 1), as
# docs/results.md states it; the claims' thresholds live next to their text in the files.
VERDICTS = {'fig07_vel_open': 'reproduced', 'fig08_vel': 'reproduced', 'fig09_vel_3dof': 'reproduced',
            'fig10_vel_impulse': 'not reproduced', 'fig11_acc_open': 'reproduced', 'fig12_acc': 'reproduced',
            'fig13_acc_3dof': 'partly', 'fig14_acc_impulse': 'partly'}


def test_claims_of_the_scenario_files_judge_the_paper_runs():
    scores = {name: score_recording(paper_run(name).recording()) for name in PAPER}
    for name in PAPER:
        claim = load_scenario(SCENARIOS / f'{name}.yaml').claim
        verdict, evidence = judge(claim, scores[name], scores)
        assert verdict == VERDICTS[name], (name, evidence)
        # Without the other experiments only a claim's own criteria count: fig13 is only
        # `partly` for not being larger than fig12.
        assert holds(claim, scores[name]) == (VERDICTS[name] == 'reproduced' or name == 'fig13_acc_3dof'), name
    fig13 = load_scenario(SCENARIOS / 'fig13_acc_3dof.yaml').claim
    assert judge(fig13, scores['fig13_acc_3dof'], {})[0] == 'reproduced'   # the "larger than" part needs fig12


def test_claim_thresholds_decide_the_verdict():
    score = score_recording(paper_run('fig12_acc').recording())
    worst = max(score.phases['path'].max, score.phases['hold'].max)
    assert judge(Claim(max_error=worst * 1.01), score)[0] == 'reproduced'
    assert judge(Claim(max_error=worst * 0.99), score)[0] == 'not reproduced'
    with pytest.raises(ParameterError, match=r'claim.max_error: -1 is outside the allowed range'):
        Claim(max_error=-1.0)


def test_scenario_round_trips_through_its_mapping():
    # The run info of a bag holds to_mapping(scenario): it must rebuild the very same scenario.
    for name in PAPER:
        scenario = load_scenario(SCENARIOS / f'{name}.yaml', ['impulses=[{start: 1.0, peak: 3.0}]'])
        assert scenario_from_mapping(to_mapping(scenario)) == scenario
        assert scenario_from_mapping(yaml.safe_load(RunInfo(scenario).to_yaml())['scenario']) == scenario


def test_the_base_position_loop_brings_the_base_back_after_a_push():
    # The paper's impulse experiment on a short line: without the loop the base drifts off with
    # the push and stays there; with it, the base returns, and the end-effector still holds.
    def run(control_x: bool):
        scenario = load_scenario(SCENARIOS / 'fig14_acc_impulse.yaml',
                                 [f'pid.control_x={str(control_x).lower()}', 'trajectory.t_path=1.0',
                                  'impulses.0.start=1.0', 'trajectory.t_post=7.0'])
        record = run_scenario(scenario)
        assert record.verdict.completed
        return record.topics['uam/state']['base_pose'][:, 0], score_recording(record.recording())
    drift, plain = run(False)
    held, looped = run(True)
    assert drift[-1] < -0.2 and abs(held[-1]) < 0.02 * abs(drift[-1]) + 0.005
    assert np.abs(held).max() < 0.2 * np.abs(drift).max()
    assert looped.phases['hold'].max < 1.2 * plain.phases['hold'].max
