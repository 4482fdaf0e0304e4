"""Benchmark of the Gymnasium vector environment (uam_gym.vector, issue 29): env steps/s of UamVectorEnv on
the batched engine, at 10 physics steps of 1 ms per env step (100 Hz), per numba thread count, and of the
single UamEnv (the in-process lock-step) and the engine's whole runs of the same steps (run_batch) beside it.

Run: tools/in-env python bench/gym_vector.py [--envs 64] [--threads 1 2] [--steps 200]

fig08_vel (all disturbances), zero residual actions, `--steps` env steps per env after a warm-up step
(the kernels compiled and cached before timing); resets excluded (a reset prepares a realization's
signals in Python, O(its steps)), then timed alone. Prints env steps/s = envs x steps / wall and the
µs per realization-physics-step. Nothing is asserted; the machine's speed varies, so compare only the
figures of one invocation.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from uam_bringup.batch.engine import run_batch
from uam_gym.env import UamEnv
from uam_gym.vector import UamVectorEnv

SCENARIO = 'fig08_vel'
LONG = ('trajectory.t_path=7.0', 'trajectory.t_post=20.0')   # no episode ends inside the timed steps


def line(what: str, env_steps: int, physics_steps: int, wall: float) -> None:
    print(f'{what:44s} {wall:8.2f} s {env_steps / wall:12,.0f} env steps/s {1e6 * wall / physics_steps:8.2f} µs/step')


def vector(envs: int, threads: int, steps: int) -> None:
    env = UamVectorEnv(envs, SCENARIO, LONG, threads=threads)
    start = time.perf_counter()
    env.reset(seed=1)
    reset = time.perf_counter() - start
    actions = np.zeros(env.action_space.shape)
    env.step(actions)
    start = time.perf_counter()
    for _ in range(steps):
        env.step(actions)
    wall = time.perf_counter() - start
    line(f'vector, {envs} envs, {threads} thread(s)', envs * steps, envs * steps * env.single.substeps, wall)
    print(f'{"  its reset (prepare + start)":44s} {reset:8.2f} s')


def whole_runs(envs: int, threads: int, steps: int) -> None:
    """The same realizations' first `steps` env steps as whole runs in the engine (kernel.simulate): the
    arithmetic per step without the env's stepping, the profile's reference."""
    env = UamVectorEnv(envs, SCENARIO, LONG)
    duration = ((steps + 1) * env.single.substeps + 1) * env.single.scenario.dt
    scenarios = [env.single.realizations.scenario(1, i, (f'trajectory.t_path={duration}', 'trajectory.t_post=0.0'))
                 for i in range(envs)]
    run_batch(scenarios[:1], threads=threads)
    start = time.perf_counter()
    run_batch(scenarios, threads=threads)
    physics = envs * scenarios[0].steps
    line(f'whole runs (run_batch), {threads} thread(s)', physics // env.single.substeps, physics,
         time.perf_counter() - start)


def single(steps: int) -> None:
    env = UamEnv(SCENARIO, LONG)
    env.reset(seed=1)
    actions = np.zeros(env.action_space.shape)
    env.step(actions)
    start = time.perf_counter()
    for _ in range(steps):
        env.step(actions)
    line('single UamEnv (in-process lock-step)', steps, steps * env.substeps, time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--envs', type=int, default=64)
    parser.add_argument('--threads', type=int, nargs='+', default=[1, 2])
    parser.add_argument('--steps', type=int, default=200)
    args = parser.parse_args()
    for threads in args.threads:
        vector(args.envs, threads, args.steps)
        whole_runs(args.envs, threads, args.steps)
    single(args.steps)


if __name__ == '__main__':
    main()
