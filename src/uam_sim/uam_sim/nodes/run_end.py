"""How a node of the loop knows that the run is over: the plant's RunEnd (uam_sim.topics.RUN_END),
stamped with the state that ends the run. The node is done once it has answered that state, so a
node started alone (`ros2 run`) exits 0 when the run it serves has ended, as the plant and the
recorder do (uam_sim.graph.NodeSpec.ends_itself)."""

from __future__ import annotations

from typing import Any

from rclpy.node import Node

from uam_sim import topics as contract
from uam_sim.nodes.messages import message_class
from uam_sim.nodes.runtime import GRAPH_QOS
from uam_sim.nodes.stamps import step_of
from uam_sim.nodes.step_inputs import StepInputs


class RunEndWatch:
    """The step of the state that ends the run, once the plant has said it (None before)."""

    def __init__(self, node: Node, inputs: StepInputs) -> None:
        self.end_step: int | None = None
        self._inputs = inputs
        self._dt_ns = inputs.dt_ns
        node.create_subscription(message_class(contract.RUN_END), contract.RUN_END.name, self._on_run_end, GRAPH_QOS)

    def _on_run_end(self, message: Any) -> None:
        stamp = message.header.stamp
        self.end_step = step_of(stamp.sec * 1_000_000_000 + stamp.nanosec, self._dt_ns)

    def answered(self) -> bool:
        """Whether the node has answered the state that ends the run (its inputs' next step due is past it)."""
        return self.end_step is not None and self._inputs.step > self.end_step


def over(node: Any) -> bool:
    """A loop node's NodeMain `done`: the state that ends the run answered (its `run_end`)."""
    watch: RunEndWatch = node.run_end
    return watch.answered()
