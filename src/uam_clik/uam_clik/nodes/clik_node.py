"""The CLIK node: /uam/measured + /uam/thrust -> /uam/joint_command, /uam/ee_reference,
/uam/clik_status, one of each per step.

Parameter `algorithm` picks the controller (velocity | acceleration); swapping
controllers is a parameter change and nothing else. Step k is computed once the
measurement and the thrust command stamped k dt have both arrived, in step order.
"""

from __future__ import annotations

import sys

from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor
from rclpy.node import Node

from uam_clik.algorithms import make_clik
from uam_clik.clik import ALGORITHMS, ClikParams
from uam_clik.trajectory import Trajectory, TrajectoryParams
from uam_interfaces.msg import BaseMeasurement, ClikStatus, EndEffectorReference, JointCommand, ThrustCommand
from uam_sim.model.initial_condition import solve_initial_condition
from uam_sim.model.model_error import controller_model
from uam_sim.nodes.parameters import declare_section, read_section
from uam_sim.nodes.runtime import GRAPH_QOS, run_node
from uam_sim.nodes.stamps import dt_nanoseconds, stamp, step_of
from uam_sim.params import ModelErrorParams, UamParams


class ClikNode(Node):

    def __init__(self) -> None:
        super().__init__('clik')
        self.declare_parameter('dt', 1e-3, ParameterDescriptor(
            description='control step [s]', floating_point_range=[FloatingPointRange(from_value=1e-6, to_value=0.1)]))
        self.declare_parameter('model_error_seed', 0, ParameterDescriptor(
            description="seed of a sampled model error (model_error.mode: sampled)"))
        self.declare_parameter('initial.base_pose', [0.0, 0.0, 0.0], ParameterDescriptor(
            description='base pose at t = 0: x [m], z [m], pitch [rad]'))
        declare_section(self, UamParams, 'plant')
        declare_section(self, ModelErrorParams, 'model_error')
        declare_section(self, ClikParams, 'clik',
                        {'clik.algorithm': f"CLIK algorithm, one of: {' | '.join(ALGORITHMS)}"})
        declare_section(self, TrajectoryParams, 'trajectory')

        plant = read_section(self, UamParams, 'plant')
        params = read_section(self, ClikParams, 'clik')
        trajectory = read_section(self, TrajectoryParams, 'trajectory')
        model = controller_model(plant, read_section(self, ModelErrorParams, 'model_error'),
                                 self.get_parameter('model_error_seed').value)
        initial = solve_initial_condition(plant, trajectory.start, self.get_parameter('initial.base_pose').value)
        self.dt = self.get_parameter('dt').value
        self.dt_ns = dt_nanoseconds(self.dt)
        self.trajectory = Trajectory(trajectory)
        self.controller = make_clik(params, model, plant if params.gravity_masses == 'true' else model,
                                    initial.q, self.dt)
        self.algorithm = params.algorithm
        self.step = 0
        self._measured: dict[int, BaseMeasurement] = {}
        self._thrust: dict[int, ThrustCommand] = {}
        self.command_publisher = self.create_publisher(JointCommand, '/uam/joint_command', GRAPH_QOS)
        self.reference_publisher = self.create_publisher(EndEffectorReference, '/uam/ee_reference', GRAPH_QOS)
        self.status_publisher = self.create_publisher(ClikStatus, '/uam/clik_status', GRAPH_QOS)
        self.create_subscription(BaseMeasurement, '/uam/measured', self._on_measured, GRAPH_QOS)
        self.create_subscription(ThrustCommand, '/uam/thrust', self._on_thrust, GRAPH_QOS)
        self.get_logger().info(f'{params.algorithm}-level CLIK, start q = {initial.q.round(4).tolist()}')

    def _on_measured(self, message: BaseMeasurement) -> None:
        self._measured[step_of(message.header.stamp, self.dt_ns)] = message
        self._compute_ready_steps()

    def _on_thrust(self, message: ThrustCommand) -> None:
        self._thrust[step_of(message.header.stamp, self.dt_ns)] = message
        self._compute_ready_steps()

    def _compute_ready_steps(self) -> None:
        while self.step in self._measured and self.step in self._thrust:
            measured, thrust = self._measured.pop(self.step), self._thrust.pop(self.step)
            self._compute(measured, thrust)
            self.step += 1

    def _compute(self, measured: BaseMeasurement, thrust: ThrustCommand) -> None:
        reference = self.trajectory(self.step * self.dt)
        out = self.controller.step(measured.base_pose, measured.base_twist, thrust.u1, thrust.u2, reference)
        t = stamp(self.step, self.dt_ns)
        command = JointCommand()
        command.header.stamp = t
        command.q = out.q.tolist()
        command.dq = out.dq.tolist()
        command.ddq = out.ddq.tolist()
        self.command_publisher.publish(command)   # first: the plant waits for it
        message = EndEffectorReference()
        message.header.stamp = t
        message.header.frame_id = 'world'
        message.position, message.velocity, message.acceleration = reference
        self.reference_publisher.publish(message)
        status = ClikStatus()
        status.header.stamp = t
        status.algorithm = self.algorithm
        status.error = out.error
        status.error_norm = out.error_norm
        status.manipulability = out.manipulability
        status.singular = out.singular
        self.status_publisher.publish(status)


def main() -> int:
    return run_node(ClikNode, 'clik')


if __name__ == '__main__':
    sys.exit(main())
