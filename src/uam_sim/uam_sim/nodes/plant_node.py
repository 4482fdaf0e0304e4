"""The plant node: owns simulated time and steps the plant in lock-step.

Step k: publish the state, /clock = k dt and the disturbance stamped k dt; then
wait until the thrust and joint commands stamped k dt have arrived,
integrate to k+1 and publish again; after the last state, end once its commands
have arrived (they are not applied), so that every node has answered it. Nothing depends on arrival order or timing, so
a run gives the same numbers however the processes are scheduled. A steady-clock
watchdog ends the run, naming the missing topic, when the commands of a step do
not come within `command_timeout_s`. The simulation decides where the run ends (uam_sim.termination):
the state that ends it, its last or the one where it failed, goes out with a RunEnd on uam/run_end,
is answered like any other, and the process exits with the status's exit code. Impulses come from the parameters, and a
running simulation takes more on uam/impulse (uam_interfaces/ImpulseRequest); each one
taken is published on uam/impulse_applied as it acts, so the bag holds it.
Topics: uam_sim.topics; progress lines on stdout: uam_sim.progress.
"""

from __future__ import annotations

import sys
import time
from typing import TYPE_CHECKING, Any

from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.publisher import Publisher

from uam_sim import progress, topics as contract
from uam_sim.disturbances.impulse import Impulse, check_duration, in_world
from uam_sim.graph import PLANT
from uam_sim.models.planar.urdf import WORLD
from uam_sim.nodes.initial import declare_initial, read_initial
from uam_sim.nodes.messages import fill, message_class, topic_codec
from uam_sim.nodes.parameters import (
    SEED_RANGE,
    array_value,
    declare,
    declare_array,
    declare_dt,
    declare_section,
    read_section,
)
from uam_sim.nodes.runtime import (
    DESCRIPTION_QOS,
    GRAPH_QOS,
    NodeMain,
    declare_subscriber_counts,
    foreign_publishers,
    run_nodes,
    unmatched,
)
from uam_sim.nodes.stamps import dt_nanoseconds, header_fields, stamp, time_fields
from uam_sim.nodes.step_inputs import StepInputs
from uam_sim.parameter_docs import SECTION_DOCS
from uam_sim.params import COMMAND_TIMEOUT_RANGE, MAX_STEPS, ParameterError, WindParams, allowed_range
from uam_sim.simulation import PlantSample, PlantSimulation
from uam_sim.termination import ExitStatus

if TYPE_CHECKING:
    from uam_interfaces.msg import ImpulseRequest

IMPULSE_NUMBERS = tuple(name for name in contract.IMPULSE_APPLIED.fields if name != 'profile')
PROGRESS_EVERY = 250   # steps between progress events on stdout
FOREIGN_CHECK_S = 0.5  # [s] wall time between looks for publishers that are not the graph's
OUTPUTS = PLANT.outputs
EVENT_OUTPUTS = (contract.IMPULSE_APPLIED, contract.RUN_END)
MAX_PENDING_IMPULSES = 100   # impulses acting or due at once; a live request past it is refused


class PlantNode(Node):

    def __init__(self) -> None:
        super().__init__(PLANT.name)
        self.dt = declare_dt(self, 'the integration step')
        declare(self, 'steps', 8000, 'steps', 'the steps to simulate; the last state published is step `steps`',
                1, MAX_STEPS)
        declare(self, 'wind_seed', 0, 'seed', 'the seed of the gust phases', *SEED_RANGE)
        for name in contract.IMPULSE_APPLIED.fields:   # the ranges of Impulse's checks, for each entry
            key = f'impulses.{name}'
            unit, meaning = SECTION_DOCS[key]
            declare_array(self, key, Parameter.Type.STRING_ARRAY if name == 'profile' else Parameter.Type.DOUBLE_ARRAY,
                          meaning, unit, allowed_range(Impulse, 'impulse', f'impulse.{name}', getattr(Impulse(), name)))
        declare(self, 'command_timeout_s', 10.0, 's', 'the wall time to wait for the commands of a step before failing',
                *COMMAND_TIMEOUT_RANGE)
        declare(self, 'startup_timeout_s', 60.0, 's', 'the wall time to wait for the graph to connect', 0.1, 3600.0)
        declare_initial(self)
        declare_section(self, WindParams, 'wind')

        params, _, initial = read_initial(self)
        wind = read_section(self, WindParams, 'wind')
        self.dt_ns = dt_nanoseconds(self.dt)
        self.steps = self.get_parameter('steps').value
        self.command_timeout = self.get_parameter('command_timeout_s').value
        self.startup_timeout = self.get_parameter('startup_timeout_s').value
        self.subscribers = declare_subscriber_counts(self, OUTPUTS)
        self.simulation = PlantSimulation(params, wind, self.get_parameter('wind_seed').value, self._impulses(),
                                          (initial.base_pose, initial.q), initial.actuation, self.dt,
                                          self.steps)

        self.publishers_: dict[contract.Topic, Publisher[Any]] = {
            topic: self.create_publisher(message_class(topic), topic.name, GRAPH_QOS) for topic in OUTPUTS}
        self.commands = StepInputs(self.get_name(), contract.PLANT_COMMANDS, self.dt_ns)
        self._command_subscriptions = {topic: self.create_subscription(
            message_class(topic), topic.name, lambda data, topic=topic: self._on_command(topic, data),
            GRAPH_QOS, raw=True) for topic in contract.PLANT_COMMANDS}
        self.create_subscription(message_class(contract.IMPULSE), contract.IMPULSE.name, self._on_impulse, GRAPH_QOS)
        self.event_publishers: dict[contract.Topic, Publisher[Any]] = {
            topic: self.create_publisher(message_class(topic), topic.name, GRAPH_QOS) for topic in EVENT_OUTPUTS}
        self.refusals: Publisher[Any] = self.create_publisher(
            message_class(contract.IMPULSE_REFUSED), contract.IMPULSE_REFUSED.name, GRAPH_QOS)
        self.description_publisher: Publisher[Any] = self.create_publisher(
            message_class(contract.ROBOT_DESCRIPTION), contract.ROBOT_DESCRIPTION.name, DESCRIPTION_QOS)
        self.description_publisher.publish(message_class(contract.ROBOT_DESCRIPTION)(data=self.simulation.plant.description(wind)))
        # After the endpoints, as in the CLIK node: discovery runs while the kernels load or compile.
        self._compile_kernels()
        self._waiting_since = self._checked_at = time.monotonic()
        self.started = False
        self.started_at = 0.0
        self.finished = False
        self.failure: str | None = None

    def _compile_kernels(self) -> None:
        """A throwaway step of the plant's own model (its arrays typed as in the run), so that its
        kernels are compiled (or loaded from numba's cache) before the graph connects, as in the
        CLIK node: with no cache yet (a fresh checkout) the compile would otherwise fall into the
        run's first steps, which the graph then waits for (docs/performance.md)."""
        sample = self.simulation.sample()   # observes the initial state: that kernel too
        self.simulation.plant.step(sample.state, sample.inputs, self.dt)

    def _impulses(self) -> tuple[Impulse, ...]:
        columns = {name: array_value(self, f'impulses.{name}') for name in IMPULSE_NUMBERS}
        count = len(columns['start'])
        for name, values in columns.items():
            if len(values) != count:
                raise ParameterError(f'impulses.{name}: expected {count} values (one per impulse), got {len(values)}')
        profiles = [p for p in array_value(self, 'impulses.profile') if p] or ['triangular'] * count
        if len(profiles) != count:
            raise ParameterError(f'impulses.profile: expected {count} values, got {len(profiles)}')
        return tuple(check_duration(f'impulses[{i}]', Impulse(**{name: columns[name][i] for name in IMPULSE_NUMBERS},
                                                              profile=profiles[i]), self.dt)
                     for i in range(count))

    def unconnected(self) -> list[str]:
        """What the graph still lacks before step 0, in words: subscribers of the plant's topics,
        and a matched publisher of each command (docs/architecture.md, "Start-up")."""
        return unmatched(self.publishers_, self.subscribers) + [
            f'{subscription.topic_name} has no publisher' for subscription in self._command_subscriptions.values()
            if subscription.get_publisher_count() == 0]

    def start(self) -> None:
        self.started = True
        self._publish(self.simulation.sample())

    def _publish(self, sample: PlantSample) -> None:
        # The state first: the sensor and the PID wait for it; clock and disturbance are
        # for the time sources and the recorder, off the step's critical path.
        header = header_fields(sample.step, self.dt_ns)
        for topic, fields in (
                (contract.STATE, {**header, 'step': sample.step, **contract.values(
                    contract.STATE, sample.state, sample.inputs, sample.observation, sample)}),
                (contract.CLOCK, time_fields(sample.step, self.dt_ns, 'clock')),
                (contract.DISTURBANCE, {**header, **contract.values(contract.DISTURBANCE, sample.disturbance)})):
            self.publishers_[topic].publish(topic_codec(topic).encode(fields))
        self._waiting_since = time.monotonic()

    def _on_command(self, topic: contract.Topic, data: bytes) -> None:
        self.commands.add(topic, data)
        self._advance_if_ready()

    def _on_impulse(self, message: ImpulseRequest) -> None:
        start = max(message.start, self.simulation.time + self.dt)
        end = self.steps * self.dt
        try:
            if start >= end:
                raise ParameterError(f'start {start:g} s is not before the end of the run ({end:g} s)')
            if len(self.simulation.impulses) >= MAX_PENDING_IMPULSES:
                raise ParameterError(f'{MAX_PENDING_IMPULSES} impulses are acting or due already, the most '
                                     'a run holds at once; send it once one has finished')
            impulse = check_duration('impulse', Impulse(start, message.duration, message.peak, message.direction,
                                                        message.profile or 'triangular', message.heading), self.dt)
            in_world('impulse', impulse, self.simulation.axes)
        except ParameterError as error:
            self._refuse(str(error))
            return
        self.simulation.impulses = self.simulation.impulses + (impulse,)
        self._publish_event(contract.IMPULSE_APPLIED, impulse)
        self.get_logger().info(f'impulse added at step {self.simulation.step}: {impulse}')

    def _refuse(self, reason: str) -> None:
        """A live impulse request refused: in the node's log, on stderr, as a status line the launcher
        repeats on the console of `uam run`, and on uam/impulse_refused for the live view's clients."""
        refused = progress.Refused(self.simulation.step, f'{contract.IMPULSE.name} refused: {reason}')
        self.get_logger().error(refused.reason)
        print(f'plant: {refused.line()}', file=sys.stderr, flush=True)
        print(progress.format_event(refused), flush=True)
        self.refusals.publish(message_class(contract.IMPULSE_REFUSED)(data=refused.line()))

    def _publish_event(self, topic: contract.Topic, source: object) -> None:
        """An event message of `topic` from the attributes of `source`, stamped with the current step."""
        message = fill(message_class(topic)(), contract.values(topic, source))
        message.header.stamp, message.header.frame_id = stamp(self.simulation.step, self.dt_ns), WORLD
        self.event_publishers[topic].publish(message)

    def _advance_if_ready(self) -> None:
        if not self.started or self.finished:
            return
        commands = self.commands.take()
        if commands is None:
            return
        if self.simulation.end is not None:
            # The last state answered: the sensor, the PID and the CLIK have published their last
            # messages, which must happen before the plant's process ends if they share it.
            self.finished = True
            return
        thrust, joint = (topic_codec(topic).decode(message)
                         for topic, message in zip(contract.PLANT_COMMANDS, commands, strict=True))
        self.simulation.advance(thrust['actuation'], joint['ddq'])
        sample = self.simulation.sample()
        self._publish(sample)
        if sample.step % PROGRESS_EVERY == 0:
            print(progress.format_event(progress.Progress(sample.step, self.steps)), flush=True)
        end = self.simulation.end
        if end is not None:
            self._publish_event(contract.RUN_END, end)
            print(progress.format_event(progress.Ended(end.status, end.step, time.monotonic() - self.started_at,
                                                       end.reason)), flush=True)

    def poll(self) -> bool:
        """True once the run is over (finished, failed, or a watchdog fired)."""
        if self.finished or self.failure:
            return True
        if time.monotonic() - self._checked_at > FOREIGN_CHECK_S:
            self._checked_at = time.monotonic()
            foreign = foreign_publishers(self, contract.STEPPED)
            if foreign:
                self.failure = '; '.join(foreign)
                return True
        waited = time.monotonic() - self._waiting_since
        if not self.started:
            unconnected = self.unconnected()
            if not unconnected:
                print(progress.format_event(progress.Connected()), flush=True)
                self.started_at = time.monotonic()
                self.start()
            elif waited > self.startup_timeout:
                self.failure = f'graph not connected after {self.startup_timeout:g} s: {"; ".join(unconnected)}'
        elif waited > self.command_timeout:
            k = self.simulation.step
            missing = [self._command_subscriptions[topic].topic_name for topic in self.commands.missing()]
            self.failure = (f'no {" and no ".join(missing)} for step {k} (t = {k * self.dt:.3f} s) '
                            f'within {self.command_timeout:g} s')
        return bool(self.finished or self.failure)


def _finish(node: PlantNode, interrupted: bool) -> int:
    if node.failure:
        node.get_logger().fatal(node.failure)
        print(f'plant: {node.failure}', file=sys.stderr)
        return 1
    if interrupted and node.started and not node.finished:
        # Stopped between its first and its last step: the run is incomplete, whoever asked.
        print(f'plant: stopped by a signal at step {node.simulation.step} of {node.steps}', file=sys.stderr)
        return 1
    end = node.simulation.end
    if not interrupted and end is not None:
        log = node.get_logger().info if end.status is ExitStatus.COMPLETED else node.get_logger().error
        log(f'run {end.line()}')
        return end.status.exit_code
    return 0


MAIN = NodeMain(PLANT.name, PlantNode, done=PlantNode.poll, finish=_finish, ends_process=True)


def main() -> int:
    return run_nodes((MAIN,))


if __name__ == '__main__':
    sys.exit(main())
