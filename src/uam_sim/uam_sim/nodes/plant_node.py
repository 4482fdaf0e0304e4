"""The plant node: owns simulated time and steps the plant in lock-step.

Step k: publish /clock = k dt, /uam/state and /uam/disturbance stamped k dt; then
wait until the /uam/thrust and /uam/joint_command stamped k dt have arrived,
integrate to k+1 and publish again. Nothing depends on arrival order or timing, so
a run gives the same numbers however the processes are scheduled. A steady-clock
watchdog ends the run, naming the missing topic, when the commands of a step do
not come within `command_timeout_s`. Impulses come from the parameters, and a
running simulation takes more on /uam/impulse (uam_interfaces/ImpulseRequest).
"""

from __future__ import annotations

import sys
import time

import numpy as np
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
from rclpy.duration import Duration
from rclpy.exceptions import ParameterUninitializedException
from rclpy.node import Node
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock

from uam_interfaces.msg import Disturbance, ImpulseRequest, JointCommand, ThrustCommand, UamState
from uam_sim.disturbances.impulse import Impulse
from uam_sim.model.initial_condition import solve_initial_condition
from uam_sim.model.plant import PlantState
from uam_sim.nodes.parameters import declare_section, read_section
from uam_sim.nodes.runtime import GRAPH_QOS, run_node
from uam_sim.nodes.stamps import dt_nanoseconds, stamp, step_of
from uam_sim.params import ParameterError, UamParams, WindParams
from uam_sim.simulation import PlantSample, PlantSimulation

IMPULSE_FIELDS = ('start', 'duration', 'peak', 'direction')
PROGRESS_EVERY = 250   # steps between progress lines on stdout


class PlantNode(Node):

    def __init__(self) -> None:
        super().__init__('plant')
        self.declare_parameter('dt', 1e-3, ParameterDescriptor(
            description='integration step [s]',
            floating_point_range=[FloatingPointRange(from_value=1e-6, to_value=0.1)]))
        self.declare_parameter('steps', 8000, ParameterDescriptor(
            description='steps to simulate; the last state published is step `steps`',
            integer_range=[IntegerRange(from_value=1, to_value=100_000_000, step=1)]))
        self.declare_parameter('wind_seed', 0, ParameterDescriptor(description='seed of the gust phases'))
        self.declare_parameter('initial.ee_start', [-0.12941, -0.49902], ParameterDescriptor(
            description='end-effector start [m]; the joints are solved for it (docs/controllers.md)'))
        self.declare_parameter('initial.base_pose', [0.0, 0.0, 0.0], ParameterDescriptor(
            description='base pose at t = 0: x [m], z [m], pitch [rad]'))
        # Declared by type, without a value: an empty list would be taken for a byte array.
        for name in IMPULSE_FIELDS:
            self.declare_parameter(f'impulses.{name}', Parameter.Type.DOUBLE_ARRAY, ParameterDescriptor(
                description=f'impulse {name}s, one per impulse (docs/model.md)'))
        self.declare_parameter('impulses.profile', Parameter.Type.STRING_ARRAY, ParameterDescriptor(
            description='impulse profiles: triangular | rectangular | half_sine (default triangular)'))
        self.declare_parameter('command_timeout_s', 10.0, ParameterDescriptor(
            description='wall time to wait for the commands of a step before failing [s]',
            floating_point_range=[FloatingPointRange(from_value=0.01, to_value=3600.0)]))
        self.declare_parameter('startup_timeout_s', 60.0, ParameterDescriptor(
            description='wall time to wait for the graph to connect [s]',
            floating_point_range=[FloatingPointRange(from_value=0.1, to_value=3600.0)]))
        self.declare_parameter('state_subscribers', 0, ParameterDescriptor(
            description='subscribers of /uam/state to wait for before step 0 (0: do not wait)',
            integer_range=[IntegerRange(from_value=0, to_value=100, step=1)]))
        declare_section(self, UamParams, 'plant')
        declare_section(self, WindParams, 'wind')

        params = read_section(self, UamParams, 'plant')
        wind = read_section(self, WindParams, 'wind')
        self.dt = self.get_parameter('dt').value
        self.dt_ns = dt_nanoseconds(self.dt)
        self.steps = self.get_parameter('steps').value
        self.command_timeout = self.get_parameter('command_timeout_s').value
        self.startup_timeout = self.get_parameter('startup_timeout_s').value
        self.state_subscribers = self.get_parameter('state_subscribers').value
        initial = solve_initial_condition(params, self.get_parameter('initial.ee_start').value,
                                          self.get_parameter('initial.base_pose').value)
        self.simulation = PlantSimulation(params, wind, self.get_parameter('wind_seed').value, self._impulses(),
                                          PlantState.at_rest(initial.base_pose, initial.q),
                                          (initial.u1, initial.u2), self.dt)

        self.clock_publisher = self.create_publisher(Clock, '/clock', GRAPH_QOS)
        self.state_publisher = self.create_publisher(UamState, '/uam/state', GRAPH_QOS)
        self.disturbance_publisher = self.create_publisher(Disturbance, '/uam/disturbance', GRAPH_QOS)
        self.create_subscription(ThrustCommand, '/uam/thrust', self._on_thrust, GRAPH_QOS)
        self.create_subscription(JointCommand, '/uam/joint_command', self._on_joint_command, GRAPH_QOS)
        self.create_subscription(ImpulseRequest, '/uam/impulse', self._on_impulse, GRAPH_QOS)
        self._thrust: dict[int, ThrustCommand] = {}
        self._joint: dict[int, JointCommand] = {}
        self._waiting_since = time.monotonic()
        self.started = False
        self.started_at = 0.0
        self.finished = False
        self.failure: str | None = None

    def _impulses(self) -> tuple[Impulse, ...]:
        columns = {name: self._list_parameter(f'impulses.{name}') for name in IMPULSE_FIELDS}
        count = len(columns['start'])
        for name, values in columns.items():
            if len(values) != count:
                raise ParameterError(f'impulses.{name}: expected {count} values (one per impulse), got {len(values)}')
        profiles = [p for p in self._list_parameter('impulses.profile') if p] or ['triangular'] * count
        if len(profiles) != count:
            raise ParameterError(f'impulses.profile: expected {count} values, got {len(profiles)}')
        return tuple(Impulse(*(columns[name][i] for name in IMPULSE_FIELDS), profile=profiles[i])
                     for i in range(count))

    def _list_parameter(self, name: str) -> list:
        # An array parameter declared by type stays uninitialized until it is given values.
        try:
            return list(self.get_parameter(name).value)
        except ParameterUninitializedException:
            return []

    def graph_ready(self) -> bool:
        return (self.state_publisher.get_subscription_count() >= self.state_subscribers
                and self.count_publishers('/uam/thrust') > 0 and self.count_publishers('/uam/joint_command') > 0)

    def start(self) -> None:
        self.started = True
        self._publish(self.simulation.sample())

    def _publish(self, sample: PlantSample) -> None:
        # The state first: the sensor and the PID wait for it; clock and disturbance are
        # for the time sources and the recorder, off the step's critical path.
        t = stamp(sample.step, self.dt_ns)
        state, observation, disturbance = sample.state, sample.observation, sample.disturbance
        message = UamState()
        message.header.stamp = t
        message.header.frame_id = 'world'
        message.step = sample.step
        message.base_pose = state.base_pose
        message.base_twist = state.base_twist
        message.q = state.q.tolist()
        message.dq = state.dq.tolist()
        message.ddq = sample.inputs.ddq.tolist()
        message.tau = observation.tau.tolist()
        message.ee_position = observation.ee_position
        message.ee_velocity = observation.ee_velocity
        message.cog_position = observation.cog_position
        message.momentum = observation.momentum
        self.state_publisher.publish(message)
        self.clock_publisher.publish(Clock(clock=t))
        message = Disturbance()
        message.header.stamp = t
        message.header.frame_id = 'world'
        message.wind_velocity = disturbance.wind_velocity
        message.wind_force = disturbance.wind_force
        message.ee_force = disturbance.ee_force
        self.disturbance_publisher.publish(message)
        self._waiting_since = time.monotonic()

    def _on_thrust(self, message: ThrustCommand) -> None:
        self._thrust[step_of(message.header.stamp, self.dt_ns)] = message
        self._advance_if_ready()

    def _on_joint_command(self, message: JointCommand) -> None:
        self._joint[step_of(message.header.stamp, self.dt_ns)] = message
        self._advance_if_ready()

    def _on_impulse(self, message: ImpulseRequest) -> None:
        start = max(message.start, self.simulation.time + self.dt)
        try:
            impulse = Impulse(start, message.duration, message.peak, message.direction, message.profile or 'triangular')
        except ParameterError as error:
            self.get_logger().error(f'/uam/impulse rejected: {error}')
            return
        self.simulation.impulses = self.simulation.impulses + (impulse,)
        self.get_logger().info(f'impulse added: {impulse}')

    def _advance_if_ready(self) -> None:
        k = self.simulation.step
        if not self.started or self.finished or k not in self._thrust or k not in self._joint:
            return
        thrust, joint = self._thrust.pop(k), self._joint.pop(k)
        self.simulation.advance(thrust.u1, thrust.u2, np.asarray(joint.ddq))
        sample = self.simulation.sample()
        self._publish(sample)
        if not np.all(np.isfinite(sample.state.base_pose)):
            self.failure = f'plant state not finite at step {sample.step}'
        if sample.step % PROGRESS_EVERY == 0:
            # The launcher reads these lines for its progress display.
            print(f'progress {sample.step} {self.steps}', flush=True)
        if sample.step >= self.steps:
            self.finished = True
            print(f'stepped {self.steps} steps in {time.monotonic() - self.started_at:.6f} s', flush=True)

    def poll(self) -> bool:
        """True once the run is over (finished, failed, or a watchdog fired)."""
        if self.finished or self.failure:
            return True
        waited = time.monotonic() - self._waiting_since
        if not self.started:
            if self.graph_ready():
                print('graph connected', flush=True)
                self.started_at = time.monotonic()
                self.start()
            elif waited > self.startup_timeout:
                self.failure = (f'graph not connected after {self.startup_timeout:g} s: /uam/state has '
                                f'{self.state_publisher.get_subscription_count()} of {self.state_subscribers} '
                                f'subscribers, /uam/thrust {self.count_publishers("/uam/thrust")} publishers, '
                                f'/uam/joint_command {self.count_publishers("/uam/joint_command")} publishers')
        elif waited > self.command_timeout:
            k = self.simulation.step
            missing = [topic for topic, pending in (('/uam/thrust', self._thrust), ('/uam/joint_command', self._joint))
                       if k not in pending]
            self.failure = (f'no {" and no ".join(missing)} for step {k} (t = {k * self.dt:.3f} s) '
                            f'within {self.command_timeout:g} s')
        return bool(self.finished or self.failure)


def _finish(node: PlantNode, interrupted: bool) -> int:
    if node.failure:
        node.get_logger().fatal(node.failure)
        print(f'plant: {node.failure}', file=sys.stderr)
        return 1
    if not interrupted:
        for publisher in (node.clock_publisher, node.state_publisher, node.disturbance_publisher):
            publisher.wait_for_all_acked(Duration(seconds=5.0))
        node.get_logger().info(f'finished {node.steps} steps ({node.steps * node.dt:g} s simulated)')
    return 0


def main() -> int:
    return run_node(PlantNode, 'plant', done=PlantNode.poll, finish=_finish)


if __name__ == '__main__':
    sys.exit(main())
