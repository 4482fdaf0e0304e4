"""The plant's status lines: how a launcher follows a run of the graph.

The plant node prints one line on stdout per event; a launcher reads the plant's log
and parses the lines back with `parse`. Both ends use this module, so the format is
defined once: `uam-status <event> <value> ...`, values in the order of the event's
fields. Any other line (rclpy's log lines) is not an event.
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
class Stepped:
    """The last step is published, `seconds` of wall time after Connected."""

    steps: int
    seconds: float
    event: ClassVar[str] = 'stepped'


Event = Union[Connected, Progress, Stepped]
EVENTS: dict[str, type[Event]] = {cls.event: cls for cls in (Connected, Progress, Stepped)}


def format_event(event: Event) -> str:
    return ' '.join([PREFIX, event.event, *(repr(getattr(event, f.name)) for f in dataclasses.fields(event))])


def parse(line: str) -> Event | None:
    """The event a status line carries, or None for any other line."""
    words = line.split()
    if len(words) < 2 or words[0] != PREFIX or words[1] not in EVENTS:
        return None
    cls = EVENTS[words[1]]
    fields = dataclasses.fields(cls)
    if len(words) != 2 + len(fields):
        return None
    try:
        kinds = {'int': int, 'float': float}
        return cls(*(kinds[str(f.type)](word) for f, word in zip(fields, words[2:])))
    except (KeyError, ValueError):
        return None
