"""The CLIK node: measurement + thrust command -> joint command, reference and status,
one of each per step.

Parameter `clik.algorithm` picks the controller (uam_clik.algorithms); swapping
controllers is a parameter change and nothing else. Step k is computed once the
measurement and the thrust command stamped k dt have both arrived, in step order.
"""

from __future__ import annotations

import sys
from typing import Any

import numpy as np
from rclpy.node import Node
from rclpy.publisher import Publisher

from uam_clik.algorithms import make_clik
from uam_clik.params import ClikParams
from uam_clik.trajectory import Trajectory, TrajectoryParams
from uam_sim import topics as contract
from uam_sim.graph import CLIK
from uam_sim.models.registry import make_model
from uam_sim.nodes.initial import declare_initial, read_initial
from uam_sim.nodes.messages import message_class, topic_codec
from uam_sim.nodes.parameters import SEED_RANGE, declare, declare_dt, declare_section, read_section
from uam_sim.nodes.run_end import RunEndWatch, over
from uam_sim.nodes.runtime import GRAPH_QOS, NodeMain, declare_subscriber_counts, run_nodes, subscribe_when_matched
from uam_sim.nodes.stamps import dt_nanoseconds, header_fields
from uam_sim.nodes.step_inputs import StepInputs
from uam_sim.params import ModelErrorParams
from uam_sim.sensors.noise import BaseState

INPUTS, OUTPUTS = CLIK.inputs, CLIK.outputs


class ClikNode(Node):

    def __init__(self) -> None:
        super().__init__(CLIK.name)
        self.dt = declare_dt(self, 'the control step')
        declare(self, 'model_error_seed', 0, 'seed', 'the seed of a sampled model error (model_error.mode: sampled)',
                *SEED_RANGE)
        declare_initial(self)
        declare_section(self, ModelErrorParams, 'model_error')
        declare_section(self, ClikParams, 'clik')
        declare_section(self, TrajectoryParams, 'trajectory')

        self.dt_ns = dt_nanoseconds(self.dt)
        # The publishers before the slow set-up (the model, the compiled kernels): discovery runs meanwhile.
        self.inputs = StepInputs(self.get_name(), INPUTS, self.dt_ns)
        self.run_end = RunEndWatch(self, self.inputs)
        self.publishers_: dict[contract.Topic, Publisher[Any]] = {
            topic: self.create_publisher(message_class(topic), topic.name, GRAPH_QOS) for topic in OUTPUTS}
        subscribe_when_matched(self, self.publishers_, declare_subscriber_counts(self, OUTPUTS), INPUTS,
                               self._subscribe)
        plant, start, initial = read_initial(self)
        params = read_section(self, ClikParams, 'clik')
        error = read_section(self, ModelErrorParams, 'model_error')
        error_seed = self.get_parameter('model_error_seed').value
        self.trajectory = Trajectory(read_section(self, TrajectoryParams, 'trajectory'), start.ee_start,
                                     make_model(plant).dimensions.task)
        self.controller = make_clik(params, plant, error, error_seed, initial.q, self.dt)
        # A throwaway controller takes one step now, so its kernels are compiled (or loaded from
        # numba's cache) before the graph connects: a first compile, on a fresh checkout or after a
        # kernel changed, outlasts the command_timeout_s the plant waits for step 0's command.
        make_clik(params, plant, error, error_seed, initial.q, self.dt).step(
            BaseState(np.array(initial.base_pose, dtype=float), np.zeros(len(self.controller.dimensions.base_twist))),
            initial.actuation,
            self.trajectory(0.0))
        self.get_logger().info(f'{params.algorithm}-level CLIK, start q = {initial.q.round(4).tolist()}')

    def _subscribe(self) -> None:
        for topic in INPUTS:
            self.create_subscription(message_class(topic), topic.name,
                                     lambda data, topic=topic: self._on_input(topic, data), GRAPH_QOS, raw=True)

    def _on_input(self, topic: contract.Topic, data: bytes) -> None:
        step = self.inputs.step
        self.inputs.add(topic, data)
        inputs = self.inputs.take()
        if inputs is not None:
            measured, thrust = (topic_codec(source).decode(message)
                                for source, message in zip(INPUTS, inputs, strict=True))
            self._compute(step, BaseState(measured['base_pose'], measured['base_twist']),
                          thrust['actuation'])

    def _compute(self, step: int, measured: BaseState, actuation: np.ndarray) -> None:
        reference = self.trajectory(step * self.dt)
        out = self.controller.step(measured, actuation, reference)
        header = header_fields(step, self.dt_ns)
        # The joint command first: the plant waits for it; the rest is for the recorder.
        for topic, fields in ((contract.JOINT_COMMAND, contract.values(contract.JOINT_COMMAND, out)),
                              (contract.EE_REFERENCE, contract.values(contract.EE_REFERENCE, reference)),
                              (contract.CLIK_STATUS, {**contract.values(contract.CLIK_STATUS, out),
                                                      'algorithm': self.controller.algorithm})):
            self.publishers_[topic].publish(topic_codec(topic).encode({**header, **fields}))


MAIN = NodeMain(CLIK.name, ClikNode, done=over)


def main() -> int:
    return run_nodes((MAIN,))


if __name__ == '__main__':
    sys.exit(main())
