"""Each hot kernel is compiled for exactly one signature in a run: a second one would be compiled
inside the 1 kHz loop (seconds of a stalled graph), and means that a caller hands the kernel
other types than its other callers (a list, a read-only or non-contiguous array, an int for a
float). Checked in a fresh process, since signatures accumulate in one; the graph's message path
is checked in tests/graph/test_compiled_signatures.py."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

from uam_clik.params import ALGORITHMS

# Run every algorithm, with joint limits (the servo's kernels) and a null-space task, and report
# how many signatures each hot kernel has.
SCRIPT = textwrap.dedent('''
    import json, sys
    from pathlib import Path
    from uam_bringup.running.runner import run_scenario
    from uam_bringup.configuration.scenario import load_scenario
    from uam_clik import kernels as clik
    from uam_sim.models import servo
    from uam_sim.models.planar import kernels as plant
    from uam_sim.control.pid_hover import pid_command
    from uam_sim.disturbances.wind import plane_force
    scenarios = Path(sys.argv[1])
    for algorithm in sys.argv[2:]:
        overrides = ['trajectory.t_path=0.05', 'trajectory.t_post=0.0', f'clik.algorithm={algorithm}',
                     'plant.joint_limits.torque=[3.0, null]', 'plant.joint_limits.velocity=4.0']
        if algorithm in ('velocity', 'acceleration'):
            overrides.append('clik.null_space=manipulability')
        run_scenario(load_scenario(scenarios / 'fig12_acc.yaml', overrides))
    hot = {'plant.rk4_step': plant.rk4_step, 'plant.observe': plant.observe, 'plant.torque_map': plant.torque_map,
           'servo._kinematic': servo._kinematic, 'servo._torque': servo._torque,
           'servo.held_motion': servo.held_motion, 'pid_command': pid_command, 'plane_force': plane_force,
           **{f'clik.{name}': getattr(clik, name) for name in
              ('velocity_step', 'acceleration_step', 'fixed_base_step', 'frozen_step')}}
    print(json.dumps({name: len(kernel.signatures) for name, kernel in hot.items()}))
''')


def signature_counts(scenarios: str, *algorithms: str) -> dict[str, int]:
    result = subprocess.run([sys.executable, '-c', SCRIPT, scenarios, *algorithms], capture_output=True, text=True,
                            timeout=600, check=True)
    return json.loads(result.stdout.strip().splitlines()[-1])


def test_every_hot_kernel_has_one_signature_after_in_process_runs(request):
    scenarios = str(request.config.rootpath / 'config' / 'scenarios')
    counts = signature_counts(scenarios, *ALGORITHMS)
    assert counts == dict.fromkeys(counts, 1), counts
