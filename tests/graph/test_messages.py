"""Every uam_interfaces message is built and survives a CDR round trip."""

from __future__ import annotations

import numpy as np
import pytest
from rclpy.serialization import deserialize_message, serialize_message

from uam_interfaces import msg as uam_msg

MESSAGE_TYPES = ['UamState', 'BaseMeasurement', 'ThrustCommand', 'JointCommand',
                 'EndEffectorReference', 'ClikStatus', 'Disturbance', 'RunEnd']


def _fill(message, rng: np.random.Generator):
    """Give every field of `message` a non-default value; returns what was set."""
    expected = {}
    for name, kind in message.get_fields_and_field_types().items():
        if kind == 'std_msgs/Header':
            message.header.frame_id = 'world'
            message.header.stamp.sec = 12
            message.header.stamp.nanosec = 345_000_000
            expected[name] = ('world', 12, 345_000_000)
            continue
        if kind.startswith('double['):
            size = int(kind[len('double['):-1])
            value = rng.standard_normal(size)
        elif kind == 'sequence<double>':
            value = rng.standard_normal(3)
        elif kind == 'sequence<uint8>':
            value = rng.integers(0, 16, 3, dtype=np.uint8)     # servo limit bits
        elif kind == 'double':
            value = float(rng.standard_normal())
        elif kind == 'boolean':
            value = True
        elif kind == 'string':
            value = 'acceleration'
        elif kind == 'uint64':
            value = 2**40 + 7
        else:
            raise AssertionError(f'test does not know field type {kind} of {name}')
        setattr(message, name, value)
        expected[name] = value
    return expected


@pytest.mark.parametrize('type_name', MESSAGE_TYPES)
def test_round_trip(type_name):
    cls = getattr(uam_msg, type_name)
    original = cls()
    expected = _fill(original, np.random.default_rng(len(type_name)))
    decoded = deserialize_message(serialize_message(original), cls)
    for name, value in expected.items():
        got = getattr(decoded, name)
        if name == 'header':
            assert (got.frame_id, got.stamp.sec, got.stamp.nanosec) == value
        elif isinstance(value, np.ndarray):
            np.testing.assert_array_equal(np.asarray(got), value)
        else:
            assert got == value, name
    assert decoded == original


def test_public_fields_present():
    # The names scoring tools and users rely on (issue: messages are a public contract).
    fields = uam_msg.UamState.get_fields_and_field_types()
    for name in ['header', 'base_pose', 'base_twist', 'q', 'dq', 'ddq', 'tau', 'ee_position',
                 'ee_velocity', 'cog_position', 'momentum', 'saturation']:
        assert name in fields
    assert set(uam_msg.ClikStatus.get_fields_and_field_types()) >= {
        'header', 'algorithm', 'error', 'error_norm', 'manipulability', 'arm_manipulability', 'singular',
        'saturation'}
    assert set(uam_msg.Disturbance.get_fields_and_field_types()) >= {
        'header', 'wind_velocity', 'wind_force', 'ee_force'}
