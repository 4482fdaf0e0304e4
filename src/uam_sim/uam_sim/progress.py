"""The plant's status lines: how a launcher follows a run of the graph.

The plant node prints one line on stdout per event; a launcher reads the plant's log
and parses the lines back with `parse`. Both ends use this module, so the format is
defined once: `uam-status <event> <value> ...`, values in the order of the event's
fields; a text field is the last, and takes the rest of the line. Any other line (rclpy's log
lines) is not an event.
"""

from __future__ import annotations

import dataclasses
from typing import ClassVar, Union

PREFIX = 'uam-status'


@dataclasses.dataclass(frozen=True)
class Connected:
    """The graph is connected; step 0 is published."""

    event: ClassVar[str] = 'connected'


@dataclasses.dataclass(frozen=True)
class Progress:
    """Step `step` of `steps` is published."""

    step: int
    steps: int
    event: ClassVar[str] = 'progress'


@dataclasses.dataclass(frozen=True)
class Ended:
    """The state that ends the run (uam_sim.termination) is published, `seconds` of wall time
    after Connected: `status` an ExitStatus value, `step` that state's."""

    status: str
    step: int
    seconds: float
    reason: str
    event: ClassVar[str] = 'ended'


@dataclasses.dataclass(frozen=True)
class Refused:
    """A live request (an impulse on uam/impulse) refused at step `step`, and why."""

    step: int
    reason: str
    event: ClassVar[str] = 'refused'

    def line(self) -> str:
        return f'{self.reason}; at step {self.step}'


Event = Union[Connected, Progress, Ended, Refused]
EVENTS: dict[str, type[Event]] = {cls.event: cls for cls in (Connected, Progress, Ended, Refused)}


def format_event(event: Event) -> str:
    values = [getattr(event, f.name) for f in dataclasses.fields(event)]
    return ' '.join([PREFIX, event.event, *(str(v) if isinstance(v, str) else repr(v) for v in values)])


def parse(line: str) -> Event | None:
    """The event a status line carries, or None for any other line."""
    words = line.split()
    if len(words) < 2 or words[0] != PREFIX or words[1] not in EVENTS:
        return None
    cls = EVENTS[words[1]]
    fields = dataclasses.fields(cls)
    values = words[2:]
    if fields and str(fields[-1].type) == 'str' and len(values) > len(fields):
        values = [*values[:len(fields) - 1], ' '.join(values[len(fields) - 1:])]
    if len(values) != len(fields):
        return None
    try:
        kinds = {'int': int, 'float': float, 'str': str}
        return cls(*(kinds[str(f.type)](word) for f, word in zip(fields, values, strict=True)))
    except (KeyError, ValueError):
        return None
