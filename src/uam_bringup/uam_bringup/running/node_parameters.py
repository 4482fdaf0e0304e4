"""Each node's ROS 2 parameters for a run (docs/architecture.md, "Parameters"): the scenario sections it takes
(uam_sim.graph), derived from the validated scenario and its solved initial condition, and its own; and their
parameter files, which `uam run` hands its nodes and `uam params` writes for a graph started by hand. ROS-free."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import yaml

from uam_bringup.configuration.run_info import RunInfo, git_revision
from uam_bringup.configuration.scenario import Scenario
from uam_sim.graph import CLIK, ENDPOINTS, GRAPH, OBSERVER, PLANT, RECORDER, SENSOR, NodeSpec
from uam_sim.models.registry import initial_condition
from uam_sim.models.start import InitialCondition
from uam_sim.params import flat_parameters, unflatten
from uam_sim.topics import IMPULSE_APPLIED, subscribers_parameter


def node_parameters(scenario: Scenario, initial: InitialCondition, bag: Path, command_timeout_s: float,
                    live_port: int = 0, standard: bool = False) -> dict[str, dict[str, Any]]:
    """Each node's ROS 2 parameters: the scenario sections it takes (uam_sim.graph), derived from the
    scenario and its solved initial condition, and its own."""
    seeds = scenario.seeds
    # Every node that needs the posture is handed the joint angles solved here, so none solves it
    # again (the model derives the same start from them: its initial_condition with initial.q).
    start = dataclasses.replace(scenario.initial, q=tuple(initial.q))
    sections = {'plant': scenario.plant, 'initial': start, 'wind': scenario.wind, 'noise': scenario.noise,
                'model_error': scenario.model_error, 'pid': scenario.pid, 'clik': scenario.clik,
                'trajectory': scenario.trajectory}
    # No node needs /clock as its time source: each takes a step's time from its messages' stamps,
    # and a time source is one more 1 kHz subscription per node (docs/architecture.md).
    common = {'use_sim_time': False, 'dt': scenario.dt}
    own: dict[NodeSpec, dict[str, Any]] = {
        PLANT: {'steps': scenario.steps, 'wind_seed': seeds.wind, 'command_timeout_s': command_timeout_s,
                **_impulse_parameters(scenario)},
        SENSOR: {'noise_seed': seeds.noise},
        CLIK: {'model_error_seed': seeds.model_error},
        RECORDER: {'bag_path': str(bag), 'steps': scenario.steps, 'live_port': live_port,
                   # the live view draws the plant's frames
                   **(flat_parameters(scenario.plant, 'plant') if live_port else {})}}
    nodes = GRAPH + ((OBSERVER,) if standard else ())
    parameters = {spec.name: {**common, **own.get(spec, {}),
                              **{name: value for section in spec.sections if section in sections
                                 for name, value in flat_parameters(sections[section], section).items()}}
                  for spec in nodes}
    if standard:
        # The observer's subscriptions are awaited like the graph's own before the first message.
        for topic in OBSERVER.inputs:
            publisher, listeners = ENDPOINTS[topic]
            parameters[publisher][subscribers_parameter(topic)] = len(listeners) + 1
        parameters[RECORDER.name]['standard'] = True
    return parameters


def _impulse_parameters(scenario: Scenario) -> dict[str, list[Any]]:
    """The plant's `impulses` section: one list per field, an entry per impulse; none for no
    impulse (an empty list has no type in a parameter file)."""
    return {f'impulses.{name}': [getattr(impulse, name) for impulse in scenario.impulses]
            for name in IMPULSE_APPLIED.fields} if scenario.impulses else {}


def write_params_file(path: Path, node: str, parameters: dict[str, Any]) -> None:
    """A ROS 2 parameter file (`--params-file`) holding `parameters` (flat names) of the node `node`."""
    path.write_text(yaml.safe_dump({node: {'ros__parameters': unflatten(parameters)}}, sort_keys=False))


def write_parameter_files(folder: Path, scenario: Scenario, bag: Path, root: Path, command_timeout_s: float = 10.0,
                          live_port: int = 0, standard: bool = False) -> dict[str, Path]:
    """Each node's parameter file, `<node>.params.yaml` in `folder` (node_parameters; the recorder's with the run
    info of `scenario` at the checkout `root`): what `uam run` hands its nodes, and `uam params` writes for a graph
    started by hand with `ros2 run ... --ros-args --params-file`."""
    parameters = node_parameters(scenario, initial_condition(scenario.plant, scenario.initial), bag,
                                 command_timeout_s, live_port, standard)
    parameters[RECORDER.name]['run_info'] = RunInfo(scenario, git_revision(root), parameters).to_yaml()
    files = {node: folder / f'{node}.params.yaml' for node in parameters}
    for node, values in parameters.items():
        write_params_file(files[node], node, values)
    return files
