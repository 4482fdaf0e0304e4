"""The recorder node: every topic of the graph, /clock included, into bags/<run>/.

Raw subscriptions hand over the serialized bytes, which go to the bag as they
are (no deserialization). The bag timestamp of a message is its own stamp. The
recorder checks that the stamps of every lock-stepped topic advance one step at a time
and stops at the first gap, saying what was lost: it never goes on past a hole. Events
(impulse requests, impulses applied, the run's end) are recorded as they come. It stops by itself
once it holds the whole run: `steps` steps, or up to the step of the plant's RunEnd where the run
ended earlier (uam_sim.termination); or on SIGINT/SIGTERM; and always closes the bag.

With `live_port` > 0 it also serves what it records to Foxglove (uam_sim.recording.live): every
`live_every`-th step, the URDF it relays from robot_description, and impulse requests from the
viewer, which it publishes on uam/impulse.
"""

from __future__ import annotations

import dataclasses
import queue
import sys
from pathlib import Path
from typing import Any

from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.publisher import Publisher

from uam_sim import topics as contract
from uam_sim.cdr import stamp_ns
from uam_sim.graph import RECORDER
from uam_sim.nodes.messages import message_class, topic_codec
from uam_sim.nodes.parameters import declare, declare_dt, declare_section, read_section
from uam_sim.nodes.runtime import DESCRIPTION_QOS, GRAPH_QOS, MATCH_POLL_S, NodeMain, run_nodes
from uam_sim.nodes.stamps import dt_nanoseconds
from uam_sim.nodes.step_inputs import check_next
from uam_sim.params import MAX_STEPS, ParameterError, UamParams
from uam_sim.recording import live
from uam_sim.recording.bag import BagWriter, message_dir, project_typestore

LIVE_IMPULSE_POLL_S = 0.05   # [s] steady time between hand-overs of the viewer's impulse requests


@dataclasses.dataclass
class Channel:
    """A recorded topic: its name in the bag, and what of it is recorded so far."""

    topic: contract.Topic
    name: str             # resolved: a namespaced graph keeps its namespace
    stepped: bool         # one message per step, checked one step at a time
    count: int = 0
    next_step: int = 0    # of a stepped topic


class RecorderNode(Node):

    def __init__(self) -> None:
        super().__init__(RECORDER.name)
        declare(self, 'bag_path', '', 'path', 'the new rosbag2 directory to write')
        declare(self, 'steps', 0, 'steps', 'stop once the whole run of this many steps is recorded (0: until stopped)',
                0, MAX_STEPS)
        declare(self, 'run_info', '', 'YAML', 'the scenario, parameters and git revision, stored in the bag')
        path = self.get_parameter('bag_path').value
        if not path:
            raise ParameterError('bag_path: required (a directory that does not exist yet)')
        if Path(path).exists():
            raise ParameterError(f'bag_path: {path} exists already; a bag is never overwritten')
        self.steps = self.get_parameter('steps').value
        self.dt_ns = dt_nanoseconds(declare_dt(self, 'the simulation step'))
        run_info = self.get_parameter('run_info').value
        declare(self, 'standard', False, 'true/false',
                'also record the standard topics of the standard_topics node (uam run --standard)')
        standard = contract.STANDARD_STEPPED if self.get_parameter('standard').value else ()
        stepped = (*contract.LOCK_STEPPED, *standard)
        self.channels = [Channel(topic, self.resolve_topic_name(topic.name), topic in stepped)
                         for topic in (*contract.RECORDED, *standard)]
        self.bag = BagWriter(Path(path), {channel.name: channel.topic.msgtype for channel in self.channels},
                             project_typestore(message_dir()), {'run_info': run_info} if run_info else {})
        try:   # however the node's start ends, the bag it opened is closed (readable)
            if run_info:
                self.bag.write_run_info(run_info)
            self.last_step = self.steps   # the run's last step: `steps`, or where its RunEnd says it ended
            self.ended = False            # the RunEnd has arrived
            # The stepped topics not yet whole.
            self._unfinished = sum(channel.stepped for channel in self.channels)
            self.live = self._start_live(self.bag.typestore)
            # Subscribed last, once the bag is open. No publisher sends before these readers are
            # matched, and each stepped topic is subscribed once its publisher is known, so its reader
            # matches the writer at once (docs/architecture.md, "Start-up"). A run of N steps has N + 1
            # messages on every lock-stepped topic: every node answers every state.
            self._unsubscribed = [channel for channel in self.channels if channel.stepped]
            for channel in self.channels:
                if not channel.stepped:
                    self._subscribe(channel)
            self._subscriber = self.create_timer(MATCH_POLL_S, self._subscribe_known,
                                                 clock=Clock(clock_type=ClockType.STEADY_TIME))
        except BaseException:
            self.bag.close()
            raise
        self.get_logger().info(f'recording {len(self.channels)} topics into {path}')

    def _subscribe(self, channel: Channel) -> None:
        self.create_subscription(message_class(channel.topic), channel.topic.name,
                                 lambda data: self._on_message(channel, data), GRAPH_QOS, raw=True)

    def _subscribe_known(self) -> None:
        """Subscribe each stepped topic whose publisher has been discovered since the last look."""
        for channel in [channel for channel in self._unsubscribed if self.count_publishers(channel.name)]:
            self._subscribe(channel)
            self._unsubscribed.remove(channel)
        if not self._unsubscribed:
            self.destroy_timer(self._subscriber)

    def _start_live(self, store: Any) -> live.LiveView | None:
        declare(self, 'live_port', 0, 'port', 'serve the run to Foxglove on ws://127.0.0.1:PORT (0: no live view)',
                0, 65535)
        declare(self, 'live_every', 10, 'steps', 'the steps between the states the live view shows', 1, 100_000)
        port = self.get_parameter('live_port').value
        if not port:
            return None
        declare_section(self, UamParams, 'plant')     # the live view draws the plant's frames
        self._requests: queue.SimpleQueue[dict[str, Any]] = queue.SimpleQueue()
        self._impulses: Publisher[Any] = self.create_publisher(
            message_class(contract.IMPULSE), contract.IMPULSE.name, GRAPH_QOS)
        self.create_timer(LIVE_IMPULSE_POLL_S, self._publish_impulses, clock=Clock(clock_type=ClockType.STEADY_TIME))
        names = {channel.topic: channel.name for channel in self.channels}
        view = live.LiveView(port, store, names, read_section(self, UamParams, 'plant'),
                             self.get_parameter('live_every').value, self._requests.put)
        self.create_subscription(message_class(contract.ROBOT_DESCRIPTION), contract.ROBOT_DESCRIPTION.name,
                                 lambda message: view.set_description(message.data), DESCRIPTION_QOS)
        self.create_subscription(message_class(contract.IMPULSE_REFUSED), contract.IMPULSE_REFUSED.name,
                                 lambda message: view.refused(message.data), GRAPH_QOS)
        self.get_logger().info(f'live view for Foxglove on {live.address(view.port)}')
        return view

    def _publish_impulses(self) -> None:
        """The viewer's impulse requests, published from this node's thread (they arrive on the server's)."""
        while not self._requests.empty():
            fields = self._requests.get()
            try:
                message = message_class(contract.IMPULSE)(**fields)
            except (AttributeError, TypeError, AssertionError) as error:
                self.get_logger().warning(f'impulse request from the live view refused: {error}')
                continue
            self._impulses.publish(message)

    def _on_message(self, channel: Channel, data: bytes) -> None:
        stamp = stamp_ns(data)
        if channel.stepped:
            step = stamp // self.dt_ns
            # It never goes on with a hole.
            check_next(self.get_name(), channel.topic, step, channel.next_step, 'the bag holds everything before')
            channel.next_step = step + 1
        self.bag.write(channel.name, stamp, data)
        channel.count += 1
        if channel.stepped and channel.next_step == self.last_step + 1:
            self._unfinished -= 1
        elif channel.topic is contract.RUN_END:
            self._end_at(stamp // self.dt_ns)
        topic = channel.topic
        if self.live and topic in live.FORWARDED and self.live.due(stamp // self.dt_ns):
            self.live.forward(topic, stamp, data)
            if topic is contract.STATE:
                state = topic_codec(contract.STATE).decode(data)
                self.live.state(stamp, state['base_pose'], state['q'], state['ee_position'])
            elif topic is contract.EE_REFERENCE:
                self.live.reference(stamp, topic_codec(contract.EE_REFERENCE).decode(data)['position'])

    def _end_at(self, step: int) -> None:
        """The run ends at `step`: the stepped topics are whole once they hold steps 0 .. step."""
        self.last_step, self.ended = step, True
        self._unfinished = sum(channel.stepped and channel.next_step <= step for channel in self.channels)

    @property
    def complete(self) -> bool:
        return (self.steps > 0 or self.ended) and self._unfinished == 0

    def destroy_node(self) -> None:
        # However the node ends, the bag is closed: metadata.yaml and the MCAP summary written.
        self.bag.close()
        if self.live:
            self.live.close()
        summary = ', '.join(f'{channel.topic.name} {channel.count}' for channel in self.channels)
        self.get_logger().info(f'closed {self.bag.path}: {summary}')
        super().destroy_node()


MAIN = NodeMain(RECORDER.name, RecorderNode, done=lambda node: node.complete)


def main() -> int:
    return run_nodes((MAIN,))


if __name__ == '__main__':
    sys.exit(main())
