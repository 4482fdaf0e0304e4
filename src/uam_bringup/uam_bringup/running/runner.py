"""The in-process runner: a scenario in one process, with exactly the step order and
message content of the node graph (docs/architecture.md).

Step k:  plant  -> STATE, DISTURBANCE               (state at t_k)
         sensor -> MEASURED                         (noisy base state at t_k)
         PID    -> THRUST                           (from the true state at t_k)
         CLIK   -> JOINT_COMMAND, EE_REFERENCE, CLIK_STATUS
         plant  integrates [t_k, t_k+1) with the thrust and joint command of step k.

The record holds, per topic of uam_sim.topics (by its name), one array per field and
`step`, indexed by step: N + 1
entries (t_0 .. t_N) on every topic, since every node answers every state, the
last one included (its commands are never applied).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from uam_bringup.configuration.run_info import RunInfo
from uam_bringup.configuration.scenario import Scenario
from uam_bringup.record import Recording, Topics
from uam_clik.algorithms import make_clik
from uam_clik.controller import ClikOutput, arm_threshold
from uam_clik.kernels import Step
from uam_clik.trajectory import Reference, Trajectory
from uam_sim import topics as contract
from uam_sim.control.base import BaseCommand
from uam_sim.control.registry import make_hover
from uam_sim.models.registry import initial_condition, make_model
from uam_sim.models.start import InitialCondition
from uam_sim.params import ParameterError
from uam_sim.sensors.noise import BaseSensor, BaseState
from uam_sim.simulation import PlantSample, PlantSimulation
from uam_sim.termination import RunEnd


@dataclasses.dataclass(frozen=True)
class Verdict:
    completed: bool
    reason: str                          # 'completed', or why the run failed
    first_singular_time: float | None    # [s] first step flagged singular
    singular_steps: int
    end: RunEnd                          # how the simulation ended (uam_sim.termination)

    @property
    def end_time(self) -> float:
        """[s] the simulated time reached."""
        return self.end.time

    @property
    def status(self) -> str:
        return 'completed' if self.completed else 'failed'


@dataclasses.dataclass
class RunRecord:
    scenario: Scenario
    initial: InitialCondition
    topics: Topics
    verdict: Verdict

    def recording(self) -> Recording:
        """This run as a Recording, scored like a bag (uam_bringup.analysis.score)."""
        return Recording(Path(self.scenario.name), self.topics, RunInfo(self.scenario), None)


class _Recorder:
    """Per topic, one list per field, appended once per step; arrays at the end. Which source
    object holds which field is resolved on a topic's first message (topics.sources_of)."""

    def __init__(self) -> None:
        self.rows: dict[str, dict[str, list[Any]]] = {}
        self._plans: dict[str, tuple[tuple[int, str, list[Any]], ...]] = {}

    def add(self, topic: contract.Topic, step: int, *sources: object) -> None:
        plan = self._plans.get(topic.name)
        if plan is None:
            table = self.rows[topic.name] = {'step': [], **{name: [] for name in topic.fields}}
            sources_of = contract.sources_of(topic, *sources)
            plan = self._plans[topic.name] = tuple(
                (i, name, table[name]) for name, i in zip(topic.fields, sources_of, strict=True))
        self.rows[topic.name]['step'].append(step)
        for i, name, column in plan:
            column.append(getattr(sources[i], name))

    def arrays(self) -> Topics:
        return {topic: {name: np.array(values) for name, values in table.items()}
                for topic, table in self.rows.items()}


def _checked(reference: Callable[[float], Any], size: int) -> Callable[[float], Reference]:
    """The caller's reference as Reference tuples of float arrays of the world's `size`; a ParameterError
    naming `reference` for anything else (on its first call, before any step)."""
    def checked(t: float) -> Reference:
        try:
            out = Reference(*(np.array(part, dtype=np.float64) for part in reference(t)))
        except (TypeError, ValueError) as error:
            raise ParameterError(f'reference: at t = {t:g} s expected (position, velocity, acceleration), '
                                 f'got an error: {error}') from None
        if any(part.shape != (size,) or not np.all(np.isfinite(part)) for part in out):
            raise ParameterError(f'reference: at t = {t:g} s expected three finite arrays of {size} values '
                                 f'(the model\'s world axes), got shapes {[part.shape for part in out]}')
        return out
    return checked


@dataclasses.dataclass(slots=True)
class Sensed:
    """What the nodes compute from state k before the plant integrates (the graph's step k): the
    CLIK's kernel step solved, its command not yet committed (Lockstep.act)."""

    sample: PlantSample           # state k, its observation and the disturbances of step k
    measured: BaseState           # the sensor's noisy base state at t_k
    thrust: BaseCommand           # the base controller's command from the true state at t_k
    desired: Reference            # the end-effector reference at t_k [m, m/s, m/s^2]
    solved: Step                  # the CLIK's step (uam_clik.kernels.Step)


class Lockstep:
    """The nodes of a run of `scenario` in one process, stepped in the graph's order: `sense` state k
    (plant, sensor, PID, reference, CLIK), then `act` (the CLIK's command committed, the plant
    integrated with it unless state k ended the run). `run_scenario` and the Gymnasium environment
    (uam_gym) drive these same calls; `recorded` keeps every topic (run_scenario's record)."""

    def __init__(self, scenario: Scenario, initial: InitialCondition | None = None,
                 reference: Callable[[float], Any] | None = None, recorded: bool = True) -> None:
        """`initial` is the scenario's solved initial condition, when the caller has it already;
        `reference`, a caller's own desired end-effector motion (run_scenario's)."""
        self.scenario = scenario
        dt, seeds = scenario.dt, scenario.seeds
        self.initial = initial_condition(scenario.plant, scenario.initial) if initial is None else initial
        self.simulation = PlantSimulation(scenario.plant, scenario.wind, seeds.wind, scenario.impulses,
                                          (self.initial.base_pose, self.initial.q), self.initial.actuation, dt,
                                          scenario.steps)
        self.sensor = BaseSensor(scenario.noise, seeds.noise, self.simulation.plant, dt)
        task = self.simulation.plant.dimensions.task
        self.trajectory: Callable[[float], Reference] = (
            Trajectory(scenario.trajectory, scenario.initial.ee_start, task)
            if reference is None else _checked(reference, len(task)))
        self.pid = make_hover(self.simulation.plant, scenario.pid, self.initial)
        self.clik = make_clik(scenario.clik, scenario.plant, scenario.model_error, seeds.model_error, self.initial.q,
                              dt)
        self.recorder = _Recorder() if recorded else None
        self.first_singular: float | None = None   # [s]
        self.singular_steps = 0
        self.finished = False    # the state that ends the run has been answered: nothing more to step

    def sense(self) -> Sensed:
        """Step k up to the CLIK's solve: the plant's state k, the sensor's, the PID's and the reference."""
        dt, recorder = self.scenario.dt, self.recorder
        sample = self.simulation.sample()
        k, state = sample.step, sample.state
        measured = self.sensor.measure(state.base_pose, state.base_twist)
        thrust = self.pid.update(state.base_pose, state.base_twist, dt)
        desired = self.trajectory(k * dt)
        if recorder is not None:
            recorder.add(contract.STATE, k, state, sample.inputs, sample.observation, sample)
            recorder.add(contract.DISTURBANCE, k, sample.disturbance)
            recorder.add(contract.MEASURED, k, measured)
            recorder.add(contract.THRUST, k, thrust)
            recorder.add(contract.EE_REFERENCE, k, desired)
        return Sensed(sample, measured, thrust, desired, self.clik.solve(measured, thrust.actuation, desired))

    def act(self, sensed: Sensed, residual: np.ndarray | None = None, level: str | None = None) -> ClikOutput:
        """The rest of step k: the CLIK's command committed (plus `residual` at `level`,
        ClikController.commit), then the plant integrated to k+1 with it, unless state k ends the run
        (then `finished`)."""
        k = sensed.sample.step
        out = self.clik.commit(sensed.solved, residual, level)
        if self.recorder is not None:
            self.recorder.add(contract.JOINT_COMMAND, k, out)
            self.recorder.add(contract.CLIK_STATUS, k, out)
        if out.singular:
            self.singular_steps += 1
            if self.first_singular is None:
                self.first_singular = k * self.scenario.dt
        if self.simulation.end is not None:
            self.finished = True
        else:
            self.simulation.advance(sensed.thrust.actuation, out.ddq)
        return out

    def record(self) -> RunRecord:
        """The finished run's record (every topic) and verdict."""
        end = self.simulation.end
        if self.recorder is None or not self.finished or end is None:
            raise RuntimeError('record: only a recorded Lockstep that has answered its last state has a record')
        self.recorder.add(contract.RUN_END, end.step, end)
        return RunRecord(self.scenario, self.initial, self.recorder.arrays(),
                         verdict_of(self.scenario, self.first_singular, self.singular_steps, end))


def run_scenario(scenario: Scenario, initial: InitialCondition | None = None,
                 on_step: Callable[[int], None] | None = None,
                 reference: Callable[[float], Any] | None = None) -> RunRecord:
    """Run `scenario` until it ends (uam_sim.termination: its last step, or the state where it
    failed) and record every topic; every node answers the state that ends it, as in the graph.

    `initial` is the scenario's solved initial condition, when the caller has it already;
    `on_step` is told each step reached (a progress display); `reference`, a caller's own desired
    end-effector motion in place of the scenario's trajectory: t [s] -> (position, velocity,
    acceleration), each in the model's world axes [m, m/s, m/s^2], recorded as the run's reference.
    """
    run = Lockstep(scenario, initial, reference)
    while True:
        run.act(run.sense())
        if run.finished:
            return run.record()
        if on_step is not None:
            on_step(run.simulation.step)


def verdict_of(scenario: Scenario, first_singular: float | None, singular_steps: int, end: RunEnd) -> Verdict:
    """The verdict on a run of `scenario` that ended with `end`, its arm first singular at `first_singular`
    [s] (None: never) for `singular_steps` steps in all (the per-node runner's and the batched engine's)."""
    reasons = []
    if first_singular is not None:
        threshold = arm_threshold(scenario.clik, make_model(scenario.plant))
        reasons.append(f'arm singular from t = {first_singular:.3f} s ({singular_steps} steps with the arm\'s '
                       f'manipulability below {threshold:.3g} m^2; damped least squares used)')
    if end.status.failed:
        reasons.append(f'{end.reason} at t = {end.time:.3f} s')
    return Verdict(not reasons, '; '.join(reasons) or 'completed', first_singular, singular_steps, end)
