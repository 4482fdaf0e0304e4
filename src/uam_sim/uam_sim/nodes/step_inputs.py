"""The lock-step gate of a node (docs/architecture.md, "The lock-step handshake").

A node computes step k from the messages of step k of each of its input topics. In the
lock-step no input of step k + 1 can exist before the node has answered step k, so at any
time exactly one step is due: a message stamped for another step, or a second message for
the due step, cannot come from the graph's own nodes and ends the run at once
(`LockStepError`, naming the node and what arrived). Messages are keyed by their own stamps, never by
arrival order. The gate holds serialized messages: it reads only their stamps. The nodes
outside the lock-step check the order of what they take with `check_next`.
"""

from __future__ import annotations

from uam_sim.cdr import stamp_ns
from uam_sim.nodes.stamps import step_of
from uam_sim.topics import Topic


class LockStepError(RuntimeError):
    """A message the lock-step does not allow; the node exits 1 with this message."""


def check_next(node: str, topic: Topic, step: int, expected: int, kept: str) -> None:
    """A node outside the lock-step (the recorder, the observer) can fall behind, and its reader
    then drops the oldest messages it has not taken: LockStepError, unless `step` is the one due
    on `topic`; `kept` says what the node keeps of the run."""
    if step != expected:
        what = (f'{step - expected} messages lost, or this one is not from the graph' if step > expected
                else 'a repeated or out-of-order message')
        raise LockStepError(f'{node}: {topic.name}: step {step} arrived where step {expected} was due ({what}); '
                            f'{kept}')


class StepInputs:

    def __init__(self, node: str, topics: tuple[Topic, ...], dt_ns: int) -> None:
        self.node = node         # named in the errors: several nodes can share a process
        self.topics = topics
        self.dt_ns = dt_ns
        self.step = 0            # the step due
        self._pending: dict[Topic, bytes] = {}

    def add(self, topic: Topic, message: bytes) -> None:
        step = step_of(stamp_ns(message), self.dt_ns)
        if step != self.step:
            raise LockStepError(f'{self.node}: {topic.name}: a message stamped for step {step} arrived while step '
                                f'{self.step} is due (not from this graph\'s lock-step)')
        if topic in self._pending:
            raise LockStepError(f'{self.node}: {topic.name}: a second message for step {step} '
                                '(one per step is allowed)')
        self._pending[topic] = message

    def take(self) -> tuple[bytes, ...] | None:
        """The messages of the step due, one per topic in the order of `topics`, once all are
        there; the next step is due then."""
        if len(self._pending) < len(self.topics):
            return None
        messages = tuple(self._pending.pop(topic) for topic in self.topics)
        self.step += 1
        return messages

    def missing(self) -> list[Topic]:
        """The topics that have not delivered the step due yet."""
        return [topic for topic in self.topics if topic not in self._pending]
