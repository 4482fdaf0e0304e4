"""The graph's nodes hand the hot kernels the types the in-process runner does: one compiled
signature each (tests/unit/test_compiled_signatures.py says why). The nodes' inputs come from the
CDR codec; here they go through it, and through the nodes' own conversions, in a fresh process."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

from uam_clik.params import ALGORITHMS

SCRIPT = textwrap.dedent('''
    import json, sys
    from pathlib import Path
    from uam_bringup.running.runner import run_scenario
    from uam_bringup.configuration.scenario import load_scenario
    from uam_clik import kernels as clik
    from uam_clik.algorithms import make_clik
    from uam_clik.trajectory import Trajectory
    from uam_sim import topics as contract
    from uam_sim.models.planar import kernels as plant
    from uam_sim.models.registry import initial_condition
    from uam_sim.nodes.messages import topic_codec
    from uam_sim.nodes.stamps import header_fields
    from uam_sim.params import ModelErrorParams
    from uam_sim.sensors.noise import BaseState
    from uam_sim.simulation import PlantSimulation

    def through_codec(topic, fields, step):
        codec = topic_codec(topic)
        return codec.decode(codec.encode({**header_fields(step, 1_000_000), **fields}))

    scenarios = Path(sys.argv[1])
    for algorithm in sys.argv[2:]:
        scenario = load_scenario(scenarios / 'fig12_acc.yaml', ['trajectory.t_path=0.02', 'trajectory.t_post=0.0',
                                                                 f'clik.algorithm={algorithm}'])
        record = run_scenario(scenario).topics
        initial = initial_condition(scenario.plant, scenario.initial)
        # The CLIK node's path: measurement and thrust decoded, as its _on_input does.
        controller = make_clik(scenario.clik, scenario.plant, ModelErrorParams(mode='none'), None, initial.q,
                               scenario.dt)
        trajectory = Trajectory(scenario.trajectory, scenario.initial.ee_start, ('x', 'z'))
        # The plant node's path: the commands decoded, as its _advance_if_ready does.
        simulation = PlantSimulation(scenario.plant, scenario.wind, 1, (), (initial.base_pose, initial.q),
                                     initial.actuation, scenario.dt, scenario.steps)
        for k in range(scenario.steps):
            measured = through_codec(contract.MEASURED, {name: record[contract.MEASURED.name][name][k]
                                                         for name in contract.MEASURED.fields}, k)
            thrust = through_codec(contract.THRUST, {name: record[contract.THRUST.name][name][k]
                                                     for name in contract.THRUST.fields}, k)
            out = controller.step(BaseState(measured['base_pose'], measured['base_twist']),
                                  thrust['actuation'], trajectory(k * scenario.dt))
            joint = through_codec(contract.JOINT_COMMAND, {'q': out.q, 'dq': out.dq, 'ddq': out.ddq}, k)
            simulation.sample()
            simulation.advance(thrust['actuation'], joint['ddq'])
    hot = {'plant.rk4_step': plant.rk4_step, 'plant.observe': plant.observe,
           **{f'clik.{name}': getattr(clik, name) for name in
              ('velocity_step', 'acceleration_step', 'fixed_base_step', 'frozen_step')}}
    print(json.dumps({name: len(kernel.signatures) for name, kernel in hot.items()}))
''')


def test_the_nodes_inputs_compile_no_second_signature(request):
    scenarios = str(request.config.rootpath / 'config' / 'scenarios')
    result = subprocess.run([sys.executable, '-c', SCRIPT, scenarios, *ALGORITHMS], capture_output=True, text=True,
                            timeout=600)
    assert result.returncode == 0, result.stderr[-3000:]
    counts = json.loads(result.stdout.strip().splitlines()[-1])
    assert counts == dict.fromkeys(counts, 1), counts
