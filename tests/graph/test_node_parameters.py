"""Every parameter the launcher sends a node is one the node declares (ROS 2 ignores an undeclared
override without a word), and every scenario section a node declares is sent in full (no node
default stands in for the scenario's value): the graph's registry (uam_sim.graph) holds both
sides to one list of sections per node. Every parameter a node declares is described with its
meaning and unit, ranged where it is a number (the range of the dataclass's checks, refused by the
node at start-up), and read-only: a change to a running node is refused naming the parameter."""

from __future__ import annotations

import json
import re
import subprocess
import sys
import textwrap

import pytest

from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.running.node_parameters import node_parameters, write_params_file
from uam_sim.graph import NODES, PLANT, RECORDER
from uam_sim.models.registry import initial_condition

SCENARIO_SECTIONS = ('plant', 'initial', 'wind', 'noise', 'model_error', 'pid', 'clik', 'trajectory', 'impulses')

# Builds each node of the graph from the launcher's parameter files, in a process of its own, and
# prints the parameters each declares.
SCRIPT = textwrap.dedent('''
    import importlib, json, sys
    import rclpy
    from rclpy.parameter import Parameter
    from uam_sim.graph import NODES
    files = sys.argv[1:]
    rclpy.init(args=['--ros-args', *(arg for path in files for arg in ('--params-file', path))])
    declared, described = {}, {}
    for name in [path.rsplit('/', 1)[-1].split('.')[0] for path in files]:
        node = importlib.import_module(NODES[name].module).MAIN.make()
        declared[name] = sorted(node._parameters)
        own = [p for p in declared[name] if p not in ('use_sim_time', 'start_type_description_service')]
        described[name] = {}
        for parameter, d in zip(own, node.describe_parameters(own)):
            value = node._parameters[parameter]
            if value.type_ == value.Type.NOT_SET:     # an array declared by type: set a value of that type
                value = Parameter(parameter, value=['x'] if d.type == 9 else [1.0])
            result = node.set_parameters([value])[0]   # its own value, or one of its type
            refused = None if result.successful else result.reason
            described[name][parameter] = {
                'type': d.type, 'description': d.description, 'constraints': d.additional_constraints,
                'read_only': d.read_only, 'refused': refused,
                'floating': [(r.from_value, r.to_value) for r in d.floating_point_range],
                'integer': [(r.from_value, r.to_value) for r in d.integer_range]}
        node.destroy_node()
    rclpy.shutdown()
    print(json.dumps({'declared': declared, 'described': described}))
''')


def _declared(tmp_path, ros_env, root, live_port):
    """The launcher's parameters of each node, and what each node declares and how it describes it."""
    scenario = load_scenario(root / 'config' / 'scenarios' / 'fig10_vel_impulse.yaml',
                             ['plant.joint_limits.torque=[3.0, null]', 'impulses=[{start: 0.1, peak: 12.0}]',
                              'trajectory.t_path=0.2', 'trajectory.t_post=0.1'])
    parameters = node_parameters(scenario, initial_condition(scenario.plant, scenario.initial), tmp_path / 'bag',
                                 10.0, live_port=live_port, standard=True)
    assert set(parameters) == set(NODES)
    files = []
    for node, values in parameters.items():
        files.append(tmp_path / f'{node}.params.yaml')
        write_params_file(files[-1], node, values)
    result = subprocess.run([sys.executable, '-c', SCRIPT, *map(str, files)], env=ros_env, capture_output=True,
                            text=True, timeout=300)
    assert result.returncode == 0, result.stderr[-3000:]
    return parameters, files, json.loads(result.stdout.strip().splitlines()[-1])


@pytest.mark.parametrize('live_port', [0, 8799])
def test_what_each_node_declares_is_what_the_launcher_sends(tmp_path, ros_env, request, live_port):
    parameters, _, found = _declared(tmp_path, ros_env, request.config.rootpath, live_port)
    declared = found['declared']
    for name, spec in NODES.items():
        sent, own = set(parameters[name]), set(declared[name])
        assert sent <= own, f'{name} ignores {sorted(sent - own)}'
        sections = set(spec.sections) | ({'plant'} if spec is RECORDER and live_port else set())
        in_sections = {p for p in own if p.split('.')[0] in SCENARIO_SECTIONS}
        assert {p.split('.')[0] for p in in_sections} == sections, name
        assert in_sections <= sent, f'{name} keeps its defaults for {sorted(in_sections - sent)}'



DOUBLE, INTEGER, DOUBLE_ARRAY = 3, 2, 8    # rcl_interfaces ParameterType
UNIT = re.compile(r'^(?P<meaning>.{12,}) \[(?P<unit>[^\]]+)\]$')

# The plant built with a mass out of the range of UavParams' check.
SCRIPT_OUT_OF_RANGE = textwrap.dedent('''
    import importlib, sys
    import rclpy
    from rclpy.exceptions import InvalidParameterValueException
    from uam_sim.graph import PLANT
    rclpy.init(args=['--ros-args', '--params-file', sys.argv[1], '-p', 'plant.uav.mass:=-1.0'])
    try:
        importlib.import_module(PLANT.module).MAIN.make()
    except InvalidParameterValueException as error:
        print(f'refused: {error}')
''')


def test_every_parameter_is_described_ranged_and_read_only(tmp_path, ros_env, request):
    _, files, found = _declared(tmp_path, ros_env, request.config.rootpath, 8798)
    for node, described in found['described'].items():
        assert described, node
        for name, d in described.items():
            where = f'{node}: {name}'
            match = UNIT.match(d['description'])
            assert match, f'{where}: {d["description"]!r} has no unit'
            assert 'docs/model.md, docs/controllers.md' not in d['description'], where   # the old generic text
            assert match['meaning'] not in (name, name.rsplit('.', 1)[-1]), where      # more than its name
            if d['type'] in (DOUBLE, DOUBLE_ARRAY):
                assert len(d['floating']) == 1 and d['constraints'].startswith('in '), where
            elif d['type'] == INTEGER:
                assert len(d['integer']) == 1 and d['constraints'].startswith('in '), where
            else:
                assert not d['floating'] and not d['integer'], where
            assert d['read_only'], where
            assert d['refused'] and 'read-only' in d['refused'], where    # a running node's is refused
    plant = found['described'][PLANT.name]
    assert plant['plant.uav.mass']['description'] == 'm_B, the mass of the base [kg]'
    assert plant['plant.uav.mass']['floating'] == [[0.0, float('inf')]]        # (0, inf] of UavParams' check
    assert plant['plant.uav.mass']['constraints'] == 'in (0, inf]'
    assert plant['wind.n_sines']['integer'] == [[1, 10000]]
    assert plant['plant.gravity']['floating'] == [[0.0, 100.0]]
    assert plant['impulses.peak']['floating'] == [[0.0, 1e4]] and plant['impulses.peak']['constraints'] == (
        'in [0, 10000] each')
    assert found['described'][RECORDER.name]['live_port']['integer'] == [[0, 65535]]
    [plant_file] = [path for path in files if path.name.startswith(f'{PLANT.name}.')]
    result = subprocess.run([sys.executable, '-c', SCRIPT_OUT_OF_RANGE, str(plant_file)], env=ros_env,
                            capture_output=True, text=True, timeout=300)
    assert 'refused:' in result.stdout and 'plant.uav.mass' in result.stdout, result.stdout + result.stderr[-2000:]
