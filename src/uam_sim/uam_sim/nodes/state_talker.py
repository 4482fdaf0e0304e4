"""Publish synthetic state messages (uam_sim.topics.STATE): a connectivity probe for the graph.

It checks that messages, DDS discovery and `ros2 run`-style executables work on
a machine, before the plant exists or without starting it.
"""

from __future__ import annotations

import sys
from typing import Any

import rclpy
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.publisher import Publisher

from uam_sim.nodes.messages import message_class
from uam_sim.nodes.parameters import declare
from uam_sim.nodes.runtime import GRAPH_QOS, spin_until_shutdown
from uam_sim.topics import STATE


class StateTalker(Node):

    def __init__(self) -> None:
        super().__init__('state_talker')
        declare(self, 'count', 10, 'messages', 'the messages to publish once a subscriber is matched (0: forever)',
                0, 1_000_000)
        declare(self, 'rate_hz', 100.0, 'Hz', 'the publishing rate', 0.1, 10000.0)
        declare(self, 'n_joints', 2, 'joints', 'the length of the joint arrays', 1, 64)
        self._count = self.get_parameter('count').value
        self._n = self.get_parameter('n_joints').value
        self._sent = 0
        self.publisher: Publisher[Any] = self.create_publisher(message_class(STATE), STATE.name, GRAPH_QOS)
        period = 1.0 / self.get_parameter('rate_hz').value
        self._timer = self.create_timer(period, self._on_timer)

    @property
    def finished(self) -> bool:
        return self._count > 0 and self._sent >= self._count

    def _on_timer(self) -> None:
        # Publishing before discovery matched a subscriber would lose messages.
        if self.publisher.get_subscription_count() == 0 or self.finished:
            return
        msg = message_class(STATE)()
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.step = self._sent
        msg.q = [0.001 * self._sent] * self._n
        msg.dq = [0.0] * self._n
        msg.ddq = [0.0] * self._n
        msg.tau = [0.0] * self._n
        self.publisher.publish(msg)
        self._sent += 1


def main(args: list[str] | None = None) -> int:
    rclpy.init(args=args)
    node = StateTalker()
    try:
        if not spin_until_shutdown([node], done=lambda: node.finished):
            # Let the reliable writer deliver what is still queued before exiting.
            node.publisher.wait_for_all_acked(Duration(seconds=2.0))
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
