"""Compile the numba kernels the tests call into numba's disk cache (NUMBA_CACHE_DIR, tools/env.sh),
before the test workers start: a cold worker compiles every kernel it meets itself, so two workers
would each compile the same ones (the batched engine's alone for minutes). Each part is a short run
of the very path the tests take, so a kernel is compiled for the one signature the tests hand it
(tests/unit/test_compiled_signatures.py); a warm cache makes a part a few seconds of loading.

Run: tools/in-env python tools/compile_kernels.py [PART ...]   (PART: planar, spatial, batch; all by default)
"""

from __future__ import annotations

import sys
from collections.abc import Callable

from uam_bringup.batch.engine import run_batch
from uam_bringup.configuration.paths import scenario_path
from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.running.runner import run_scenario
from uam_clik.params import ALGORITHMS

# A short run with an impulse in it (a scenario's own impulses come after its end).
SHORT = ['trajectory.t_path=0.05', 'trajectory.t_post=0.0', 'impulses=[{start: 0.01, duration: 0.02, peak: 12}]']
# The servo's kernels (torque and velocity limits) and a null-space task, as the signature test runs them.
LIMITED = ['plant.joint_limits.torque=[3.0, null]', 'plant.joint_limits.velocity=4.0']
SPATIAL = ('spatial_hover', 'spatial_fig08_vel', 'spatial_fig12_acc', 'spatial_fig13_acc_3dof')


def planar() -> None:
    """Every CLIK family on the planar model, with joint limits."""
    for algorithm in ALGORITHMS:
        null_space = ['clik.null_space=manipulability'] if algorithm in ('velocity', 'acceleration') else []
        run_scenario(load_scenario(scenario_path('fig12_acc'), [*SHORT, *LIMITED, f'clik.algorithm={algorithm}',
                                                                *null_space]))


def spatial() -> None:
    """The spatial scenarios (their wind models, both CLIK families, the task axes) and the SE(3) hover."""
    for name in SPATIAL:
        run_scenario(load_scenario(scenario_path(name), SHORT))
    run_scenario(load_scenario(scenario_path('spatial_hover'), [*SHORT, 'pid.controller=se3']))


def batch() -> None:
    """The batched engine's kernels: its whole runs (every planar scenario) and its stepping (the vector env's)."""
    import gymnasium
    import numpy as np

    import uam_gym  # noqa: F401 (registers the environments)
    run_batch([load_scenario(scenario_path('fig12_acc'), SHORT)])
    for name in ('uam/VelocityCircle-v0', 'uam/AccelerationCircle-v0'):
        vector = gymnasium.make_vec(name, 2, overrides=SHORT[:2])
        vector.reset(seed=1)
        vector.step(np.zeros(vector.action_space.shape))
        vector.close()


PARTS: dict[str, Callable[[], None]] = {'planar': planar, 'spatial': spatial, 'batch': batch}


def main(names: list[str]) -> int:
    unknown = sorted(set(names) - PARTS.keys())
    if unknown:
        print(f'compile_kernels: unknown part {", ".join(unknown)}; the parts: {", ".join(PARTS)}', file=sys.stderr)
        return 2
    for name in names or PARTS:
        PARTS[name]()
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
