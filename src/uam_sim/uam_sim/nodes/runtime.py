"""What every node of the graph shares: the QoS of its topics and its spin loop."""

from __future__ import annotations

import sys
import time
from collections.abc import Callable, Mapping

import rclpy
from rcl_interfaces.msg import IntegerRange, ParameterDescriptor
from rclpy.clock import Clock, ClockType
from rclpy.executors import ExternalShutdownException
from rclpy.experimental import EventsExecutor
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.node import Node
from rclpy.publisher import Publisher
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from uam_sim.nodes.step_inputs import LockStepError
from uam_sim.params import ParameterError
from uam_sim.topics import ENDPOINTS, QOS_DEPTH, Topic, subscribers_parameter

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
# [s] steady time between looks at whether a node is done. A look waits its turn behind the
# messages queued before it: what must end a spin at once raises in its callback instead.
DONE_POLL_S = 0.02


UNKNOWN_NODE = '_NODE_NAME_UNKNOWN_'   # what the graph says of an endpoint whose node is not discovered yet
MATCH_POLL_S = 0.01     # [s] steady time between checks of the matched subscribers
MATCH_LOG_S = 5.0       # [s] between log lines naming what a node still waits for


def declare_subscriber_counts(node: Node, topics: tuple[Topic, ...]) -> dict[Topic, int]:
    """For each topic `node` publishes, the parameter of how many subscribers to wait for: by
    default the graph's (uam_sim.topics.ENDPOINTS); fewer for a graph without some of its nodes."""
    counts = {}
    for topic in topics:
        name = subscribers_parameter(topic)
        listeners = ENDPOINTS[topic][1]
        node.declare_parameter(name, len(listeners), ParameterDescriptor(
            description=f'subscribers of {topic.name} matched before its first message ({", ".join(listeners)})',
            integer_range=[IntegerRange(from_value=0, to_value=100, step=1)]))
        counts[topic] = node.get_parameter(name).value
    return counts


def unmatched(publishers: Mapping[Topic, Publisher], counts: Mapping[Topic, int]) -> list[str]:
    """The publishers with fewer matched subscribers than `counts` asks, in words."""
    return [f'{publishers[topic].topic_name} has {publishers[topic].get_subscription_count()} of {count} subscribers'
            for topic, count in counts.items() if publishers[topic].get_subscription_count() < count]


def unpublished(node: Node, topics: tuple[Topic, ...]) -> list[str]:
    """The topics no publisher of which `node` has discovered yet, in words."""
    names = [node.resolve_topic_name(topic.name) for topic in topics]
    return [f'{name} has no publisher yet' for name in names if node.count_publishers(name) == 0]


def subscribe_when_matched(node: Node, publishers: Mapping[Topic, Publisher], counts: Mapping[Topic, int],
                           inputs: tuple[Topic, ...], subscribe: Callable[[], None]) -> None:
    """Call `subscribe()` once every publisher has its subscribers matched and a publisher of
    every input is known.

    A node creates the subscriptions that trigger its messages only then, so each of its
    messages goes out to readers already matched; and each of its readers, created when its
    writer is known, matches it at once, before the writer matches the reader
    (docs/architecture.md, "Start-up"). On a steady-clock timer: simulated time does not run
    before the plant starts.
    """
    started = last_log = time.monotonic()

    def check() -> None:
        nonlocal last_log
        missing = unmatched(publishers, counts) + unpublished(node, inputs)
        if not missing:
            node.destroy_timer(timer)
            subscribe()
        elif time.monotonic() - last_log > MATCH_LOG_S:
            last_log = time.monotonic()
            node.get_logger().warning(f'waiting {last_log - started:.0f} s: {"; ".join(missing)}')

    timer = node.create_timer(MATCH_POLL_S, check, clock=Clock(clock_type=ClockType.STEADY_TIME))


def foreign_publishers(node: Node, topics: tuple[Topic, ...]) -> list[str]:
    """Publishers of `topics` other than the graph's own (ENDPOINTS, in `node`'s namespace), in
    words. The graph knows its nodes by name; a process that takes a node's name is not caught
    here, only by the lock-step checks (docs/architecture.md, "Trust")."""
    found = []
    for topic in topics:
        name = node.resolve_topic_name(topic.name)
        for info in node.get_publishers_info_by_topic(name):
            if info.node_name == UNKNOWN_NODE:
                continue   # an endpoint seen before its node's name: judged at the next look
            if info.node_name != ENDPOINTS[topic][0] or info.node_namespace != node.get_namespace():
                gid = bytes(info.endpoint_gid).hex()
                found.append(f'{name} has a publisher that is not the graph\'s: node '
                             f'{info.node_namespace.rstrip("/")}/{info.node_name} (GID {gid})')
    return found


def spin_until_shutdown(node: Node, done=lambda: False) -> bool:
    """Spin `node` until `done()` is true or the process is asked to stop.

    Returns True when it stopped because of a shutdown (SIGINT, SIGTERM), False
    when `done()` became true.
    """
    executor = EventsExecutor()
    executor.add_node(node)
    finished = executor.create_future()

    def look() -> None:
        if done() and not finished.done():
            finished.set_result(True)

    # The executor dispatches in its own loop, not returning to Python after each event (that
    # cost ~160 µs of CPU per step, docs/architecture.md "Executors and cost").
    timer = node.create_timer(DONE_POLL_S, look, clock=Clock(clock_type=ClockType.STEADY_TIME))
    try:
        while not finished.done():
            if not rclpy.ok():
                return True
            executor.spin_until_future_complete(finished, timeout_sec=SPIN_TIMEOUT_S)
    except (KeyboardInterrupt, ExternalShutdownException):
        return True
    except _rclpy.RCLError:
        # A signal can shut the context down between rclpy.ok() and the wait.
        if rclpy.ok():
            raise
        return True
    finally:
        node.destroy_timer(timer)
        executor.remove_node(node)
    return False


def run_node(make_node: Callable[[], Node], name: str, done: Callable[[Node], bool] | None = None,
             finish: Callable[[Node, bool], int] | None = None) -> int:
    """main() of a node: build it, spin until `done(node)` or a shutdown signal, then
    `finish(node, interrupted)` gives the exit code (0 without one). A bad parameter
    exits 2 with the message naming it, a message the lock-step does not allow exits 1
    naming it. The node is destroyed whatever happens.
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
    except LockStepError as error:
        node.get_logger().fatal(str(error))
        print(f'{name}: {error}', file=sys.stderr)
        return 1
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
