"""Parameter dataclasses as ROS 2 parameters.

A section such as `plant` (UamParams) becomes flat parameters `plant.uav.mass`,
`plant.arm.masses`, ... (`uam_sim.params.flat_parameters`) with the dataclass defaults,
so they load from a `--params-file` and take `-p` overrides. Reading them back builds
the dataclass, whose own validation names the parameter and its allowed range.
"""

from __future__ import annotations

import array
from typing import Any, TypeVar

from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor, ParameterType
from rclpy.exceptions import ParameterUninitializedException
from rclpy.node import Node
from rclpy.parameter import Parameter

from uam_sim.params import DT, DT_RANGE, flat_parameters, from_mapping, unflatten

T = TypeVar('T')

_TYPES = {bool: ParameterType.PARAMETER_BOOL, int: ParameterType.PARAMETER_INTEGER,
          float: ParameterType.PARAMETER_DOUBLE, str: ParameterType.PARAMETER_STRING}


def declare_section(node: Node, cls: type, prefix: str, descriptions: dict[str, str] | None = None) -> None:
    """Declare every field of `cls` under `prefix`; `descriptions` overrides the generic text.
    Tuple fields are double arrays; an empty default is declared by type alone."""
    for name, default in flat_parameters(cls(), prefix).items():
        text = (descriptions or {}).get(name, f'{cls.__name__}: {name} (docs/model.md, docs/controllers.md)')
        if default == []:
            declare_array(node, name, Parameter.Type.DOUBLE_ARRAY, text)
            continue
        descriptor = ParameterDescriptor(description=text)
        descriptor.type = ParameterType.PARAMETER_DOUBLE_ARRAY if isinstance(default, list) else _TYPES[type(default)]
        node.declare_parameter(name, default, descriptor)


def read_section(node: Node, cls: type[T], prefix: str) -> T:
    """The dataclass from the node's parameters (raises ParameterError naming the key)."""
    values: dict[str, Any] = {}
    for name, default in flat_parameters(cls(), prefix).items():
        value = array_value(node, name) if default == [] else node.get_parameter(name).value
        values[name] = tuple(value) if isinstance(value, (list, tuple, array.array)) else value
    return from_mapping(cls, unflatten(values)[prefix], prefix)


def declare_dt(node: Node, description: str) -> float:
    """Declare the time step `dt` [s] (default and range of uam_sim.params) and return it."""
    node.declare_parameter('dt', DT, ParameterDescriptor(
        description=description, floating_point_range=[FloatingPointRange(from_value=DT_RANGE[0],
                                                                          to_value=DT_RANGE[1])]))
    return node.get_parameter('dt').value


def declare_array(node: Node, name: str, kind: Parameter.Type, description: str) -> None:
    """An array parameter with no default. Declared by type: an empty list would be taken
    for a byte array."""
    node.declare_parameter(name, kind, ParameterDescriptor(description=description))


def array_value(node: Node, name: str) -> list[Any]:
    """An array parameter's values; [] while it was never given any."""
    try:
        return list(node.get_parameter(name).value)
    except ParameterUninitializedException:
        return []
