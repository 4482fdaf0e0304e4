"""How far a long command is: a tqdm bar on stderr where stderr is a terminal, and a line per
tenth of the work otherwise (a log, a pipe, CI), so stdout keeps only the command's result.
Campaigns (runs), `uam animate` (frames), `uam export` (steps, then messages) and in-process
runs (steps) all show their progress with it.
"""

from __future__ import annotations

import sys
import time
from types import TracebackType

from tqdm import tqdm

LINES = 10    # lines without a terminal: one per tenth of the work


class ProgressBar:
    """`done` of `total` units of work and the time left; `counts` are extra tallies shown beside
    them (a campaign's errors). `shown=False` shows nothing (a library call, a test)."""

    def __init__(self, label: str, total: int, unit: str, done: int = 0, shown: bool = True) -> None:
        self.label, self.total, self.unit, self.shown = label, total, unit, shown
        self.counts: dict[str, int] = {}
        # disable=None: tqdm draws only where stderr is a terminal; the lines below stand in elsewhere.
        self.bar = tqdm(total=total, initial=done, desc=label, unit=unit, file=sys.stderr,
                        disable=None if shown else True, smoothing=0.1)
        self._step = max(1, total // LINES)
        self._next_line = done + self._step
        self._done, self._start, self._first = done, time.monotonic(), done

    def update(self, n: int = 1, **counts: int) -> None:
        """`n` more units done; `counts` replace the tallies shown."""
        self._done += n
        self.counts.update(counts)
        self.bar.update(n)
        if counts:
            self.bar.set_postfix(counts, refresh=False)
        if self.shown and self.bar.disable and (self._done >= self._next_line or self._done == self.total):
            while self._next_line <= self._done:
                self._next_line += self._step
            print(self.line(), file=sys.stderr, flush=True)

    def to(self, done: int) -> None:
        """`done` units done in all."""
        self.update(done - self._done)

    def line(self) -> str:
        """The line shown without a terminal: `label: 3/10 units, 0 errors, ~5 s left`."""
        rate = (self._done - self._first) / max(time.monotonic() - self._start, 1e-9)
        left = (self.total - self._done) / rate if rate > 0 else float('nan')
        tallies = ''.join(f', {value} {name}' for name, value in self.counts.items())
        return f'{self.label}: {self._done}/{self.total} {self.unit}s{tallies}, ~{left:.0f} s left'

    def close(self) -> None:
        self.bar.close()

    def __enter__(self) -> ProgressBar:
        return self

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None,
                 trace: TracebackType | None) -> None:
        self.close()


class FrameCallback:
    """A `(frame, frames)` callback, as matplotlib's Animation.save calls it (frame counted from 0,
    before it is written), shown as a ProgressBar made on the first call, when the total is known."""

    def __init__(self, label: str, unit: str) -> None:
        self.label, self.unit = label, unit
        self.bar: ProgressBar | None = None

    def __call__(self, frame: int, frames: int) -> None:
        if self.bar is None:
            self.bar = ProgressBar(self.label, frames, self.unit)
        self.bar.to(frame + 1)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
