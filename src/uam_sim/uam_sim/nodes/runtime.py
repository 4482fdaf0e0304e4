"""What every node of the graph shares: the QoS of its topics and its spin loop."""

from __future__ import annotations

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy

# Reliable, keep-last with room for a full second at 1 kHz: a subscriber that
# falls behind by less than that loses nothing (docs/architecture.md).
GRAPH_QOS = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=1000,
    reliability=ReliabilityPolicy.RELIABLE,
)

# In the PyPI wheels a wait without a deadline busy-loops and ignores SIGTERM,
# so the loop always waits with a finite timeout and rechecks rclpy.ok().
SPIN_TIMEOUT_S = 0.1


def spin_until_shutdown(node: Node, done=lambda: False) -> bool:
    """Spin `node` until `done()` is true or the process is asked to stop.

    Returns True when it stopped because of a shutdown (SIGINT, SIGTERM), False
    when `done()` became true.
    """
    try:
        while not done():
            if not rclpy.ok():
                return True
            rclpy.spin_once(node, timeout_sec=SPIN_TIMEOUT_S)
    except (KeyboardInterrupt, ExternalShutdownException):
        return True
    except _rclpy.RCLError:
        # A signal can shut the context down between rclpy.ok() and the wait.
        if rclpy.ok():
            raise
        return True
    return False
