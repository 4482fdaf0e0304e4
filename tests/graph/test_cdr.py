"""The CDR codec (uam_sim.cdr) against rclpy's own serializer, for every message type the
graph sends through it, with random values and edge cases; and against rosbags' serializer, a
second implementation that writes padding as zeros, byte for byte."""

from __future__ import annotations

import math

import numpy as np
import pytest
from rclpy.serialization import deserialize_message, serialize_message

from uam_sim import topics as contract
from uam_sim.cdr import SCALAR, SEQUENCE, STRING, codec, fields_in_store, fields_of, stamp_ns
from uam_sim.nodes.messages import message_class
from uam_sim.recording.bag import message_dir, project_typestore

TOPICS = [topic for topic in (*contract.LOCK_STEPPED, *contract.EVENTS, contract.RUN_INFO)]
TYPES = sorted({topic.msgtype for topic in TOPICS})
EDGE_FLOATS = [0.0, -0.0, math.inf, -math.inf, 5e-324, 1.7976931348623157e308, -1e-300]
LIMITS = {'?': (0, 1), 'u1': (0, 255), 'i1': (-128, 127), '<u2': (0, 2**16 - 1), '<i2': (-2**15, 2**15 - 1),
          '<u4': (0, 2**32 - 1), '<i4': (-2**31, 2**31 - 1), '<u8': (0, 2**64 - 1), '<i8': (-2**63, 2**63 - 1)}


def _class(msgtype: str) -> type:
    return message_class(contract.Topic('x', msgtype))


def _random_values(cls: type, rng: np.random.Generator, length: int) -> dict:
    """A value for every field: `length` elements in each sequence, random numbers with edge values."""
    values = {}
    for field in fields_of(cls):
        count = length if field.kind == SEQUENCE else field.count
        if field.kind == STRING:
            values[field.path] = ''.join(rng.choice(list('abcxyz_/é水'), length))
        elif field.dtype in ('<f8', '<f4'):
            numbers = rng.standard_normal(count) * 10.0 ** rng.integers(-5, 5, count)
            numbers[:min(count, 2)] = rng.choice(EDGE_FLOATS, min(count, 2))
            numbers = numbers.astype(field.dtype)
            values[field.path] = numbers[0].item() if field.kind == SCALAR else numbers
        else:
            low, high = LIMITS[field.dtype]
            numbers = [int(x) for x in rng.integers(low, high, count, endpoint=True, dtype=np.uint64 if low == 0
                                                    else np.int64)]
            numbers[:1] = [high][:count]    # the range's end
            typed = [bool(x) for x in numbers] if field.dtype == '?' else numbers
            values[field.path] = typed[0] if field.kind == SCALAR else np.array(typed, field.dtype)
    return values


def _rclpy_message(cls: type, values: dict):
    message = cls()
    for path, value in values.items():
        *parents, name = path.split('.')
        target = message
        for parent in parents:
            target = getattr(target, parent)
        setattr(target, name, value.tolist() if isinstance(value, np.ndarray) else value)
    return message


def _read(message, path: str):
    for name in path.split('.'):
        message = getattr(message, name)
    return message


def _assert_equal(got, expected, where: str) -> None:
    if isinstance(expected, np.ndarray):
        np.testing.assert_array_equal(np.asarray(got, expected.dtype), expected, err_msg=where)
        assert np.array_equal(np.signbit(np.asarray(got, float)), np.signbit(expected.astype(float))), where
    else:
        assert got == expected and type(got) is type(expected), (where, got, expected)
        if isinstance(expected, float):
            assert math.copysign(1, got) == math.copysign(1, expected), where


CASES = [(msgtype, length, seed) for msgtype in TYPES for length, seed in ((0, 1), (1, 2), (2, 3), (7, 4))]


@pytest.mark.parametrize('msgtype,length,seed', CASES)
def test_codec_agrees_with_rclpy_and_rosbags(msgtype, length, seed):
    cls = _class(msgtype)
    values = _random_values(cls, np.random.default_rng(seed), length)
    codec_bytes = codec(cls).encode(values)
    # rclpy reads what the codec writes ...
    decoded = deserialize_message(codec_bytes, cls)
    for path, value in values.items():
        _assert_equal(_read(decoded, path), value, f'{msgtype}.{path} (rclpy reading the codec)')
    # ... the codec reads what rclpy writes ...
    rclpy_bytes = serialize_message(_rclpy_message(cls, values))
    for path, value in codec(cls).decode(rclpy_bytes).items():
        _assert_equal(value, values[path], f'{msgtype}.{path} (the codec reading rclpy)')
    # ... and writes the bytes rosbags writes, padding (zeros in both) included.
    store = project_typestore(message_dir())
    assert codec_bytes == bytes(store.serialize_cdr(store.deserialize_cdr(codec_bytes, msgtype), msgtype))


def test_layouts_change_between_messages():
    """A message of other sequence lengths after the first is read with its own layout."""
    cls = _class(contract.STATE.msgtype)
    rng = np.random.default_rng(5)
    for length in (2, 3, 0, 2, 5):
        values = _random_values(cls, rng, length)
        for path, value in codec(cls).decode(serialize_message(_rclpy_message(cls, values))).items():
            _assert_equal(value, values[path], f'{path} with {length} joints')


def test_stamp_of_a_message():
    cls = _class(contract.CLIK_STATUS.msgtype)
    values = _random_values(cls, np.random.default_rng(6), 2)
    values['header.stamp.sec'], values['header.stamp.nanosec'] = 12, 345_000_000
    assert stamp_ns(codec(cls).encode(values)) == 12_345_000_000
    assert stamp_ns(serialize_message(_rclpy_message(cls, values))) == 12_345_000_000


def test_decoded_arrays_are_arrays_of_their_own():
    """Writable, as the kernels were compiled for, and changing one changes neither the message
    nor the next read of the field."""
    cls = _class(contract.STATE.msgtype)
    data = codec(cls).encode(_random_values(cls, np.random.default_rng(7), 2))
    state = codec(cls).decode(data)
    q = state['q']
    q[0] += 1.0
    assert state['q'][0] == q[0] - 1.0
    assert codec(cls).encode(dict(state)) == data


def test_bad_input_is_named():
    cls = _class(contract.STATE.msgtype)
    state = codec(cls)
    values = _random_values(cls, np.random.default_rng(8), 2)
    data = state.encode(values)
    with pytest.raises(ValueError, match='UamState: message cut short'):
        state.decode(data[:-1])
    with pytest.raises(ValueError, match='UamState: message cut short'):
        state.decode(data[:30])
    with pytest.raises(ValueError, match='not little-endian CDR'):
        state.decode(b'\x00\x00' + data[2:])
    with pytest.raises(KeyError, match=r"fields missing \['q'\]"):
        state.encode({path: value for path, value in values.items() if path != 'q'})
    with pytest.raises(KeyError, match=r"not fields of the type \['extra'\]"):
        state.encode({**values, 'extra': 1.0})
    imu = _class('sensor_msgs/msg/Imu')   # the contract's arrays are sequences; a fixed one of ROS's
    with pytest.raises(ValueError, match='Imu.orientation_covariance: 9 elements expected, got 2'):
        codec(imu).encode({**_random_values(imu, np.random.default_rng(8), 2), 'orientation_covariance': np.zeros(2)})
    with pytest.raises(ValueError, match='UamState: a value out of its field'):
        state.encode({**values, 'saturation': np.array([1, 300])})
    with pytest.raises(TypeError, match='JointState.name: field type sequence<string> is not supported'):
        fields_of(_class(contract.JOINT_STATES.msgtype))


ALL_PRIMITIVES = """
std_msgs/Header header
bool a
byte b
char c
uint8 d
int8 e
uint16 f
int16 g
uint32 h
int32 i
uint64 j
int64 k
float32 l
float64 m
string n
int16[3] o
uint64[] p
float32[] q
uint8 r
int64[] s
string<=8 t
"""


class AllPrimitives:
    """Stands in for an rclpy class of ALL_PRIMITIVES (the codec reads only its field types)."""

    @staticmethod
    def get_fields_and_field_types() -> dict[str, str]:
        return {'header': 'std_msgs/Header', 'a': 'boolean', 'b': 'octet', 'c': 'char', 'd': 'uint8', 'e': 'int8',
                'f': 'uint16', 'g': 'int16', 'h': 'uint32', 'i': 'int32', 'j': 'uint64', 'k': 'int64',
                'l': 'float', 'm': 'double', 'n': 'string', 'o': 'int16[3]', 'p': 'sequence<uint64>',
                'q': 'sequence<float>', 'r': 'uint8', 's': 'sequence<int64>', 't': 'string<8>'}


@pytest.mark.parametrize('length,seed', [(0, 11), (1, 12), (3, 13), (6, 14)])
def test_every_primitive_against_rosbags(length, seed):
    """Each primitive's size and alignment, after every other one: the codec writes and reads the
    bytes of rosbags' serializer for a type rclpy has no class of."""
    from rosbags.typesys import get_types_from_msg
    store = project_typestore(message_dir())
    store.register(get_types_from_msg(ALL_PRIMITIVES, 'test_msgs/msg/AllPrimitives'))
    values = _random_values(AllPrimitives, np.random.default_rng(seed), length)
    values['t'] = values['t'][:4]
    data = codec(AllPrimitives).encode(values)
    message = store.deserialize_cdr(data, 'test_msgs/msg/AllPrimitives')
    assert bytes(store.serialize_cdr(message, 'test_msgs/msg/AllPrimitives')) == data
    for path, value in codec(AllPrimitives).decode(data).items():
        _assert_equal(value, values[path], path)
    assert (message.j, message.n, message.header.frame_id) == (values['j'], values['n'], values['header.frame_id'])
    assert fields_in_store(store, 'test_msgs/msg/AllPrimitives') == fields_of(AllPrimitives)


@pytest.mark.parametrize('msgtype', TYPES)
def test_a_bags_definitions_give_the_fields_of_rclpys(msgtype):
    """What the offline reader knows from a bag's schemas (rosbags) is what the nodes know from rclpy."""
    assert fields_in_store(project_typestore(message_dir()), msgtype) == fields_of(_class(msgtype))
