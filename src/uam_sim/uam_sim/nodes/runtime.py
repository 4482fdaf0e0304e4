"""What every node of the graph shares: the QoS of its topics and its spin loop."""

from __future__ import annotations

import dataclasses
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import rclpy
from rclpy.clock import Clock, ClockType
from rclpy.duration import Duration
from rclpy.executors import ExternalShutdownException
from rclpy.experimental import EventsExecutor
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.node import Node
from rclpy.publisher import Publisher
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from uam_sim.graph import ENDPOINTS
from uam_sim.nodes.parameters import declare
from uam_sim.nodes.step_inputs import LockStepError
from uam_sim.params import ParameterError
from uam_sim.topics import QOS_DEPTH, Topic, subscribers_parameter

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
# SingleThreadedExecutor does (bench/round_trip.py; docs/performance.md, "The graph").
SPIN_TIMEOUT_S = 0.1
# [s] steady time between looks at whether a node is done. A look waits its turn behind the
# messages queued before it: what must end a spin at once raises in its callback instead.
DONE_POLL_S = 0.02
ACKED_TIMEOUT_S = 5.0   # [s] a process that ended by itself waits this long at most for all its messages' acks


UNKNOWN_NODE = '_NODE_NAME_UNKNOWN_'   # what the graph says of an endpoint whose node is not discovered yet
MATCH_POLL_S = 0.01     # [s] steady time between checks of the matched subscribers
MATCH_LOG_S = 5.0       # [s] between log lines naming what a node still waits for


def declare_subscriber_counts(node: Node, topics: tuple[Topic, ...]) -> dict[Topic, int]:
    """For each topic `node` publishes, the parameter of how many subscribers to wait for: by
    default the graph's (uam_sim.graph.ENDPOINTS); fewer for a graph without some of its nodes."""
    counts = {}
    for topic in topics:
        name = subscribers_parameter(topic)
        listeners = ENDPOINTS[topic][1]
        counts[topic] = declare(node, name, len(listeners), 'subscribers',
                                f'the subscribers of {topic.name} matched before its first message '
                                f'({", ".join(listeners)})', 0, 100)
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


def spin_until_shutdown(nodes: Sequence[Node], done: Callable[[], bool] = lambda: False) -> bool:
    """Spin `nodes` in one executor until `done()` is true or the process is asked to stop.

    Returns True when it stopped because of a shutdown (SIGINT, SIGTERM), False
    when `done()` became true.
    """
    executor = EventsExecutor()
    for node in nodes:
        executor.add_node(node)
    finished = executor.create_future()

    def look() -> None:
        if done() and not finished.done():
            finished.set_result(True)

    # The executor dispatches in its own loop, not returning to Python after each event (which
    # costs CPU on every step: docs/performance.md, "The graph").
    timer = None
    try:
        timer = nodes[0].create_timer(DONE_POLL_S, look, clock=Clock(clock_type=ClockType.STEADY_TIME))
        while not finished.done():
            if not rclpy.ok():
                return True
            executor.spin_until_future_complete(finished, timeout_sec=SPIN_TIMEOUT_S)
    except (KeyboardInterrupt, ExternalShutdownException):
        return True
    except _rclpy.RCLError:
        # A signal can shut the context down between rclpy.ok() and the wait, or before the timer.
        if rclpy.ok():
            raise
        return True
    finally:
        if timer is not None:
            nodes[0].destroy_timer(timer)
        for node in nodes:
            executor.remove_node(node)
    return False


@dataclasses.dataclass(frozen=True)
class NodeMain:
    """How a process runs one of the graph's nodes: its name, how it is built, when it is done
    (None: it runs until it is stopped), whether its being done ends its process whatever the
    others' state (the plant's: its end, or its failure, ends the run) and the exit code it ends
    with (None: 0)."""

    name: str
    make: Callable[[], Node]
    done: Callable[[Any], bool] | None = None
    finish: Callable[[Any, bool], int] | None = None
    ends_process: bool = False


def _process_over(ending: Sequence[tuple[Callable[[Any], bool], Node, bool]]) -> bool:
    """Whether a process is done: every node of `ending` (done predicate, node, whether its end ends
    the process) that can be done is, or one whose end ends the process is. Asked after every
    callback: each predicate once, nothing allocated."""
    every = bool(ending)
    for done, node, decides in ending:
        if done(node):
            if decides:
                return True
        else:
            every = False
    return every


def run_nodes(mains: Sequence[NodeMain]) -> int:
    """main() of a process of one or several nodes: build them in order, spin them in one executor
    until every node that can be done is, or one whose end ends the process is (none can: until a
    shutdown signal), then each `finish` gives an exit code, the first that is not 0 is the process's.

    A process that ended by itself first waits until its messages are acknowledged (at most
    ACKED_TIMEOUT_S), so that the recorder in another process has them all. A bad parameter
    exits 2 with the message naming it, a message the lock-step does not allow exits 1 naming
    it. The nodes are destroyed whatever happens.
    """
    rclpy.init()
    nodes: list[Node] = []
    try:
        for main in mains:
            nodes.append(main.make())
    except ParameterError as error:
        print(f'{main.name}: invalid parameter: {error}', file=sys.stderr)
        _destroy(nodes)
        return 2
    except KeyboardInterrupt:   # SIGINT while a node was being built (loading its kernels): nothing ran yet
        _destroy(nodes)
        return 0
    except Exception:
        # SIGTERM while a node was being built: rclpy's handler shut the context down, so its calls
        # fail from then on; a clean stop as well. Any other failure is the node's own.
        if rclpy.ok():
            raise
        _destroy(nodes)
        return 0
    ending = [(main.done, node, main.ends_process) for main, node in zip(mains, nodes, strict=True) if main.done]
    try:
        interrupted = spin_until_shutdown(nodes, done=lambda: _process_over(ending))
        if not interrupted:
            deadline = time.monotonic() + ACKED_TIMEOUT_S
            for node in nodes:
                for publisher in node.publishers:
                    publisher.wait_for_all_acked(Duration(seconds=max(0.0, deadline - time.monotonic())))
        codes = [main.finish(node, interrupted) if main.finish else 0 for main, node in zip(mains, nodes, strict=True)]
        return next((code for code in codes if code), 0)
    except LockStepError as error:
        print(str(error), file=sys.stderr)
        return 1
    finally:
        _destroy(nodes)


def _destroy(nodes: Sequence[Node]) -> None:
    for node in nodes:
        node.destroy_node()
    rclpy.try_shutdown()
