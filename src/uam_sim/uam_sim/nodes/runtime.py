"""What every node of the graph shares: the QoS of its topics and its spin loop."""

from __future__ import annotations

import sys
from collections.abc import Callable

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.experimental import EventsExecutor
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from uam_sim.params import ParameterError
from uam_sim.topics import QOS_DEPTH

# Reliable, keep-last with room for a full second at 1 kHz: a subscriber that
# falls behind by less than that loses nothing. Transient local: a node that
# matches late still receives what was published before (docs/architecture.md).
GRAPH_QOS = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=QOS_DEPTH,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
)

# A latched message (robot_description): the last one, to every subscriber however late.
DESCRIPTION_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1, reliability=ReliabilityPolicy.RELIABLE,
                             durability=DurabilityPolicy.TRANSIENT_LOCAL)

# In the PyPI wheels a wait without a deadline busy-loops and ignores SIGTERM,
# so the loop always waits with a finite timeout and rechecks rclpy.ok(). The
# EventsExecutor dispatches without rebuilding a wait set per callback, which the
# SingleThreadedExecutor does at ~0.4 ms a call (bench/round_trip.py, docs/architecture.md).
SPIN_TIMEOUT_S = 0.1


def spin_until_shutdown(node: Node, done=lambda: False) -> bool:
    """Spin `node` until `done()` is true or the process is asked to stop.

    Returns True when it stopped because of a shutdown (SIGINT, SIGTERM), False
    when `done()` became true.
    """
    executor = EventsExecutor()
    executor.add_node(node)
    try:
        while not done():
            if not rclpy.ok():
                return True
            executor.spin_once(timeout_sec=SPIN_TIMEOUT_S)
    except (KeyboardInterrupt, ExternalShutdownException):
        return True
    except _rclpy.RCLError:
        # A signal can shut the context down between rclpy.ok() and the wait.
        if rclpy.ok():
            raise
        return True
    finally:
        executor.remove_node(node)
    return False


def run_node(make_node: Callable[[], Node], name: str, done: Callable[[Node], bool] | None = None,
             finish: Callable[[Node, bool], int] | None = None) -> int:
    """main() of a node: build it, spin until `done(node)` or a shutdown signal, then
    `finish(node, interrupted)` gives the exit code (0 without one). A bad parameter
    exits 2 with the message naming it. The node is destroyed whatever happens.
    """
    rclpy.init()
    try:
        node = make_node()
    except ParameterError as error:
        print(f'{name}: invalid parameter: {error}', file=sys.stderr)
        rclpy.try_shutdown()
        return 2
    try:
        interrupted = spin_until_shutdown(node, done=(lambda: done(node)) if done else (lambda: False))
        return finish(node, interrupted) if finish else 0
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
