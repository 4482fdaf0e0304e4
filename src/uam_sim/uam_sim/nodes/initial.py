"""The initial condition of a node: handed over by the launcher, or solved alone.

The plant, the PID hover and the CLIK all start from the same posture. `uam run`
solves it once and gives every node `initial.q`; a node started alone under
`ros2 run` without it solves the same posture itself from `initial.ee_start`.
"""

from __future__ import annotations

from rclpy.node import Node

from uam_sim.models.registry import initial_condition
from uam_sim.models.start import InitialCondition, InitialParams
from uam_sim.nodes.parameters import declare_section, read_section
from uam_sim.params import UamParams


def declare_initial(node: Node) -> None:
    """Declare the plant section and the initial section."""
    declare_section(node, UamParams, 'plant')
    declare_section(node, InitialParams, 'initial')


def read_initial(node: Node) -> tuple[UamParams, InitialParams, InitialCondition]:
    """The plant's parameters, the initial section and the initial condition it defines."""
    plant = read_section(node, UamParams, 'plant')
    initial = read_section(node, InitialParams, 'initial')
    return plant, initial, initial_condition(plant, initial)
