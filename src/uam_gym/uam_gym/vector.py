"""`UamVectorEnv`: `num_envs` realizations of a scenario stepped together in the compiled batched engine
(uam_bringup.batch.kernel: `start_batch`, `advance_batch`, the very `sense` and `act` of its whole-run
`simulate`), in parallel over realizations on numba's threads. The spaces, the reward, `terminated` and
`truncated` are UamEnv's (uam_gym.env), element for element: env i with a zero residual gives UamEnv's
numbers on the same realization bit for bit (tests/unit/test_gym_env.py).

Seeding: `reset(seed=c)` starts env i at realization i of the campaign seeded c (the scenario's own seed
before any); an env whose episode ended takes the next realization not yet run (num_envs, num_envs + 1, ...).
Autoreset: NEXT_STEP (metadata): the step after an episode ended resets that env, returns its first
observation with reward 0, and ignores its action. The batched engine runs the planar model and the
paper's noise model only (uam_bringup.batch.inputs says what it refuses); no `privileged` observation.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import gymnasium
import numpy as np
from gymnasium.vector import AutoresetMode
from gymnasium.vector.utils import batch_space

from uam_bringup.batch import engine, kernel, layout
from uam_bringup.batch.inputs import Realization, prepare
from uam_gym.env import UamEnv
from uam_gym.realizations import checked_options
from uam_gym.spaces import ACTIONS, ActionMode, EnvParams


def kernel_mode(mode: ActionMode) -> int:
    """The batched kernel's code for an action mode (kernel.RATE_RESIDUAL, ...)."""
    if not mode.residual:
        return kernel.JOINT_COMMAND
    return kernel.RATE_RESIDUAL if mode.level == 'rate' else kernel.ACCELERATION_RESIDUAL


class UamVectorEnv(gymnasium.vector.VectorEnv[np.ndarray, np.ndarray, np.ndarray]):
    """num_envs UamEnv episodes in the batched engine (module docstring; docs/learning.md)."""

    metadata: dict[str, Any] = {'autoreset_mode': AutoresetMode.NEXT_STEP, 'render_modes': []}

    def __init__(self, num_envs: int, scenario: str = 'fig08_vel', overrides: Sequence[str] = (),
                 action: str = EnvParams.action, policy_rate: float = EnvParams.policy_rate,
                 threads: int | None = None, rate_bound: float = EnvParams.rate_bound,
                 acceleration_bound: float = EnvParams.acceleration_bound) -> None:
        """As UamEnv (its `privileged` and `recorded` excepted); `threads`: numba's threads (default numba's)."""
        if isinstance(num_envs, bool) or not isinstance(num_envs, int) or num_envs < 1:
            raise ValueError(f'num_envs: expected an integer >= 1, got {num_envs!r}')
        self.single = UamEnv(scenario, overrides, action, policy_rate, rate_bound=rate_bound,   # the spaces, params
                             acceleration_bound=acceleration_bound)
        self.num_envs = num_envs
        self.single_observation_space = self.single.observation_space
        self.single_action_space = self.single.action_space
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.action_space = batch_space(self.single_action_space, num_envs)
        self.observation_names = self.single.observation_names
        self._mode = kernel_mode(ACTIONS[action])
        self._scale = self.single.action_scale
        self._threads = threads
        self._campaign_seed = self.single.scenario.seed
        self._next = 0
        self._realizations = np.zeros(num_envs, dtype=np.int64)
        self._done = np.zeros(num_envs, dtype=bool)
        self._batch: engine.Stacked | None = None
        self._chunk: list[Realization] = []        # each env's realization as the engine takes it
        self._overrides: tuple[str, ...] = ()      # the episodes' overrides (reset's options)

    def reset(self, *, seed: int | None = None,
              options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        """Env i at realization i of the campaign seeded `seed`, or the next ones when none (module docstring);
        `options={'overrides': [...]}` sets scenario keys for these episodes."""
        super().reset(seed=seed)
        options = checked_options(options)
        if 'realization' in options:
            raise ValueError('options.realization: the vector env numbers its realizations itself; '
                             'allowed: overrides')
        if seed is not None:
            self._campaign_seed, self._next = seed, 0
        self._overrides = tuple(options.get('overrides', ()))
        self._chunk = []
        self._start(np.ones(self.num_envs, dtype=bool))
        return self._observations(), self._infos()

    def step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        """Every running env's action (clipped to [-1, 1], times the action scale) held over an env step; an
        env whose episode ended at the last step is reset instead (NEXT_STEP)."""
        batch = self._batch
        if batch is None:
            raise RuntimeError('step: call reset() first')
        restarted = self._done.copy()
        if restarted.any():
            self._start(restarted)
            batch = self._batch
            assert batch is not None
        command = self._scale * np.clip(np.asarray(actions, dtype=np.float64).reshape(self.action_space.shape), -1, 1)
        rewards = np.zeros(self.num_envs)
        kernel.advance_batch(batch.live, batch.constants, batch.figures, batch.ee_index, batch.reference_index,
                             batch.impulse_count, np.ascontiguousarray(command), self._mode, self.single.substeps,
                             ~restarted, rewards)
        finished = batch.live.counters[:, kernel.LIVE_FINISHED] != 0
        codes = batch.live.counters[:, kernel.LIVE_END]
        terminated = finished & (codes != layout.COMPLETED)
        truncated = finished & (codes == layout.COMPLETED)
        self._done = finished
        return self._observations(), rewards, terminated, truncated, self._infos()

    def _start(self, which: np.ndarray) -> None:
        """Envs `which` at the next realizations, their state 0 sensed (kernel.start_batch)."""
        for i in np.flatnonzero(which):
            self._realizations[i] = self._next
            scenario = self.single.realizations.scenario(self._campaign_seed, self._next, self._overrides)
            if scenario.steps != self.single.scenario.steps:   # the batch's arrays are of one length
                raise ValueError(f'options.overrides: the vector env\'s episodes are all {self.single.scenario.steps} '
                                 f'steps long; allowed: overrides that keep the duration')
            realization = prepare(scenario)
            if i < len(self._chunk):
                self._chunk[i] = realization
            else:
                self._chunk.append(realization)
            self._next += 1
        if self._threads is not None:
            kernel.set_threads(self._threads)
        # The figures are the kernel's scratch here (an episode's score is not the env's): none kept per step.
        kept = np.full(self.num_envs, self.single.scenario.steps + 1, dtype=np.int64)
        live = self._batch.live if self._batch is not None else None
        self._batch = engine.stack(self._chunk, False, kept)
        if live is not None:
            self._batch = self._batch._replace(live=live)
        batch = self._batch
        kernel.start_batch(batch.live, batch.constants, batch.figures, batch.ee_index, batch.reference_index,
                           batch.impulse_count, batch.pose0, batch.q0, batch.hover, which)
        self._done[which] = False

    def _observations(self) -> np.ndarray:
        """UamEnv's observation of each env's state (uam_gym.spaces.observation_names)."""
        batch = self._batch
        assert batch is not None
        live, constants = batch.live, batch.constants
        k = live.counters[:, kernel.LIVE_K]
        reference = constants.reference[batch.reference_index, k].reshape(self.num_envs, -1)
        return np.concatenate([live.measured, live.q, live.dq, reference, live.error,
                               (k * constants.dt)[:, None]], axis=1)

    def _infos(self) -> dict[str, Any]:
        batch = self._batch
        assert batch is not None
        return {'step': batch.live.counters[:, kernel.LIVE_K].copy(), 'realization': self._realizations.copy()}
