"""The sensor node: /uam/state -> /uam/measured, the base state with Table 4 noise.

Each state gets exactly one measurement with the same stamp; the noise streams
are seeded, so the measurement of step k is the same in every run.
"""

from __future__ import annotations

import sys

from rcl_interfaces.msg import ParameterDescriptor
from rclpy.node import Node

from uam_interfaces.msg import BaseMeasurement, UamState
from uam_sim.nodes.parameters import declare_section, read_section
from uam_sim.nodes.runtime import GRAPH_QOS, run_node
from uam_sim.params import NoiseParams
from uam_sim.sensors.noise import BaseSensor


class SensorNode(Node):

    def __init__(self) -> None:
        super().__init__('sensor')
        self.declare_parameter('noise_seed', 0, ParameterDescriptor(description='seed of the noise streams'))
        declare_section(self, NoiseParams, 'noise')
        self.sensor = BaseSensor(read_section(self, NoiseParams, 'noise'), self.get_parameter('noise_seed').value)
        self.publisher = self.create_publisher(BaseMeasurement, '/uam/measured', GRAPH_QOS)
        self.create_subscription(UamState, '/uam/state', self._on_state, GRAPH_QOS)

    def _on_state(self, state: UamState) -> None:
        pose, twist = self.sensor.measure(state.base_pose, state.base_twist)
        message = BaseMeasurement()
        message.header = state.header
        message.base_pose = pose
        message.base_twist = twist
        self.publisher.publish(message)


def main() -> int:
    return run_node(SensorNode, 'sensor')


if __name__ == '__main__':
    sys.exit(main())
