"""The PID hover node: a base state -> the thrust command (paper Eq 2, Table 1).

Its input is a parameter: the true state (the paper's setting) or the measurement.
One command per input message, with the input's stamp. The feed-forward and the
references come from the initial condition (uam_sim.nodes.initial): hover at the
start posture.
"""

from __future__ import annotations

import sys
from typing import Any

from rclpy.node import Node
from rclpy.publisher import Publisher

from uam_sim import topics as contract
from uam_sim.control.pid_hover import PidGains
from uam_sim.control.registry import make_hover
from uam_sim.graph import PID_HOVER
from uam_sim.models.registry import make_model
from uam_sim.nodes.initial import declare_initial, read_initial
from uam_sim.nodes.messages import message_class, topic_codec
from uam_sim.nodes.parameters import declare, declare_dt, declare_section, read_section
from uam_sim.nodes.run_end import RunEndWatch, over
from uam_sim.nodes.runtime import GRAPH_QOS, NodeMain, declare_subscriber_counts, run_nodes, subscribe_when_matched
from uam_sim.nodes.stamps import dt_nanoseconds, header_fields
from uam_sim.nodes.step_inputs import StepInputs
from uam_sim.params import ParameterError

INPUTS = {topic.name: topic for topic in (contract.STATE, contract.MEASURED)}


class PidHoverNode(Node):

    def __init__(self) -> None:
        super().__init__(PID_HOVER.name)
        declare(self, 'input_topic', contract.STATE.name, 'topic', f"the base state to hold: {' or '.join(INPUTS)}")
        self.dt = declare_dt(self, 'the step of the integrals')
        self.dt_ns = dt_nanoseconds(self.dt)
        declare_initial(self)
        declare_section(self, PidGains, 'pid')
        name = self.get_parameter('input_topic').value
        if name not in INPUTS:
            raise ParameterError(f"input_topic: {name!r} is not one of {', '.join(INPUTS)}")
        self.input = INPUTS[name]
        # A state out of step ends the node (nodes/step_inputs.py): it would corrupt the integrals.
        self.states = StepInputs(self.get_name(), (self.input,), self.dt_ns)
        self.run_end = RunEndWatch(self, self.states)
        # The publisher before the slow set-up (the posture): discovery runs meanwhile.
        self.publisher: Publisher[Any] = self.create_publisher(
            message_class(contract.THRUST), contract.THRUST.name, GRAPH_QOS)
        subscribe_when_matched(self, {contract.THRUST: self.publisher},
                               declare_subscriber_counts(self, (contract.THRUST,)), (self.input,), self._subscribe)
        plant, _, initial = read_initial(self)
        self.pid = make_hover(make_model(plant), read_section(self, PidGains, 'pid'), initial)

    def _subscribe(self) -> None:
        self.create_subscription(message_class(self.input), self.input.name, self._on_state, GRAPH_QOS, raw=True)

    def _on_state(self, data: bytes) -> None:
        step = self.states.step
        self.states.add(self.input, data)   # one input: the step is complete at once
        self.states.take()
        state = topic_codec(self.input).decode(data)
        thrust = self.pid.update(state['base_pose'], state['base_twist'], self.dt)
        self.publisher.publish(topic_codec(contract.THRUST).encode(
            {**header_fields(step, self.dt_ns), **contract.values(contract.THRUST, thrust)}))


MAIN = NodeMain(PID_HOVER.name, PidHoverNode, done=over)


def main() -> int:
    return run_nodes((MAIN,))


if __name__ == '__main__':
    sys.exit(main())
