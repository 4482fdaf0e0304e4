"""The lock-step gate of a node: its input messages kept by step, a step released once every
input topic has delivered it (docs/architecture.md, "The lock-step handshake"). Nothing
depends on arrival order: each message is filed under the step of its own stamp."""

from __future__ import annotations

from typing import Any

from uam_sim.nodes.stamps import step_of
from uam_sim.topics import Topic


class StepInputs:

    def __init__(self, topics: tuple[Topic, ...], dt_ns: int) -> None:
        self.topics = topics
        self.dt_ns = dt_ns
        self._pending: dict[Topic, dict[int, Any]] = {topic: {} for topic in topics}

    def add(self, topic: Topic, message: Any) -> None:
        self._pending[topic][step_of(message.header.stamp, self.dt_ns)] = message

    def take(self, step: int) -> tuple[Any, ...] | None:
        """The messages of `step`, one per topic in the order of `topics`, once all are there."""
        if any(step not in pending for pending in self._pending.values()):
            return None
        return tuple(self._pending[topic].pop(step) for topic in self.topics)

    def missing(self, step: int) -> list[Topic]:
        """The topics that have not delivered `step` yet."""
        return [topic for topic, pending in self._pending.items() if step not in pending]
