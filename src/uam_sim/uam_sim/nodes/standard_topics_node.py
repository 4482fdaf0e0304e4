"""The standard_topics node: the run's standard ROS 2 messages, live (`uam run --standard`).

It watches the lock-step without taking part in it: from each step's state, reference, thrust
and disturbance it publishes joint_states, uam/ee_pose, uam/ee_pose_reference, uam/ee_error (the
true end-effector error) and uam/ee_wrench stamped with the step (uam_sim.recording.standard,
the builder `uam export` uses, so the bytes are those of an export). Nothing waits for its
output; the publishers of its inputs wait for its subscriptions at start-up
(uam_sim.topics.ENDPOINTS, OBSERVER), and it subscribes once the recorder has its outputs
matched. Where tf2_msgs is installed (a full ROS 2 install; it has no wheel on PyPI) it also
publishes /tf at TF_RATE, for RViz and robot-state tools; not recorded, and not exercised by the
tests here.
"""

from __future__ import annotations

import sys
from typing import Any

from rclpy.node import Node
from rclpy.publisher import Publisher

from uam_sim import topics as contract
from uam_sim.cdr import stamp_ns
from uam_sim.graph import OBSERVER
from uam_sim.nodes.messages import message_class, topic_codec
from uam_sim.nodes.parameters import declare_dt, declare_section, read_section
from uam_sim.nodes.runtime import GRAPH_QOS, NodeMain, declare_subscriber_counts, run_nodes, subscribe_when_matched
from uam_sim.nodes.stamps import dt_nanoseconds
from uam_sim.nodes.step_inputs import check_next
from uam_sim.params import UamParams
from uam_sim.recording.bag import message_dir, project_typestore
from uam_sim.recording.standard import StandardMessages, StepValues

TF_RATE = 100.0    # [Hz]


class StandardTopicsNode(Node):

    def __init__(self) -> None:
        super().__init__(OBSERVER.name)
        self.dt_ns = dt_nanoseconds(declare_dt(self, 'the simulation step'))
        declare_section(self, UamParams, 'plant')
        self.build = StandardMessages(project_typestore(message_dir()), read_section(self, UamParams, 'plant'))
        self.publishers_: dict[contract.Topic, Publisher[Any]] = {
            topic: self.create_publisher(message_class(topic), topic.name, GRAPH_QOS)
            for topic in contract.STANDARD_STEPPED}
        counts = declare_subscriber_counts(self, contract.STANDARD_STEPPED)
        self.tf: Publisher[Any] | None
        try:
            self.tf = self.create_publisher(message_class(contract.TF), contract.TF.name, GRAPH_QOS)
        except ImportError:
            self.tf = None
        self.tf_every = max(1, round(1e9 / (TF_RATE * self.dt_ns)))
        self._pending: dict[int, dict[contract.Topic, bytes]] = {}
        self._next = 0
        self._next_of = dict.fromkeys(contract.OBSERVED, 0)   # the step due on each input
        subscribe_when_matched(self, self.publishers_, counts, contract.OBSERVED, self._subscribe)

    def _subscribe(self) -> None:
        for topic in contract.OBSERVED:
            self.create_subscription(message_class(topic), topic.name,
                                     lambda data, topic=topic: self._on_input(topic, data), GRAPH_QOS, raw=True)

    def _on_input(self, topic: contract.Topic, data: bytes) -> None:
        """Collect by step (the inputs of a step come from three nodes, in any order); publish each
        step once it is whole, in step order. A lost input ends the node: it would wait for it forever."""
        step = stamp_ns(data) // self.dt_ns
        check_next(self.get_name(), topic, step, self._next_of[topic], 'its topics hold every step before')
        self._next_of[topic] = step + 1
        self._pending.setdefault(step, {})[topic] = data
        while len(self._pending.get(self._next, ())) == len(contract.OBSERVED):
            self._publish(self._next, self._pending.pop(self._next))
            self._next += 1

    def _publish(self, step: int, raw: dict[contract.Topic, bytes]) -> None:
        state, reference, thrust, disturbance = (topic_codec(topic).decode(raw[topic]) for topic in contract.OBSERVED)
        values = StepValues(state['base_pose'], state['base_twist'], state['q'], state['dq'], state['tau'],
                            state['ee_position'], reference['position'], disturbance['ee_force'], thrust['actuation'],
                            disturbance['wind_force'])
        for topic, data in self.build.step(step * self.dt_ns, values):
            self.publishers_[topic].publish(data)
        if self.tf is not None and step % self.tf_every == 0:
            self.tf.publish(self.build.tf(step * self.dt_ns, state['base_pose'], state['q']))


MAIN = NodeMain(OBSERVER.name, StandardTopicsNode)


def main() -> int:
    return run_nodes((MAIN,))


if __name__ == '__main__':
    sys.exit(main())
