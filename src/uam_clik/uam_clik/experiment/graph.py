"""Running a scenario through the node graph: every node its own process, the same
executables `ros2 run` starts, in a DDS domain of the run's own.

The launcher resolves each node's parameters from the scenario (written as ROS 2
parameter files, passed with --params-file), starts the recorder, sensor, PID,
CLIK and plant, follows the plant's progress, and stops every process when the run
ends, fails, or stops answering. It never leaves a process behind.
"""

from __future__ import annotations

import dataclasses
import os
import signal
import subprocess
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import yaml

from uam_clik.clik import ClikParams
from uam_clik.experiment.scenario import Scenario
from uam_clik.trajectory import TrajectoryParams
from uam_sim.control.pid_hover import PidGains
from uam_sim.graph.domain_id import reserved_domain_id
from uam_sim.graph.executables import find_executable
from uam_sim.model.initial_condition import solve_initial_condition
from uam_sim.nodes.parameters import flat_defaults, flatten
from uam_sim.params import ModelErrorParams, NoiseParams, UamParams, WindParams, unflatten

NODES = (('recorder', 'uam_sim'), ('sensor', 'uam_sim'), ('pid_hover', 'uam_sim'), ('clik', 'uam_clik'),
         ('plant', 'uam_sim'))
STATE_SUBSCRIBERS = 3          # sensor, PID hover, recorder
STOP_TIMEOUT_S = 10.0


@dataclasses.dataclass
class GraphRun:
    bag: Path
    logs: Path
    completed: bool
    reason: str
    wall_time: float          # [s] the whole run, process start-up included
    stepping_time: float      # [s] from the graph connecting to the last step
    simulated_time: float     # [s]

    @property
    def real_time_factor(self) -> float:
        """Simulated seconds per wall second while stepping."""
        return self.simulated_time / self.stepping_time if self.stepping_time > 0 else 0.0


def _section(data: dict[str, Any], name: str, cls: type) -> dict[str, Any]:
    values = flat_defaults(cls, name)
    values.update(flatten(data.get(name) or {}, cls, name))
    return values


def node_parameters(data: dict[str, Any], scenario: Scenario, bag: Path, run_info: str,
                    command_timeout_s: float) -> dict[str, dict[str, Any]]:
    """Each node's parameters, resolved from the scenario mapping `data` (already validated)."""
    seeds = scenario.seeds
    initial = solve_initial_condition(scenario.plant, scenario.trajectory.start)
    impulses = scenario.impulses
    common = {'use_sim_time': True, 'dt': scenario.dt}
    plant = {**common, 'steps': scenario.steps, 'wind_seed': seeds.wind,
             'initial.ee_start': list(scenario.trajectory.start), 'state_subscribers': STATE_SUBSCRIBERS,
             'command_timeout_s': command_timeout_s,
             **_section(data, 'plant', UamParams), **_section(data, 'wind', WindParams)}
    if impulses:  # an empty list has no type in a parameter file, so none is written
        for name in ('start', 'duration', 'peak', 'direction', 'profile'):
            plant[f'impulses.{name}'] = [getattr(impulse, name) for impulse in impulses]
    pid = {**common, 'u1_feedforward': initial.u1, 'u2_feedforward': initial.u2,
           'z_ref': float(initial.base_pose[1]), 'pitch_ref': float(initial.base_pose[2]),
           **_section(data, 'pid', PidGains)}
    clik = {**common, 'model_error_seed': seeds.model_error, **_section(data, 'plant', UamParams),
            **_section(data, 'model_error', ModelErrorParams), **_section(data, 'clik', ClikParams),
            **_section(data, 'trajectory', TrajectoryParams)}
    sensor = {**common, 'noise_seed': seeds.noise, **_section(data, 'noise', NoiseParams)}
    recorder = {**common, 'bag_path': str(bag), 'steps': scenario.steps, 'run_info': run_info}
    return {'plant': plant, 'pid_hover': pid, 'clik': clik, 'sensor': sensor, 'recorder': recorder}


def _params_file(path: Path, node: str, parameters: dict[str, Any]) -> None:
    path.write_text(yaml.safe_dump({node: {'ros__parameters': unflatten(parameters)}}, sort_keys=False))


def git_revision(root: Path) -> str:
    try:
        rev = subprocess.run(['git', 'rev-parse', 'HEAD'], cwd=root, capture_output=True, text=True,
                             check=True).stdout.strip()
        dirty = subprocess.run(['git', 'status', '--porcelain', '--untracked-files=no'], cwd=root,
                               capture_output=True, text=True).stdout.strip()
        return rev + ('-dirty' if dirty else '')
    except (OSError, subprocess.CalledProcessError):
        return 'unknown'


def _tail(path: Path, lines: int = 8) -> str:
    try:
        return '\n'.join(path.read_text(errors='replace').strip().splitlines()[-lines:])
    except OSError:
        return ''


def run_graph(data: dict[str, Any], scenario: Scenario, bag: Path, logs: Path, root: Path,
              progress: Callable[[str], None] = print, command_timeout_s: float = 10.0,
              stall_timeout_s: float = 60.0) -> GraphRun:
    """Run `scenario` through the node graph, recording into the new directory `bag`."""
    logs.mkdir(parents=True, exist_ok=True)
    bag.parent.mkdir(parents=True, exist_ok=True)
    run_info = yaml.safe_dump({'scenario': data, 'seed': scenario.seed, 'git_revision': git_revision(root)},
                              sort_keys=False)
    parameters = node_parameters(data, scenario, bag, run_info, command_timeout_s)
    info = yaml.safe_load(run_info)
    info['node_parameters'] = {name: {k: v for k, v in p.items() if k != 'run_info'} for name, p in parameters.items()}
    parameters['recorder']['run_info'] = yaml.safe_dump(info, sort_keys=False)
    processes: dict[str, subprocess.Popen] = {}
    start = time.monotonic()
    with reserved_domain_id() as domain_id:
        env = dict(os.environ, ROS_DOMAIN_ID=str(domain_id))
        env.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
        progress(f'ROS_DOMAIN_ID={domain_id}, discovery {env["ROS_AUTOMATIC_DISCOVERY_RANGE"]}, logs in {logs}')
        try:
            for node, package in NODES:
                params_path = logs / f'{node}.params.yaml'
                _params_file(params_path, node, parameters[node])
                log = open(logs / f'{node}.log', 'w')
                processes[node] = subprocess.Popen(
                    [str(find_executable(package, node)), '--ros-args', '--params-file', str(params_path)],
                    env=env, stdout=log, stderr=subprocess.STDOUT)
                log.close()
            completed, reason, steps, stepping = _supervise(processes, logs, scenario, progress, stall_timeout_s)
        finally:
            _stop_all(processes)
    wall = time.monotonic() - start
    return GraphRun(bag, logs, completed, reason, wall, stepping, steps * scenario.dt)


def _supervise(processes, logs: Path, scenario: Scenario, progress, stall_timeout_s: float):
    """Follow the run until the plant and the recorder are done, or something fails.

    Returns (completed, reason, steps reached, wall seconds spent stepping).
    """
    plant_log = logs / 'plant.log'
    follower = _LogFollower(plant_log)
    steps, last_change, last_report = 0, time.monotonic(), 0.0
    t0, stepped_in = None, None
    while True:
        time.sleep(0.2)
        # Poll before reading the log, so that the lines of a plant that has just exited are all read.
        plant_code = processes['plant'].poll()
        for line in follower.new_lines():
            if line.startswith('progress '):
                steps = int(line.split()[1])
                last_change = time.monotonic()
            elif line == 'graph connected':
                t0 = time.monotonic()
                progress('graph connected')
            elif line.startswith('stepped '):
                stepped_in = float(line.split()[-2])
        now = time.monotonic()
        if t0 is not None and now - last_report > 1.0 and steps:
            last_report = now
            progress(f't = {steps * scenario.dt:6.2f} / {scenario.duration:g} s simulated, '
                     f'real-time factor {steps * scenario.dt / (now - t0):.2f}')
        # The plant's own measure once it has finished, the launcher's estimate until then.
        stepping = stepped_in if stepped_in is not None else (now - t0 if t0 is not None else 0.0)
        for node, process in processes.items():
            code = process.poll()
            # The recorder exits 0 once it holds the whole run, possibly before the plant has exited.
            if code is None or node == 'plant' or (node == 'recorder' and code == 0):
                continue
            reason = f'node {node} exited with code {code} during the run:\n{_tail(logs / f"{node}.log")}'
            return False, reason, steps, stepping
        if plant_code is not None:
            if plant_code != 0:
                return False, f'node plant exited with code {plant_code}:\n{_tail(plant_log)}', steps, stepping
            completed, reason = _wait_for_recorder(processes['recorder'], logs)
            return completed, reason, steps, stepping
        if now - last_change > stall_timeout_s:
            reason = f'no progress for {stall_timeout_s:g} s (stuck at step {steps}):\n{_tail(plant_log)}'
            return False, reason, steps, stepping


class _LogFollower:
    """The complete lines appended to a log file since the last call."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.offset = 0

    def new_lines(self) -> list[str]:
        try:
            with open(self.path, 'rb') as handle:
                handle.seek(self.offset)
                chunk = handle.read()
        except OSError:
            return []
        complete = chunk[:chunk.rfind(b'\n') + 1]
        self.offset += len(complete)
        return complete.decode(errors='replace').splitlines()


def _wait_for_recorder(recorder: subprocess.Popen, logs: Path) -> tuple[bool, str]:
    try:
        code = recorder.wait(timeout=60.0)
    except subprocess.TimeoutExpired:
        return False, f'recorder did not finish within 60 s after the plant:\n{_tail(logs / "recorder.log")}'
    if code != 0:
        return False, f'recorder exited with code {code}:\n{_tail(logs / "recorder.log")}'
    return True, 'completed'


def _stop_all(processes: dict[str, subprocess.Popen]) -> None:
    """SIGTERM every node still running (the recorder last, so it closes the bag), then SIGKILL."""
    order = [n for n in processes if n != 'recorder'] + (['recorder'] if 'recorder' in processes else [])
    for node in order:
        if processes[node].poll() is None:
            processes[node].send_signal(signal.SIGTERM)
    deadline = time.monotonic() + STOP_TIMEOUT_S
    for node in order:
        try:
            processes[node].wait(timeout=max(0.1, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            processes[node].kill()
            processes[node].wait()
