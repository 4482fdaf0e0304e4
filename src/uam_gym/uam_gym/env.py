"""`UamEnv`: a scenario's run as a Gymnasium environment, over the in-process runner's own lock-step
(uam_bringup.running.runner.Lockstep: the same plant, sensor, PID and CLIK objects, in the same order).

An env step holds the action over `substeps` physics steps (EnvParams.policy_rate). Each physics step
is the graph's: the CLIK's command of state k committed with the action (uam_gym.spaces), the plant
integrated to k+1, then state k+1 sensed (plant, sensor, PID, reference, the CLIK's solve).

Reward: minus the scored end-effector error (uam_bringup.analysis.metrics.error_norm: the true
||x_e,des - x_e||) of each state the step reaches, times dt: -sum_k e_k dt [m s]. An episode's rewards
sum to -dt (N + 1) mean(e) + dt e_0, with mean(e) the score's `error.mean` over the run's N + 1 states.
`terminated`: the run failed (uam_sim.termination: diverged, singular command); `truncated`: its last
step reached (the scenario's duration, its only time limit).

Seeding: `reset(seed=c)` starts the campaign seeded c at realization 0, each later `reset()` takes the
next; `options={'realization': i}` picks one. Realization i runs the scenario with the seed
uam_bringup.campaign.spec.realization_seed(c, i), as `uam campaign` does: the same wind, noise and model
error. Before any seed, c is the scenario's own seed. `options={'overrides': ['wind.mean=3', ...]}`
sets scenario keys for that episode (as `uam run --set`): domain randomization.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import gymnasium
import numpy as np

from uam_bringup.analysis.metrics import error_norm
from uam_bringup.record import Recording
from uam_bringup.running.runner import Lockstep, Sensed
from uam_gym.realizations import Realizations, checked_options, checked_realization
from uam_gym.spaces import ACTIONS, EnvParams, observation_names
from uam_sim.models.registry import make_model
from uam_sim.termination import RunEnd


class UamEnv(gymnasium.Env[np.ndarray, np.ndarray]):
    """A scenario file's run, stepped by a policy (module docstring; docs/learning.md)."""

    metadata: dict[str, Any] = {'render_modes': []}

    def __init__(self, scenario: str = 'fig08_vel', overrides: Sequence[str] = (), action: str = EnvParams.action,
                 policy_rate: float = EnvParams.policy_rate, privileged: bool = False, recorded: bool = False,
                 rate_bound: float = EnvParams.rate_bound,
                 acceleration_bound: float = EnvParams.acceleration_bound) -> None:
        """`scenario`: a name of config/scenarios or a file's path, with `overrides` (`uam run --set`
        syntax) for every episode; `action`, `policy_rate`, `privileged` and the bounds (`rate_bound`,
        `acceleration_bound`) are EnvParams; `recorded` keeps every topic of an episode (`recording`)."""
        self.params = EnvParams(action, policy_rate, privileged, rate_bound, acceleration_bound)
        self._mode = ACTIONS[action]
        self.realizations = Realizations.of(scenario, overrides)
        self._recorded = recorded
        self.scenario = self.realizations.base
        self.substeps = self.params.substeps(self.scenario.dt)
        dimensions = make_model(self.scenario.plant).dimensions
        self.observation_names = observation_names(dimensions, privileged)
        # Unbounded in principle (a state beyond uam_sim.termination's limits ends the run, observed once):
        # the Box spans the finite floats, so that every finite observation is in it.
        largest = np.finfo(np.float64).max
        self.observation_space = gymnasium.spaces.Box(-largest, largest, (len(self.observation_names),), np.float64)
        # Normalized (the checker's advice): an action a in [-1, 1] per joint commands a * action_scale.
        self.action_scale = self.params.action_bound(self.scenario.plant.joint_limits, dimensions.joints)
        self.action_space = gymnasium.spaces.Box(-1.0, 1.0, (dimensions.joints,), np.float64)
        self._campaign_seed = self.scenario.seed
        self._realization = -1     # the last realization started (-1: none since the campaign seed was set)
        self._run: Lockstep | None = None
        self._sensed: Sensed | None = None

    def reset(self, *, seed: int | None = None,
              options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        """The start of realization i of the campaign seeded `seed` (module docstring)."""
        super().reset(seed=seed)
        options = checked_options(options)
        if seed is not None:
            self._campaign_seed, self._realization = seed, -1
        self._realization = checked_realization(options.get('realization', self._realization + 1))
        self.scenario = self.realizations.scenario(self._campaign_seed, self._realization, options.get('overrides', ()))
        self._run = Lockstep(self.scenario, recorded=self._recorded)
        self._sensed = self._run.sense()
        return self._observation(self._sensed), self._info(self._sensed)

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """Hold `action` (clipped to the action space, times `action_scale`) over `substeps` physics steps."""
        run, sensed = self._run, self._sensed
        if run is None or sensed is None or run.finished:
            raise RuntimeError('step: the episode has ended (or never started); call reset()')
        command = self.action_scale * np.clip(np.asarray(action, dtype=np.float64), -1.0, 1.0)
        dt, level = self.scenario.dt, self._mode.level
        reward = 0.0
        for _ in range(self.substeps):
            residual = command if self._mode.residual else command - sensed.solved.ddq
            run.act(sensed, residual, level)
            sensed = run.sense()
            reward -= dt * float(error_norm(sensed.desired.position - sensed.sample.observation.ee_position))
            if run.simulation.end is not None:
                run.act(sensed)    # every node answers the state that ends the run, as in the graph
                break
        self._sensed = sensed
        end = run.simulation.end
        failed = end is not None and end.status.failed
        return self._observation(sensed), reward, failed, end is not None and not failed, self._info(sensed, end)

    def recording(self) -> Recording:
        """The ended episode as a recorded run (a `recorded` env's): `uam score` reads it, write it as a bag
        with uam_bringup.export.bag.write_bag."""
        if self._run is None:
            raise RuntimeError('recording: no episode yet; call reset()')
        return self._run.record().recording()

    def _observation(self, sensed: Sensed) -> np.ndarray:
        """The elements of `observation_names`."""
        parts: list[np.ndarray] = [
            sensed.measured.base_pose, sensed.measured.base_twist, sensed.sample.state.q, sensed.sample.state.dq,
            *sensed.desired, sensed.solved.error, np.array([sensed.sample.time])]
        if self.params.privileged:
            sample = sensed.sample
            parts += [sample.state.base_pose, sample.state.base_twist,
                      sensed.desired.position - sample.observation.ee_position,
                      sample.disturbance.wind_force, sample.disturbance.ee_force]
        return np.concatenate(parts).astype(np.float64)

    def _info(self, sensed: Sensed, end: RunEnd | None = None) -> dict[str, Any]:
        return {'step': sensed.sample.step, 'time': sensed.sample.time, 'seed': self.scenario.seed,
                'realization': self._realization, 'status': end.status.value if end else 'running',
                'reason': end.reason if end else ''}

