"""The in-process runner: a scenario in one process, with exactly the step order and
message content of the node graph (docs/architecture.md).

Step k:  plant  -> /uam/state, /uam/disturbance  (state at t_k)
         sensor -> /uam/measured                 (noisy base state at t_k)
         PID    -> /uam/thrust                   (from the true state at t_k)
         CLIK   -> /uam/joint_command, /uam/ee_reference, /uam/clik_status
         plant  integrates [t_k, t_k+1) with the thrust and joint command of step k.

The record holds, per topic, one array per message field, indexed by step: N + 1
entries (t_0 .. t_N) on every topic, since every node answers every state, the
last one included (its commands are never applied).
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np

from uam_clik.algorithms import make_clik
from uam_clik.experiment.scenario import Scenario
from uam_clik.scoring.bag_reader import Recording
from uam_clik.trajectory import Trajectory
from uam_sim.control.pid_hover import PidHover
from uam_sim.model.initial_condition import InitialCondition, solve_initial_condition
from uam_sim.model.model_error import controller_model
from uam_sim.model.plant import PlantState
from uam_sim.sensors.noise import BaseSensor
from uam_sim.simulation import PlantSample, PlantSimulation

DIVERGENCE_LIMIT = 100.0   # [m]: a base this far away has left any meaningful experiment


@dataclasses.dataclass(frozen=True)
class Verdict:
    completed: bool
    reason: str                          # 'completed', or why the run failed
    end_time: float                      # [s] simulated time reached
    first_singular_time: float | None    # [s] first step flagged singular
    singular_steps: int

    @property
    def status(self) -> str:
        return 'completed' if self.completed else 'failed'


@dataclasses.dataclass
class RunRecord:
    scenario: Scenario
    initial: InitialCondition
    topics: dict[str, dict[str, np.ndarray]]
    verdict: Verdict

    def time(self, topic: str) -> np.ndarray:
        return self.topics[topic]['step'] * self.scenario.dt

    def run_info(self) -> dict:
        """The run info a graph recording stores, with the node parameters scoring reads."""
        s = self.scenario
        return {'scenario': {'name': s.name}, 'seed': s.seed,
                'node_parameters': {'plant': {'dt': s.dt, 'steps': s.steps,
                                              'impulses.start': [i.start for i in s.impulses]},
                                    'clik': {'trajectory.t_path': s.trajectory.t_path,
                                             'clik.algorithm': s.clik.algorithm}}}

    def recording(self) -> Recording:
        """This run as a Recording, scored like a bag (uam_clik.scoring.score)."""
        return Recording(Path(self.scenario.name), self.topics, self.run_info(), self.scenario.dt, None)


class _Recorder:
    def __init__(self) -> None:
        self.rows: dict[str, dict[str, list]] = {}

    def add(self, topic: str, **fields) -> None:
        table = self.rows.setdefault(topic, {})
        for name, value in fields.items():
            table.setdefault(name, []).append(value)

    def arrays(self) -> dict[str, dict[str, np.ndarray]]:
        return {topic: {name: np.array(values) for name, values in table.items()}
                for topic, table in self.rows.items()}


def _record_plant(recorder: _Recorder, sample: PlantSample) -> None:
    s, o, d = sample.state, sample.observation, sample.disturbance
    recorder.add('/uam/state', step=sample.step, base_pose=s.base_pose, base_twist=s.base_twist, q=s.q, dq=s.dq,
                 ddq=sample.inputs.ddq, tau=o.tau, ee_position=o.ee_position, ee_velocity=o.ee_velocity,
                 cog_position=o.cog_position, momentum=o.momentum)
    recorder.add('/uam/disturbance', step=sample.step, wind_velocity=d.wind_velocity, wind_force=d.wind_force,
                 ee_force=d.ee_force)


def run_scenario(scenario: Scenario) -> RunRecord:
    """Run `scenario` to its end (or until it diverges) and record every topic."""
    dt, seeds = scenario.dt, scenario.seeds
    trajectory = Trajectory(scenario.trajectory)
    initial = solve_initial_condition(scenario.plant, scenario.trajectory.start)
    simulation = PlantSimulation(scenario.plant, scenario.wind, seeds.wind, scenario.impulses,
                                 PlantState.at_rest(initial.base_pose, initial.q), (initial.u1, initial.u2), dt)
    sensor = BaseSensor(scenario.noise, seeds.noise)
    pid = PidHover(scenario.pid, initial.u1, initial.u2, z_ref=float(initial.base_pose[1]),
                   pitch_ref=float(initial.base_pose[2]))
    model = controller_model(scenario.plant, scenario.model_error, seeds.model_error)
    gravity_model = scenario.plant if scenario.clik.gravity_masses == 'true' else model
    clik = make_clik(scenario.clik, model, gravity_model, initial.q, dt)

    recorder = _Recorder()
    first_singular, singular_steps, failure = None, 0, None
    for k in range(scenario.steps + 1):
        sample = simulation.sample()
        _record_plant(recorder, sample)
        state = sample.state
        pose, twist = sensor.measure(state.base_pose, state.base_twist)
        recorder.add('/uam/measured', step=k, base_pose=pose, base_twist=twist)
        u1, u2 = pid.update(state.base_pose, state.base_twist, dt)
        recorder.add('/uam/thrust', step=k, u1=u1, u2=u2)
        reference = trajectory(k * dt)
        recorder.add('/uam/ee_reference', step=k, position=reference[0], velocity=reference[1],
                     acceleration=reference[2])
        out = clik.step(pose, twist, u1, u2, reference)
        recorder.add('/uam/joint_command', step=k, q=out.q, dq=out.dq, ddq=out.ddq)
        recorder.add('/uam/clik_status', step=k, error=out.error, error_norm=out.error_norm,
                     manipulability=out.manipulability, singular=out.singular)
        if out.singular:
            singular_steps += 1
            if first_singular is None:
                first_singular = k * dt
        if k == scenario.steps:
            break
        simulation.advance(u1, u2, out.ddq)
        failure = _failure(simulation.state)
        if failure:
            _record_plant(recorder, simulation.sample())
            break
    end = simulation.time
    reasons = []
    if first_singular is not None:
        reasons.append(f'arm singular from t = {first_singular:.3f} s ({singular_steps} steps with manipulability '
                       f'below {scenario.clik.threshold:g}; damped least squares used)')
    if failure:
        reasons.append(f'{failure} at t = {end:.3f} s')
    verdict = Verdict(not reasons, '; '.join(reasons) or 'completed', end, first_singular, singular_steps)
    return RunRecord(scenario, initial, recorder.arrays(), verdict)


def _failure(state: PlantState) -> str | None:
    values = np.concatenate([state.base_pose, state.base_twist, state.q, state.dq])
    if not np.all(np.isfinite(values)):
        return 'state not finite'
    if math.hypot(state.base_pose[0], state.base_pose[1]) > DIVERGENCE_LIMIT:
        return f'base beyond {DIVERGENCE_LIMIT:g} m'
    return None
