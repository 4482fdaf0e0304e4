"""How a run ends: the one exit status of every run, and the one check that decides it.

The simulation (uam_sim.simulation) calls `end_of_step` after every step it integrates, so the
in-process runner and the plant node stop at the same state for the same reason. The state that
ends a run is published and answered by every node like any other (the graph's last step), and
the plant publishes a RunEnd message (uam_sim.topics.RUN_END) stamped with it, so a bag says how
its run ended. Statuses that no simulation decides (a node that died, a signal) are the graph's
and the command line's; they share this enum and its exit codes (docs/architecture.md, "How a
run ends").
"""

from __future__ import annotations

import dataclasses
import enum
import math

import numpy as np

# [m] a base this far from the origin has left any meaningful experiment.
DIVERGENCE_LIMIT = 100.0


class ExitStatus(enum.StrEnum):
    """How a run ended, with the exit code of `uam run` for it (the value is what a bag records)."""

    COMPLETED = 'completed'    # every step simulated
    DIVERGED = 'diverged'      # the state became non-finite, or the base left DIVERGENCE_LIMIT
    SINGULAR = 'singular'      # a command was not finite: the controller's solve failed beyond
                               # what damped least squares recovers
    STOPPED = 'stopped'        # a signal (Ctrl-C, SIGTERM) ended it before its last step
    FAILED = 'failed'          # the graph failed: a node exited, did not answer, or never connected

    @property
    def exit_code(self) -> int:
        return _EXIT_CODES[self]

    @property
    def failed(self) -> bool:
        return self is not ExitStatus.COMPLETED


_EXIT_CODES = {ExitStatus.COMPLETED: 0, ExitStatus.FAILED: 1, ExitStatus.DIVERGED: 4, ExitStatus.SINGULAR: 5,
               ExitStatus.STOPPED: 130}


@dataclasses.dataclass(frozen=True)
class RunEnd:
    """The end of a run: its status, the last step reached (its state is the last one
    recorded) and why, in words."""

    status: ExitStatus
    step: int
    time: float       # [s] simulated time of `step`
    reason: str

    def line(self) -> str:
        """The one line a command prints for it."""
        return f'{self.status.value} at t = {self.time:.3f} s (step {self.step}): {self.reason}'


def _finite(*values: np.ndarray | float) -> bool:
    # A sum of floats is finite exactly when every one of them is (short of overflowing 1e308);
    # summed as Python floats, which for a few small arrays costs less than numpy's calls.
    total = 0.0
    for value in values:
        total += sum(value.tolist()) if isinstance(value, np.ndarray) else value
    return math.isfinite(total)


def end_of_step(position: np.ndarray, state: tuple[np.ndarray, ...], commands: tuple[np.ndarray | float, ...],
                step: int, steps: int, dt: float) -> RunEnd | None:
    """How the run ends at state `step`, reached with `commands` (the thrust and joint command of
    step - 1) from a run of `steps` steps; None while it goes on. `position` is the base's position
    [m], `state` every array of the state vector. A non-finite command names the controller, since
    the state it produces is not finite either."""
    time = step * dt
    if not _finite(*commands):
        return RunEnd(ExitStatus.SINGULAR, step, time, f'the commands of step {step - 1} are not finite')
    if not _finite(*state):
        return RunEnd(ExitStatus.DIVERGED, step, time, 'state not finite')
    if math.hypot(*position.tolist()) > DIVERGENCE_LIMIT:
        return RunEnd(ExitStatus.DIVERGED, step, time, f'base beyond {DIVERGENCE_LIMIT:g} m')
    if step >= steps:
        return RunEnd(ExitStatus.COMPLETED, step, time, f'{steps} steps simulated')
    return None
