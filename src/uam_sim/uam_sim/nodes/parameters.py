"""Parameter dataclasses as ROS 2 parameters.

A section such as `plant` (UamParams) becomes flat parameters `plant.uav.mass`,
`plant.arm.masses`, ... with the dataclass defaults, so they load from a
`--params-file` and take `-p` overrides. Reading them back builds the dataclass,
whose own validation names the parameter and its allowed range.
"""

from __future__ import annotations

import array
import dataclasses
from typing import Any

from rcl_interfaces.msg import ParameterDescriptor, ParameterType
from rclpy.node import Node

from uam_sim.params import NESTED, from_mapping, unflatten

_TYPES = {bool: ParameterType.PARAMETER_BOOL, int: ParameterType.PARAMETER_INTEGER,
          float: ParameterType.PARAMETER_DOUBLE, str: ParameterType.PARAMETER_STRING}


def flat_defaults(cls: type, prefix: str) -> dict[str, Any]:
    """{'prefix.field': default} for every leaf field of the dataclass `cls`."""
    values: dict[str, Any] = {}
    instance = cls()
    for field in dataclasses.fields(cls):
        name = f'{prefix}.{field.name}'
        nested = NESTED.get((cls, field.name))
        if nested is not None:
            values.update(flat_defaults(nested, name))
        else:
            values[name] = _ros_value(getattr(instance, field.name))
    return values


def _ros_value(value: Any) -> Any:
    return [float(v) for v in value] if isinstance(value, tuple) else value


def coerce(default: Any, value: Any) -> Any:
    """`value` in the type of `default` (YAML writes 100 where a double is declared)."""
    if isinstance(default, bool) or isinstance(default, str):
        return value
    if isinstance(default, float) and isinstance(value, int) and not isinstance(value, bool):
        return float(value)
    if isinstance(default, list):
        return [float(v) for v in value]
    return value


def flatten(data: dict[str, Any], cls: type, prefix: str) -> dict[str, Any]:
    """A section's mapping (as in a scenario file) as flat, typed ROS parameter values."""
    defaults = flat_defaults(cls, prefix)
    values = {}

    def walk(node: Any, path: str) -> None:
        if isinstance(node, dict):
            for key, child in node.items():
                walk(child, f'{path}.{key}')
        else:
            values[path] = coerce(defaults[path], node) if path in defaults else node

    walk(data or {}, prefix)
    return values


def declare_section(node: Node, cls: type, prefix: str, descriptions: dict[str, str] | None = None) -> None:
    """Declare every field of `cls` under `prefix`; `descriptions` overrides the generic text."""
    for name, default in flat_defaults(cls, prefix).items():
        text = (descriptions or {}).get(name, f'{cls.__name__}: {name} (docs/model.md, docs/controllers.md)')
        descriptor = ParameterDescriptor(description=text)
        if isinstance(default, list):
            descriptor.type = ParameterType.PARAMETER_DOUBLE_ARRAY
        else:
            descriptor.type = _TYPES[type(default)]
        node.declare_parameter(name, default, descriptor)


def read_section(node: Node, cls: type, prefix: str):
    """The dataclass from the node's parameters (raises ParameterError naming the key)."""
    values = {}
    for name in flat_defaults(cls, prefix):
        value = node.get_parameter(name).value
        values[name] = tuple(value) if isinstance(value, (list, tuple, array.array)) else value
    return from_mapping(cls, unflatten(values)[prefix], prefix)
