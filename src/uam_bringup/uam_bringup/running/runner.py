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
from uam_clik.controller import arm_threshold
from uam_clik.trajectory import Reference, Trajectory
from uam_sim import topics as contract
from uam_sim.control.registry import make_hover
from uam_sim.models.registry import initial_condition, make_model
from uam_sim.models.start import InitialCondition
from uam_sim.params import ParameterError
from uam_sim.sensors.noise import BaseSensor
from uam_sim.simulation import PlantSimulation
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
    dt, seeds = scenario.dt, scenario.seeds
    if initial is None:
        initial = initial_condition(scenario.plant, scenario.initial)
    simulation = PlantSimulation(scenario.plant, scenario.wind, seeds.wind, scenario.impulses,
                                 (initial.base_pose, initial.q), initial.actuation, dt, scenario.steps)
    sensor = BaseSensor(scenario.noise, seeds.noise, simulation.plant, dt)
    trajectory: Callable[[float], Reference] = (
        Trajectory(scenario.trajectory, scenario.initial.ee_start, simulation.plant.dimensions.task)
        if reference is None else _checked(reference, len(simulation.plant.dimensions.task)))
    pid = make_hover(simulation.plant, scenario.pid, initial)
    clik = make_clik(scenario.clik, scenario.plant, scenario.model_error, seeds.model_error, initial.q, dt)

    recorder = _Recorder()
    first_singular, singular_steps = None, 0
    while True:
        sample = simulation.sample()
        k = sample.step
        recorder.add(contract.STATE, k, sample.state, sample.inputs, sample.observation, sample)
        recorder.add(contract.DISTURBANCE, k, sample.disturbance)
        state = sample.state
        measured = sensor.measure(state.base_pose, state.base_twist)
        recorder.add(contract.MEASURED, k, measured)
        thrust = pid.update(state.base_pose, state.base_twist, dt)
        recorder.add(contract.THRUST, k, thrust)
        desired = trajectory(k * dt)
        recorder.add(contract.EE_REFERENCE, k, desired)
        out = clik.step(measured, thrust.actuation, desired)
        recorder.add(contract.JOINT_COMMAND, k, out)
        recorder.add(contract.CLIK_STATUS, k, out)
        if out.singular:
            singular_steps += 1
            if first_singular is None:
                first_singular = k * dt
        if simulation.end is not None:
            break
        simulation.advance(thrust.actuation, out.ddq)
        if on_step is not None:
            on_step(simulation.step)
    end = simulation.end
    recorder.add(contract.RUN_END, end.step, end)
    return RunRecord(scenario, initial, recorder.arrays(), verdict_of(scenario, first_singular, singular_steps, end))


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
