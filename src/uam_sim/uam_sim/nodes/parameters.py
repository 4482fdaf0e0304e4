"""Parameter dataclasses as ROS 2 parameters, and every node parameter's descriptor.

A section such as `plant` (UamParams) becomes flat parameters `plant.uav.mass`,
`plant.arm.masses`, ... (`uam_sim.params.flat_parameters`) with the dataclass defaults,
so they load from a `--params-file` and take `-p` overrides. Reading them back builds
the dataclass, whose own validation names the parameter and its allowed range.

Every parameter's ParameterDescriptor (`descriptor`) says its meaning and unit ('... [kg]'), its
range where it is a number (FloatingPointRange / IntegerRange, and the range as the checks write
it in additional_constraints; a list's range is that of each entry, which ROS does not enforce),
and is read-only: every node reads its parameters once, at start-up, so a change to a running
node would not act and is refused. A section's units and meanings are uam_sim.parameter_docs,
its ranges the dataclass's checks (uam_sim.params.allowed_range); a node's own parameters are
described where the node declares them (`declare`).
"""

from __future__ import annotations

import array
import math
import typing
from typing import Any, TypeVar

from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor, ParameterType
from rclpy.exceptions import ParameterUninitializedException
from rclpy.node import Node
from rclpy.parameter import Parameter

from uam_sim.parameter_docs import SECTION_DOCS
from uam_sim.params import DT, DT_RANGE, AllowedRange, allowed_range, flat_parameters, from_mapping, unflatten

T = TypeVar('T')

_TYPES = {bool: ParameterType.PARAMETER_BOOL, int: ParameterType.PARAMETER_INTEGER,
          float: ParameterType.PARAMETER_DOUBLE, str: ParameterType.PARAMETER_STRING}
_ARRAYS = {Parameter.Type.DOUBLE_ARRAY: ParameterType.PARAMETER_DOUBLE_ARRAY,
           Parameter.Type.STRING_ARRAY: ParameterType.PARAMETER_STRING_ARRAY}
INT64 = (-2 ** 63, 2 ** 63 - 1)   # the bounds of an integer parameter
SEED_RANGE = (0, INT64[1])        # a seed of numpy's SeedSequence


def descriptor(meaning: str, unit: str, kind: int, allowed: AllowedRange | None = None) -> ParameterDescriptor:
    """A read-only parameter's descriptor: '`meaning` [`unit`]', its type `kind` (ParameterType) and
    for a number (or list of numbers) its range."""
    text = ParameterDescriptor(description=f'{meaning} [{unit}]', type=kind, read_only=True)
    if allowed is None:
        return text
    each = ' each' if kind == ParameterType.PARAMETER_DOUBLE_ARRAY else ''
    text.additional_constraints = f'in {allowed.text()}{each}'
    if kind == ParameterType.PARAMETER_INTEGER:
        low = INT64[0] if allowed.low is None else int(allowed.low)
        high = INT64[1] if allowed.high is None else int(allowed.high)
        text.integer_range = [IntegerRange(from_value=low, to_value=high, step=1)]
    else:
        text.floating_point_range = [FloatingPointRange(
            from_value=-math.inf if allowed.low is None else allowed.low,
            to_value=math.inf if allowed.high is None else allowed.high, step=0.0)]
    return text


def declare(node: Node, name: str, default: Any, unit: str, meaning: str,
            low: float | None = None, high: float | None = None) -> Any:
    """Declare one of the node's own parameters, read-only, with its unit and for a number its
    range [low, high] (None: unbounded); returns its value."""
    kind = _TYPES[type(default)]
    numeric = kind in (ParameterType.PARAMETER_INTEGER, ParameterType.PARAMETER_DOUBLE)
    node.declare_parameter(name, default, descriptor(meaning, unit, kind, AllowedRange(low, high) if numeric else None))
    return node.get_parameter(name).value


def declare_section(node: Node, cls: type, prefix: str) -> None:
    """Declare every field of `cls` under `prefix`, described by uam_sim.parameter_docs and ranged
    by the dataclass's checks. Tuple fields are double arrays, string arrays where the field is a tuple of
    str; an empty default is declared by type alone."""
    for name, default in flat_parameters(cls(), prefix).items():
        unit, meaning = SECTION_DOCS[name]
        text = _of_text(cls, name[len(prefix) + 1:])
        allowed = None if text else allowed_range(cls, prefix, name, default)
        if default == []:
            declare_array(node, name, Parameter.Type.STRING_ARRAY if text else Parameter.Type.DOUBLE_ARRAY, meaning,
                          unit, allowed)
            continue
        kind = ParameterType.PARAMETER_DOUBLE_ARRAY if isinstance(default, list) else _TYPES[type(default)]
        node.declare_parameter(name, default, descriptor(meaning, unit, kind, allowed))


def _of_text(cls: type, path: str) -> bool:
    """Whether the field at the dotted `path` of the dataclass `cls` is a tuple of str."""
    head, _, rest = path.partition('.')
    hint = typing.get_type_hints(cls)[head]
    return _of_text(hint, rest) if rest else hint == tuple[str, ...]


def read_section(node: Node, cls: type[T], prefix: str) -> T:
    """The dataclass from the node's parameters (raises ParameterError naming the key)."""
    values: dict[str, Any] = {}
    for name, default in flat_parameters(cls(), prefix).items():
        value = array_value(node, name) if default == [] else node.get_parameter(name).value
        values[name] = tuple(value) if isinstance(value, (list, tuple, array.array)) else value
    return from_mapping(cls, unflatten(values)[prefix], prefix)


def declare_dt(node: Node, meaning: str) -> float:
    """Declare the time step `dt` [s] (default and range of uam_sim.params) and return it."""
    return float(declare(node, 'dt', DT, 's', meaning, *DT_RANGE))


def declare_array(node: Node, name: str, kind: Parameter.Type, meaning: str, unit: str,
                  allowed: AllowedRange | None = None) -> None:
    """An array parameter with no default. Declared by type: an empty list would be taken
    for a byte array."""
    node.declare_parameter(name, kind, descriptor(meaning, unit, _ARRAYS[kind], allowed))


def array_value(node: Node, name: str) -> list[Any]:
    """An array parameter's values; [] while it was never given any."""
    try:
        return list(node.get_parameter(name).value)
    except ParameterUninitializedException:
        return []
