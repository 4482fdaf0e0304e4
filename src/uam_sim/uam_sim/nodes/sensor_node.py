"""The sensor node: the state -> the measurement, the base state with Table 4 noise.

Each state gets exactly one measurement with the same stamp; the noise streams
are seeded, so the measurement of step k is the same in every run. A state out of
step ends the node (nodes/step_inputs.py): it would shift every later draw.
"""

from __future__ import annotations

import sys
from typing import Any

from rclpy.node import Node
from rclpy.publisher import Publisher

from uam_sim import topics as contract
from uam_sim.graph import SENSOR
from uam_sim.models.registry import make_model
from uam_sim.nodes.messages import message_class, topic_codec
from uam_sim.nodes.parameters import SEED_RANGE, declare, declare_dt, declare_section, read_section
from uam_sim.nodes.run_end import RunEndWatch, over
from uam_sim.nodes.runtime import GRAPH_QOS, NodeMain, declare_subscriber_counts, run_nodes, subscribe_when_matched
from uam_sim.nodes.stamps import dt_nanoseconds, header_fields
from uam_sim.nodes.step_inputs import StepInputs
from uam_sim.params import NoiseParams, UamParams
from uam_sim.sensors.noise import BaseSensor


class SensorNode(Node):

    def __init__(self) -> None:
        super().__init__(SENSOR.name)
        declare(self, 'noise_seed', 0, 'seed', 'the seed of the noise streams', *SEED_RANGE)
        dt = declare_dt(self, 'the simulation step')
        self.dt_ns = dt_nanoseconds(dt)
        self.states = StepInputs(self.get_name(), (contract.STATE,), self.dt_ns)
        self.run_end = RunEndWatch(self, self.states)
        declare_section(self, UamParams, 'plant')
        declare_section(self, NoiseParams, 'noise')
        model = make_model(read_section(self, UamParams, 'plant'))
        self.sensor = BaseSensor(read_section(self, NoiseParams, 'noise'), self.get_parameter('noise_seed').value,
                                 model, dt)
        self.publisher: Publisher[Any] = self.create_publisher(
            message_class(contract.MEASURED), contract.MEASURED.name, GRAPH_QOS)
        subscribe_when_matched(self, {contract.MEASURED: self.publisher},
                               declare_subscriber_counts(self, (contract.MEASURED,)), (contract.STATE,),
                               self._subscribe)

    def _subscribe(self) -> None:
        self.create_subscription(message_class(contract.STATE), contract.STATE.name, self._on_state, GRAPH_QOS,
                                 raw=True)

    def _on_state(self, data: bytes) -> None:
        step = self.states.step
        self.states.add(contract.STATE, data)   # one input: the step is complete at once
        self.states.take()
        state = topic_codec(contract.STATE).decode(data)
        measured = self.sensor.measure(state['base_pose'], state['base_twist'])
        self.publisher.publish(topic_codec(contract.MEASURED).encode(
            {**header_fields(step, self.dt_ns), **contract.values(contract.MEASURED, measured)}))


MAIN = NodeMain(SENSOR.name, SensorNode, done=over)


def main() -> int:
    return run_nodes((MAIN,))


if __name__ == '__main__':
    sys.exit(main())
