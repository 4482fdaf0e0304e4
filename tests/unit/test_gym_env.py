"""The Gymnasium environment (uam_gym.env.UamEnv) against the in-process runner and scoring: a zero
residual is the scenario's own CLIK run bit for bit, the checker passes without a warning, a failed
run terminates and only the time limit truncates, and a recorded episode scores to the error figures
its rewards imply. Short runs (0.4 s) by overriding the trajectory's duration."""

from __future__ import annotations

import warnings
from pathlib import Path

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from gymnasium.vector import AutoresetMode

import uam_gym
from uam_bringup.analysis.bag_reader import read_recording
from uam_bringup.analysis.metrics import ee_error
from uam_bringup.analysis.score import score_recording
from uam_bringup.campaign.spec import realization_seed
from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.export.bag import write_bag
from uam_bringup.running.runner import run_scenario
from uam_gym.env import UamEnv
from uam_gym.vector import UamVectorEnv
from uam_sim import topics as contract

SCENARIOS = Path(__file__).resolve().parents[2] / 'config' / 'scenarios'
SHORT = ('trajectory.t_path=0.3', 'trajectory.t_post=0.1')
STATE_FIELDS = ('base_pose', 'base_twist', 'q', 'dq', 'ee_position')


def zero_episode(env: UamEnv, seed: int, realization: int) -> list[np.ndarray]:
    """The observations of an episode of zero actions, reset to `realization` of campaign `seed`."""
    observation, _ = env.reset(seed=seed, options={'realization': realization})
    observations = [observation]
    done = False
    while not done:
        observation, _, terminated, truncated, _ = env.step(np.zeros(env.action_space.shape))
        observations.append(observation)
        done = terminated or truncated
    return observations


@pytest.mark.parametrize(('scenario', 'action'), [('fig08_vel', 'residual_rate'),
                                                  ('fig12_acc', 'residual_acceleration'),
                                                  ('spatial_fig12_acc', 'residual_acceleration')])
def test_zero_residual_is_the_runners_run_bit_for_bit(scenario: str, action: str) -> None:
    # The spatial model too (its quaternion pose, the end-effector in x, y, z, the gust in three axes).
    env = UamEnv(scenario, SHORT, action=action, privileged=True, recorded=True)
    observations = zero_episode(env, seed=11, realization=3)
    expected = run_scenario(load_scenario(SCENARIOS / f'{scenario}.yaml', SHORT, seed=realization_seed(11, 3)))
    assert env.scenario.noise.enabled and env.scenario.wind.enabled and env.scenario.seed == realization_seed(11, 3)
    got = env.recording().topics
    for topic in (contract.STATE, contract.MEASURED, contract.JOINT_COMMAND):
        for name in topic.fields:
            assert np.array_equal(got[topic.name][name], expected.topics[topic.name][name]), (topic.name, name)
    # The observations themselves, step by step, against the runner's record.
    names = env.observation_names
    state, measured = expected.topics[contract.STATE.name], expected.topics[contract.MEASURED.name]
    steps = np.arange(len(observations)) * env.substeps
    assert steps[-1] == env.scenario.steps
    table = np.array(observations)
    for prefix, source, fields in (('true', state, ('base_pose', 'base_twist')),
                                   ('measured', measured, ('base_pose', 'base_twist')),
                                   ('joint', state, ('q', 'dq'))):
        for name in fields:
            columns = [i for i, label in enumerate(names) if label.startswith(f'{prefix}.{name}.')]
            assert np.array_equal(table[:, columns], source[name][steps]), (prefix, name)


def test_checker_passes_without_warnings() -> None:
    for scenario, action in [*(('fig08_vel', action) for action in uam_gym.ACTIONS),
                             ('spatial_fig12_acc', 'residual_acceleration')]:
        env = gymnasium.make('uam/Scenario-v0', scenario=scenario, overrides=SHORT, action=action)
        with warnings.catch_warnings():
            warnings.simplefilter('error')
            check_env(env.unwrapped, skip_render_check=True)


def test_a_diverging_run_terminates_and_only_the_time_limit_truncates() -> None:
    env = UamEnv('fig12_acc', (*SHORT, 'clik.kp=1e6', 'clik.kd=1e5'), action='residual_acceleration')
    env.reset(seed=1)
    terminated = truncated = False
    steps = 0
    while not (terminated or truncated):
        _, reward, terminated, truncated, info = env.step(np.zeros(2))
        steps += 1
    assert terminated and not truncated and info['status'] == 'diverged'
    assert steps < env.scenario.steps // env.substeps
    with pytest.raises(RuntimeError, match='reset'):
        env.step(np.zeros(2))

    env = UamEnv('fig08_vel', SHORT)
    env.reset(seed=2)
    ends = [env.step(env.action_space.sample())[2:4] for _ in range(env.scenario.steps // env.substeps)]
    assert ends[-1] == (False, True)
    assert not any(terminated or truncated for terminated, truncated in ends[:-1])


def test_a_recorded_episode_scores_to_the_figures_its_rewards_imply(tmp_path: Path) -> None:
    env = UamEnv('fig10_vel_impulse', (*SHORT, 'impulses.0.start=0.2'), privileged=True, recorded=True)
    env.action_space.seed(5)
    observation, _ = env.reset(seed=4)
    error = [i for i, name in enumerate(env.observation_names) if name.startswith('true.ee_error.')]
    e0 = float(np.linalg.norm(observation[error]))
    rewards, done = [], False
    while not done:
        _, reward, terminated, truncated, _ = env.step(0.1 * env.action_space.sample())
        rewards.append(reward)
        done = terminated or truncated
    recording = env.recording()
    bag = write_bag(tmp_path / 'episode', recording.topics, recording.run_info)
    score = score_recording(read_recording(bag))
    whole, dt, states = score.phases['whole'], env.scenario.dt, env.scenario.steps + 1
    assert score.status == 'completed'
    assert -sum(rewards) / dt + e0 == pytest.approx(whole.mean * states, rel=1e-12)
    # Each env step's reward: the bag's errors of the `substeps` states it reached, summed, times -dt.
    _, e = ee_error(read_recording(bag).topics)
    assert np.allclose(rewards, -dt * e[1:].reshape(-1, env.substeps).sum(axis=1), rtol=1e-12, atol=0)


@pytest.mark.parametrize(('kwargs', 'message'), [({'action': 'torque'}, 'action: .* not one of'),
                                                 ({'policy_rate': 300.0}, 'policy_rate: 300 Hz'),
                                                 ({'policy_rate': 0.0}, 'policy_rate: expected'),
                                                 ({'rate_bound': float('inf')}, 'rate_bound: expected')])
def test_bad_parameters_name_themselves(kwargs: dict, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        UamEnv('fig08_vel', SHORT, **kwargs)


def test_bad_reset_options_name_themselves() -> None:
    env = UamEnv('fig08_vel', SHORT)
    with pytest.raises(ValueError, match='options: unknown seed'):
        env.reset(options={'seed': 3})
    with pytest.raises(ValueError, match='options.realization'):
        env.reset(options={'realization': -1})


def test_realizations_follow_the_campaign_and_overrides_randomize() -> None:
    env = UamEnv('fig08_vel', SHORT)
    env.reset(seed=7)
    first = env.scenario.seed
    env.reset()
    assert (first, env.scenario.seed) == (realization_seed(7, 0), realization_seed(7, 1))
    env.reset(options={'realization': 0, 'overrides': ['wind.w20_knots=30.0']})
    assert env.scenario.seed == first and env.scenario.wind.w20_knots == 30.0


@pytest.mark.parametrize(('scenario', 'action'), [('fig08_vel', 'residual_rate'), ('fig12_acc', 'joint')])
def test_the_vector_envs_env_i_is_the_single_env_bit_for_bit(scenario: str, action: str) -> None:
    vector = gymnasium.make_vec('uam/Scenario-v0', 3, scenario=scenario, overrides=SHORT, action=action)
    assert vector.metadata['autoreset_mode'] is AutoresetMode.NEXT_STEP
    observations, info = vector.reset(seed=5)
    actions = np.zeros(vector.action_space.shape) if action != 'joint' else np.full(vector.action_space.shape, 0.01)
    rows, rewards, ends = [observations], [], []
    while not ends or not ends[-1].all():
        observations, reward, terminated, truncated, _ = vector.step(actions)
        rows.append(observations)
        rewards.append(reward)
        ends.append(terminated | truncated)
    for i in range(3):
        single = UamEnv(scenario, SHORT, action=action)
        observation, _ = single.reset(seed=5, options={'realization': i})
        assert np.array_equal(observation, rows[0][i])
        for row, reward in zip(rows[1:], rewards, strict=True):
            observation, single_reward, *_ = single.step(actions[i])
            assert np.array_equal(observation, row[i]) and single_reward == reward[i]
    # NEXT_STEP: the step after the end restarts every env at the next realizations, reward 0.
    observations, reward, terminated, truncated, info = vector.step(actions)
    assert np.array_equal(info['realization'], [3, 4, 5]) and not reward.any() and not (terminated | truncated).any()
    assert np.array_equal(observations[2], single.reset(seed=5, options={'realization': 5})[0])


def test_the_vector_env_refuses_what_it_cannot_batch() -> None:
    vector = UamVectorEnv(2, 'fig08_vel', SHORT)
    with pytest.raises(ValueError, match='options.overrides: .* all 400 steps'):
        vector.reset(options={'overrides': ['trajectory.t_post=0.5']})
    with pytest.raises(ValueError, match='options.realization'):
        vector.reset(options={'realization': 1})
    with pytest.raises(ValueError, match='num_envs'):
        UamVectorEnv(0, 'fig08_vel', SHORT)
