"""Count state messages (uam_sim.topics.STATE) and exit: the other end of `uam_sim state_talker`.

Exits 0 after `expected` messages arrived in order, 1 with a message saying what
did not arrive when `timeout_s` passes first; 0 when stopped by SIGINT or SIGTERM.
"""

from __future__ import annotations

import sys
import time
from typing import TYPE_CHECKING

import rclpy
from rclpy.node import Node

from uam_sim.nodes.messages import message_class
from uam_sim.nodes.parameters import declare
from uam_sim.nodes.runtime import GRAPH_QOS, spin_until_shutdown
from uam_sim.topics import STATE

if TYPE_CHECKING:
    from uam_interfaces.msg import UamState


class StateListener(Node):

    def __init__(self) -> None:
        super().__init__('state_listener')
        declare(self, 'expected', 10, 'messages', 'the messages to receive before exiting', 1, 1_000_000)
        declare(self, 'timeout_s', 30.0, 's', 'the wall time to wait for them', 0.1, 3600.0)
        self.expected = self.get_parameter('expected').value
        self.timeout_s = self.get_parameter('timeout_s').value
        self.steps: list[int] = []
        self.subscription = self.create_subscription(message_class(STATE), STATE.name, self._on_state, GRAPH_QOS)

    def _on_state(self, msg: UamState) -> None:
        self.steps.append(msg.step)

    @property
    def finished(self) -> bool:
        return len(self.steps) >= self.expected


def main(args: list[str] | None = None) -> int:
    rclpy.init(args=args)
    node = StateListener()
    deadline = time.monotonic() + node.timeout_s
    try:
        if spin_until_shutdown([node], done=lambda: node.finished or time.monotonic() > deadline):
            # Stopped by SIGINT or SIGTERM: a requested stop, not a failure.
            print(f'state_listener: stopped after {len(node.steps)} of {node.expected} messages')
            return 0
        if not node.finished:
            print(f'state_listener: received {len(node.steps)} of {node.expected} '
                  f'{node.subscription.topic_name} messages within {node.timeout_s} s', file=sys.stderr)
            return 1
        if node.steps[:node.expected] != list(range(node.expected)):
            print(f'state_listener: steps out of order: {node.steps[:20]}', file=sys.stderr)
            return 1
        print(f'state_listener: received {node.expected} {node.subscription.topic_name} messages')
        return 0
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    sys.exit(main())
