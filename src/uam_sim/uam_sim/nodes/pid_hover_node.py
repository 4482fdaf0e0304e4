"""The PID hover node: a base state -> /uam/thrust (paper Eq 2, Table 1).

Its input topic is a parameter: /uam/state (the true state, the paper's setting)
or /uam/measured. One command per input message, with the input's stamp.
"""

from __future__ import annotations

import sys

from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor
from rclpy.node import Node

from uam_interfaces.msg import BaseMeasurement, ThrustCommand, UamState
from uam_sim.control.pid_hover import PidGains, PidHover
from uam_sim.nodes.parameters import declare_section, read_section
from uam_sim.nodes.runtime import GRAPH_QOS, run_node
from uam_sim.params import ParameterError

INPUT_TOPICS = {'/uam/state': UamState, '/uam/measured': BaseMeasurement}


class PidHoverNode(Node):

    def __init__(self) -> None:
        super().__init__('pid_hover')
        self.declare_parameter('input_topic', '/uam/state', ParameterDescriptor(
            description=f"base state to hold: {' or '.join(INPUT_TOPICS)}"))
        self.declare_parameter('dt', 1e-3, ParameterDescriptor(
            description='step of the integrals [s]',
            floating_point_range=[FloatingPointRange(from_value=1e-6, to_value=0.1)]))
        self.declare_parameter('u1_feedforward', 47.088, ParameterDescriptor(
            description='hover thrust: the total weight [N]'))
        self.declare_parameter('u2_feedforward', 0.0, ParameterDescriptor(
            description='hover torque: the initial gravity moment about the base CoG [N m]'))
        self.declare_parameter('z_ref', 0.0, ParameterDescriptor(description='height to hold [m]'))
        self.declare_parameter('pitch_ref', 0.0, ParameterDescriptor(description='pitch to hold [rad]'))
        declare_section(self, PidGains, 'pid')
        topic = self.get_parameter('input_topic').value
        if topic not in INPUT_TOPICS:
            raise ParameterError(f"input_topic: {topic!r} is not one of {', '.join(INPUT_TOPICS)}")
        self.dt = self.get_parameter('dt').value
        self.pid = PidHover(read_section(self, PidGains, 'pid'), self.get_parameter('u1_feedforward').value,
                            self.get_parameter('u2_feedforward').value, self.get_parameter('z_ref').value,
                            self.get_parameter('pitch_ref').value)
        self.publisher = self.create_publisher(ThrustCommand, '/uam/thrust', GRAPH_QOS)
        self.create_subscription(INPUT_TOPICS[topic], topic, self._on_state, GRAPH_QOS)

    def _on_state(self, state) -> None:
        u1, u2 = self.pid.update(state.base_pose, state.base_twist, self.dt)
        message = ThrustCommand()
        message.header = state.header
        message.u1 = u1
        message.u2 = u2
        self.publisher.publish(message)


def main() -> int:
    return run_node(PidHoverNode, 'pid_hover')


if __name__ == '__main__':
    sys.exit(main())
