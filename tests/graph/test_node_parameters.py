"""Every parameter the launcher sends a node is one the node declares (ROS 2 ignores an undeclared
override without a word), and every scenario section a node declares is sent in full (no node
default stands in for the scenario's value): the graph's registry (uam_sim.graph) holds both
sides to one list of sections per node."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import pytest

from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.running.launcher import _params_file, node_parameters
from uam_sim.graph import NODES, RECORDER
from uam_sim.models.registry import initial_condition

SCENARIO_SECTIONS = ('plant', 'initial', 'wind', 'noise', 'model_error', 'pid', 'clik', 'trajectory', 'impulses')

# Builds each node of the graph from the launcher's parameter files, in a process of its own, and
# prints the parameters each declares.
SCRIPT = textwrap.dedent('''
    import importlib, json, sys
    import rclpy
    from uam_sim.graph import NODES
    files = sys.argv[1:]
    rclpy.init(args=['--ros-args', *(arg for path in files for arg in ('--params-file', path))])
    declared = {}
    for name in [path.rsplit('/', 1)[-1].split('.')[0] for path in files]:
        node = importlib.import_module(NODES[name].module).MAIN.make()
        declared[name] = sorted(node._parameters)
        node.destroy_node()
    rclpy.shutdown()
    print(json.dumps(declared))
''')


@pytest.mark.parametrize('live_port', [0, 8799])
def test_what_each_node_declares_is_what_the_launcher_sends(tmp_path, ros_env, request, live_port):
    root = request.config.rootpath
    scenario = load_scenario(root / 'config' / 'scenarios' / 'fig10_vel_impulse.yaml',
                             ['plant.joint_limits.torque=[3.0, null]', 'impulses=[{start: 0.1, peak: 12.0}]',
                              'trajectory.t_path=0.2', 'trajectory.t_post=0.1'])
    parameters = node_parameters(scenario, initial_condition(scenario.plant, scenario.initial), tmp_path / 'bag',
                                 10.0, live_port=live_port, standard=True)
    assert set(parameters) == set(NODES)
    files = []
    for node, values in parameters.items():
        files.append(tmp_path / f'{node}.params.yaml')
        _params_file(files[-1], node, values)
    result = subprocess.run([sys.executable, '-c', SCRIPT, *map(str, files)], env=ros_env, capture_output=True,
                            text=True, timeout=300)
    assert result.returncode == 0, result.stderr[-3000:]
    declared = json.loads(result.stdout.strip().splitlines()[-1])
    for name, spec in NODES.items():
        sent, own = set(parameters[name]), set(declared[name])
        assert sent <= own, f'{name} ignores {sorted(sent - own)}'
        sections = set(spec.sections) | ({'plant'} if spec is RECORDER and live_port else set())
        in_sections = {p for p in own if p.split('.')[0] in SCENARIO_SECTIONS}
        assert {p.split('.')[0] for p in in_sections} == sections, name
        assert in_sections <= sent, f'{name} keeps its defaults for {sorted(in_sections - sent)}'

