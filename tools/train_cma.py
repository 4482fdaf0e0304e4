"""A baseline learner on the Gymnasium vector environment (docs/learning.md): CMA-ES (the `cma` package) on
a linear residual joint-rate policy over the velocity-level CLIK's own error estimate, on the task where
the paper's controller leaves room: its standing error after a push (fig10_vel_impulse; the scenario's
note: Eq 14 keeps the impulse in the momentum error, and the P term holds J_b H_b^-1 dh / K_P).

The task: fig10_vel_impulse shortened to 3 s (the line in 0.5 s, the 12 N push at 0.5 s, 2.5 s of hold),
with the wind, the sensor noise and a sampled model error on (each realization its own). The policy:
a = clip(W e_hat / E_SCALE, -1, 1), e_hat the CLIK's estimate of x_e,des - x_e (the observation's
clik.error) and W 2 x 2, so W = 0 is the CLIK alone; the env scales a to +-1 rad/s. Fitness: the episode's
integrated error int e dt [m s] (minus the return), averaged over TRAIN realizations drawn anew each
generation (campaign seed = generation). Evaluation: HELD_OUT realizations of a campaign seed no training
generation uses, the CLIK alone, the CLIK with the scenario note's momentum correction and each seed's
final mean W, by int e dt and by the mean error over the last second (the standing error). Over 5 CMA
seeds; prints a table and writes the learning curve.

Run: nice tools/in-env python tools/train_cma.py [--generations 15] [--seeds 1 2 3 4 5]   (one core)
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import NamedTuple

import cma
import matplotlib
import numpy as np

from uam_gym.vector import UamVectorEnv

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402 (after the backend)

SCENARIO = 'fig10_vel_impulse'
TASK = ('trajectory.t_path=0.5', 'trajectory.t_post=2.5', 'impulses.0.start=0.5', 'wind.enabled=true',
        'noise.enabled=true', 'model_error.mode=sampled')
E_SCALE = 0.01        # [m] the error that commands a full action with a unit gain
TRAIN = 8             # realizations per fitness evaluation
HELD_OUT = 32         # realizations of the evaluation
HELD_OUT_SEED = 10_000
SIGMA0 = 0.5
POPULATION = 8
STANDING = 1.0        # [s] the last stretch of an episode whose mean error is its standing error
MOMENTUM_FIX = 'clik.momentum_gain=5'   # fig10_vel_impulse's note: the correction that settles the push
FIGURE = Path(__file__).resolve().parents[1] / 'docs' / 'figures' / 'learning_cma.png'


class Episodes(NamedTuple):
    integral: np.ndarray    # (envs,) int e dt over the episode [m s]
    standing: np.ndarray    # (envs,) mean e over its last second [m]


def episodes(env: UamVectorEnv, gains: np.ndarray, campaign_seed: int) -> Episodes:
    """One episode of every env of `env` under the policy W = gains.reshape(2, 2), realizations 0.. of
    the campaign seeded `campaign_seed`."""
    w = gains.reshape(2, 2)
    error = [i for i, name in enumerate(env.observation_names) if name.startswith('clik.error.')]
    observations, _ = env.reset(seed=campaign_seed)
    rewards = []
    done = np.zeros(env.num_envs, dtype=bool)
    while not done.all():
        actions = np.clip(observations[:, error] @ w.T / E_SCALE, -1.0, 1.0)
        observations, reward, terminated, truncated, _ = env.step(actions)
        rewards.append(np.where(done, 0.0, reward))
        done |= terminated | truncated
    table = -np.array(rewards)                       # (env steps, envs) int e dt of each env step [m s]
    last = int(round(STANDING * env.single.params.policy_rate))
    return Episodes(table.sum(axis=0), table[-last:].sum(axis=0) / STANDING)


def train(seed: int, generations: int, env: UamVectorEnv) -> tuple[np.ndarray, list[float], float]:
    """(the final mean W, the best fitness per generation [m s], the wall time [s]) of one CMA run."""
    start = time.perf_counter()
    strategy = cma.CMAEvolutionStrategy(np.zeros(4), SIGMA0, {'seed': seed, 'popsize': POPULATION,
                                                               'verbose': -9})
    curve = []
    for generation in range(generations):
        candidates = strategy.ask()
        fitness = [float(episodes(env, np.asarray(x), generation).integral.mean()) for x in candidates]
        strategy.tell(candidates, fitness)
        curve.append(min(fitness))
    return np.asarray(strategy.result.xfavorite), curve, time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--generations', type=int, default=15)
    parser.add_argument('--seeds', type=int, nargs='+', default=[1, 2, 3, 4, 5])
    args = parser.parse_args()
    train_env = UamVectorEnv(TRAIN, SCENARIO, TASK, threads=1)
    test_env = UamVectorEnv(HELD_OUT, SCENARIO, TASK, threads=1)
    baseline_train = [float(episodes(train_env, np.zeros(4), g).integral.mean()) for g in range(args.generations)]
    alone = episodes(test_env, np.zeros(4), HELD_OUT_SEED)
    print(f'held-out ({HELD_OUT} realizations): CLIK alone  int e dt {1e3 * alone.integral.mean():.3f} mm s, '
          f'standing error {1e3 * alone.standing.mean():.3f} mm')
    fixed = episodes(UamVectorEnv(HELD_OUT, SCENARIO, (*TASK, MOMENTUM_FIX), threads=1), np.zeros(4), HELD_OUT_SEED)
    print(f'held-out: CLIK with {MOMENTUM_FIX} (the scenario note\'s fix), alone  int e dt '
          f'{1e3 * fixed.integral.mean():.3f} mm s, standing error {1e3 * fixed.standing.mean():.3f} mm')
    curves = {}
    for seed in args.seeds:
        gains, curve, wall = train(seed, args.generations, train_env)
        held = episodes(test_env, gains, HELD_OUT_SEED)
        ratio = held.integral / alone.integral
        print(f'seed {seed}: {wall:6.1f} s, W = {np.round(gains, 3).tolist()}, held-out int e dt '
              f'{1e3 * held.integral.mean():.3f} mm s ({ratio.mean():.3f} of the CLIK alone, better on '
              f'{int((ratio < 1).sum())}/{HELD_OUT}), standing error {1e3 * held.standing.mean():.3f} mm')
        curves[seed] = curve
    figure, axes = plt.subplots(figsize=(7, 4))
    for seed, curve in curves.items():
        axes.plot(range(1, len(curve) + 1), 1e3 * np.array(curve), label=f'CMA seed {seed}')
    axes.plot(range(1, args.generations + 1), 1e3 * np.array(baseline_train), 'k--', label='CLIK alone')
    axes.set_xlabel('generation')
    axes.set_ylabel('best fitness: mean int e dt [mm s]')
    axes.set_title(f'CMA-ES: a linear residual rate on {SCENARIO} (3 s), {TRAIN} realizations a generation',
                   fontsize=10)
    axes.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(FIGURE, dpi=100)
    print(f'figure: {FIGURE}')


if __name__ == '__main__':
    main()
