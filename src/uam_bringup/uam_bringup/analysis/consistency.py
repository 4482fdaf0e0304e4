"""Whether a recording is the run its run info describes: the recorded reference and end-effector
force recomputed from the run info's scenario and impulses, step by step. A bag whose run info was
edited, swapped or written for another run would otherwise be scored against the wrong claim, its
path and hold split at the wrong time (docs/scoring.md, "Damage").

The graph and the in-process runner compute both with the very objects used here (the trajectory,
the impulses' forces), so a true run info agrees to rounding (TOLERANCE); a wind realization is not
checked (it is a function of the seed that a Dryden filter would replay at every read).
"""

from __future__ import annotations

import numpy as np

from uam_bringup.configuration.run_info import RunInfo
from uam_bringup.record import Topics
from uam_clik.trajectory import Trajectory
from uam_sim import topics as contract
from uam_sim.disturbances.base import world_indices
from uam_sim.disturbances.impulse import Impulse, ee_force
from uam_sim.models.registry import make_model

TOLERANCE = 1e-12   # [m, m/s, m/s^2, N]


def contradiction(topics: Topics, run_info: RunInfo, impulses: tuple[Impulse, ...]) -> str | None:
    """What of the recording its run info does not give, in words (the first topic, field and time
    where they part); None when the run info describes it."""
    scenario = run_info.scenario
    dt, axes = scenario.dt, make_model(scenario.plant).dimensions.task
    reference = topics[contract.EE_REFERENCE.name]
    if run_info.reference == 'trajectory' and len(reference['step']):
        trajectory = Trajectory(scenario.trajectory, scenario.initial.ee_start, axes)
        expected = [trajectory(int(k) * dt) for k in reference['step']]
        for i, name in enumerate(contract.EE_REFERENCE.fields):
            found = _parting(reference['step'], reference[name], np.array([e[i] for e in expected]), dt)
            if found:
                return f'{contract.EE_REFERENCE.name}.{name} is not the run info\'s trajectory from {found}'
    disturbance = topics[contract.DISTURBANCE.name]
    if len(disturbance['step']):
        indices = world_indices(axes)
        expected_force = np.array([ee_force(impulses, int(k) * dt, indices) for k in disturbance['step']])
        found = _parting(disturbance['step'], disturbance['ee_force'], expected_force, dt)
        if found:
            return f'{contract.DISTURBANCE.name}.ee_force is not what the run info\'s impulses give from {found}'
    return None


def _parting(steps: np.ndarray, recorded: np.ndarray, expected: np.ndarray, dt: float) -> str | None:
    """'t = ... s (recorded ..., expected ...)' at the first step where the two differ; None if none does."""
    if recorded.shape != expected.shape:
        return f't = 0 s (recorded shape {recorded.shape}, expected {expected.shape})'
    apart = np.flatnonzero(np.any(np.abs(recorded - expected) > TOLERANCE, axis=tuple(range(1, recorded.ndim))))
    if not apart.size:
        return None
    k = apart[0]
    return (f't = {int(steps[k]) * dt:.3f} s (recorded {np.round(recorded[k], 6).tolist()}, '
            f'expected {np.round(expected[k], 6).tolist()})')
