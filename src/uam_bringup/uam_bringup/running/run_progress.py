"""Progress of an in-process run: a ProgressBar moved by the runner's step callback
(`run_scenario(..., on_step=...)`), which sees the step reached and changes nothing the run
computes (tests/unit/test_export.py compares the records)."""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator

from uam_bringup.running.progress_bar import ProgressBar

EVERY = 100    # steps between two updates: 0.1 s simulated, a few ms of wall time


@contextlib.contextmanager
def steps_shown(steps: int, every: int = EVERY, label: str = 'run') -> Iterator[Callable[[int], None]]:
    """A step callback for run_scenario that shows the steps reached out of `steps`."""
    bar = ProgressBar(label, steps, 'step')

    def on_step(step: int) -> None:
        if step % every == 0 or step == steps:
            bar.to(step)
    try:
        yield on_step
    finally:
        bar.close()
