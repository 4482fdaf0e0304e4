"""Benchmark of one message round trip between two rclpy processes, the unit of the
lock-step graph's cost (a step is three sequential hops).

Run: tools/in-env python bench/round_trip.py [--count N] [--qos graph|volatile] [--executor single|events]
Prints the median and 90th percentile round trip; nothing is asserted.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time

import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy

from uam_bringup.running.domain_id import reserved_domain_id
from uam_interfaces.msg import ThrustCommand
from uam_sim.nodes.runtime import GRAPH_QOS

VOLATILE = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1000, reliability=ReliabilityPolicy.RELIABLE)


def make_executor(kind: str):
    if kind == 'events':
        from rclpy.experimental import EventsExecutor
        return EventsExecutor()
    return SingleThreadedExecutor()


def pong(qos, executor_kind: str, count: int) -> None:
    rclpy.init()
    node = Node('pong')
    publisher = node.create_publisher(ThrustCommand, '/bench/pong', qos)
    node.create_subscription(ThrustCommand, '/bench/ping', publisher.publish, qos)
    executor = make_executor(executor_kind)
    executor.add_node(node)
    deadline = time.monotonic() + 120
    while rclpy.ok() and time.monotonic() < deadline and publisher.get_subscription_count() >= 0:
        executor.spin_once(timeout_sec=0.1)
    rclpy.try_shutdown()


def ping(qos, executor_kind: str, count: int) -> list[float]:
    rclpy.init()
    node = Node('ping')
    publisher = node.create_publisher(ThrustCommand, '/bench/ping', qos)
    received = []
    node.create_subscription(ThrustCommand, '/bench/pong', lambda m: received.append(time.perf_counter()), qos)
    executor = make_executor(executor_kind)
    executor.add_node(node)
    while publisher.get_subscription_count() == 0 or node.count_publishers('/bench/pong') == 0:
        executor.spin_once(timeout_sec=0.1)
    time.sleep(0.5)
    samples = []
    for i in range(count):
        sent = time.perf_counter()
        before = len(received)
        publisher.publish(ThrustCommand(actuation=[float(i), 0.0]))
        while len(received) == before:
            executor.spin_once(timeout_sec=1.0)
        samples.append(received[-1] - sent)
    rclpy.try_shutdown()
    return samples


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--count', type=int, default=2000)
    parser.add_argument('--qos', choices=('graph', 'volatile'), default='graph')
    parser.add_argument('--executor', choices=('single', 'events'), default='single')
    parser.add_argument('--pong', action='store_true', help=argparse.SUPPRESS)
    args = parser.parse_args()
    qos = GRAPH_QOS if args.qos == 'graph' else VOLATILE
    if args.pong:
        pong(qos, args.executor, args.count)
        return
    with reserved_domain_id() as reservation:
        env = dict(os.environ, ROS_DOMAIN_ID=str(reservation.domain_id))
        env.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
        os.environ.update(env)
        other = subprocess.Popen([sys.executable, __file__, '--pong', '--qos', args.qos, '--executor', args.executor],
                                 env=env)
        try:
            samples = ping(qos, args.executor, args.count)
        finally:
            other.terminate()
            other.wait(timeout=10)
    samples.sort()
    mode = os.environ.get('RMW_FASTRTPS_PUBLICATION_MODE', 'default')
    print(f'round trip ({args.qos} QoS, {args.executor} executor, publication mode {mode}, {args.count} trips): '
          f'median {statistics.median(samples) * 1e3:.3f} ms, p90 {samples[int(0.9 * len(samples))] * 1e3:.3f} ms')


if __name__ == '__main__':
    main()
