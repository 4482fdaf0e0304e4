"""Progress of an in-process run, shown without a hook in the runner (uam_bringup/runner.py
takes none, and it must stay the graph's step for step).

While `steps_shown` is active, the runner builds its plant from a subclass of PlantSimulation
whose `advance` first does exactly what the plant's does, then, every `every` steps, moves a
ProgressBar: nothing the run computes changes (tests/unit/test_export.py compares the records).
The swap is of a module attribute, so it covers every run of this process while it lasts: one
in-process run at a time, as the command line makes them.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator

import numpy as np

from uam_bringup import runner
from uam_bringup.progress_bar import ProgressBar

EVERY = 100    # steps between two updates: 0.1 s simulated, a few ms of wall time


@contextlib.contextmanager
def steps_shown(steps: int, every: int = EVERY, label: str = 'run') -> Iterator[ProgressBar]:
    """Show the steps of the in-process runs made inside the block, out of `steps`."""
    original = runner.PlantSimulation
    bar = ProgressBar(label, steps, 'step')

    class ReportingSimulation(original):  # type: ignore[valid-type,misc]   # a class from a variable
        def advance(self, u1: float, u2: float, ddq: np.ndarray) -> None:
            super().advance(u1, u2, ddq)
            if self.step % every == 0 or self.step == self.steps:
                bar.to(self.step)

    setattr(runner, 'PlantSimulation', ReportingSimulation)
    try:
        yield bar
    finally:
        setattr(runner, 'PlantSimulation', original)
        bar.close()
