"""CDR bytes of a message type, read and written over numpy without rclpy message objects.

The graph's nodes publish and subscribe serialized messages on their 1 kHz topics: rclpy's
conversion of a message to and from Python objects costs tens of µs per message, this
codec a few (docs/architecture.md, "Executors and cost"). The layout is the one rmw_fastrtps
writes (plain CDR, little endian, XCDR version 1): a 4-byte encapsulation header, then
the fields in order, each primitive aligned to its size (at most 8) counted from the end of
that header; a sequence or string is a uint32 length, then its elements (a string's
length counts its closing NUL). Padding bytes are written as zeros; rclpy leaves them as it
finds them, so bytes are compared field by field, never whole (tests/graph/test_cdr.py).

A message is a flat mapping of its fields by path ('header.stamp.sec', 'q'): numbers as
Python scalars, arrays and sequences of numbers as numpy arrays, strings as str. Supported
field types: the numeric primitives and bool, strings, fixed arrays and sequences of numbers,
nested messages; others raise TypeError when the codec is built. The bounds of bounded strings
and sequences are not checked (the contract's types have none).
"""

from __future__ import annotations

import dataclasses
import functools
import importlib
import struct
from collections.abc import Callable, Iterator, Mapping, Sequence
from typing import Any

import numpy as np

ENCAPSULATION = b'\x00\x01\x00\x00'    # CDR_LE, options 0
_ORIGIN = len(ENCAPSULATION)            # alignment counts from here

# rosidl type name -> (numpy dtype, struct format character), little endian, standard sizes
PRIMITIVES = {
    'boolean': ('?', '?'), 'octet': ('u1', 'B'), 'char': ('u1', 'B'), 'uint8': ('u1', 'B'), 'int8': ('i1', 'b'),
    'uint16': ('<u2', 'H'), 'int16': ('<i2', 'h'), 'uint32': ('<u4', 'I'), 'int32': ('<i4', 'i'),
    'uint64': ('<u8', 'Q'), 'int64': ('<i8', 'q'), 'float': ('<f4', 'f'), 'double': ('<f8', 'd'),
}
SCALAR, ARRAY, SEQUENCE, STRING = 'scalar', 'array', 'sequence', 'string'
_LENGTH = struct.Struct('<I')
_STAMP = struct.Struct('<iI')


@dataclasses.dataclass(frozen=True)
class Field:
    path: str        # 'header.stamp.sec'
    kind: str        # SCALAR | ARRAY | SEQUENCE | STRING
    dtype: str       # numpy dtype of an element (a string's: its bytes)
    char: str        # struct format character of an element
    count: int = 1   # elements of a scalar (1) or a fixed array; a sequence or string has its own

    @property
    def align(self) -> int:
        return min(np.dtype(self.dtype).itemsize, 8)


FieldTypes = Callable[[str], dict[str, str]]   # a type's name -> its fields' rosidl types, in order


def _fields(types_of: FieldTypes, type_name: str, prefix: str = '') -> tuple[Field, ...]:
    """The fields of a message type in CDR order, nested messages flattened to paths."""
    fields: list[Field] = []
    for name, kind in types_of(type_name).items():
        path = f'{prefix}{name}'
        element = kind[len('sequence<'):-1].split(',')[0] if kind.startswith('sequence<') else kind.split('[')[0]
        if kind in PRIMITIVES:
            fields.append(Field(path, SCALAR, *PRIMITIVES[kind]))
        elif kind == 'string' or kind.startswith('string<'):
            fields.append(Field(path, STRING, 'u1', 's'))
        elif kind.startswith('sequence<') and element in PRIMITIVES:
            fields.append(Field(path, SEQUENCE, *PRIMITIVES[element]))
        elif kind.endswith(']') and element in PRIMITIVES:
            fields.append(Field(path, ARRAY, *PRIMITIVES[element], int(kind[len(element) + 1:-1])))
        elif '/' in kind and not kind.endswith(']') and not kind.startswith('sequence<'):
            fields.extend(_fields(types_of, kind, f'{path}.'))
        else:
            raise TypeError(f'{type_name.rsplit("/", 1)[-1]}.{name}: field type {kind} is not supported by the '
                            'CDR codec')
    return tuple(fields)


def _rclpy_types(type_name: str) -> dict[str, str]:
    """'std_msgs/Header' or 'std_msgs/msg/Header': the field types of its rclpy class."""
    package, *_, name = type_name.split('/')
    fields: dict[str, str] = getattr(importlib.import_module(f'{package}.msg'), name).get_fields_and_field_types()
    return fields


def fields_of(cls: Any) -> tuple[Field, ...]:
    """The fields of an rclpy message class (it needs only get_fields_and_field_types)."""
    return _fields(lambda name: cls.get_fields_and_field_types() if name == cls.__name__ else _rclpy_types(name),
                   cls.__name__)


# rosbags' names of the primitives that rosidl names otherwise
_ROSBAGS_NAMES = {'bool': 'boolean', 'byte': 'octet', 'float32': 'float', 'float64': 'double'}


def fields_in_store(store: Any, type_name: str) -> tuple[Field, ...]:
    """The fields of a type of a rosbags Typestore (e.g. one built from a bag's own schemas), as
    the offline tools read them without ROS."""
    def rosidl(node: tuple[Any, Any]) -> str:
        kind, detail = node
        if kind.name == 'BASE':
            name, bound = detail
            return f'string<{bound}>' if name == 'string' and bound else _ROSBAGS_NAMES.get(name, name)
        if kind.name == 'NAME':
            return str(detail)
        element, size = detail
        if kind.name == 'ARRAY':
            return f'{rosidl(element)}[{size}]'
        return f'sequence<{rosidl(element)}, {size}>' if size else f'sequence<{rosidl(element)}>'

    return _fields(lambda name: {field: rosidl(node) for field, node in store.fielddefs[name][1]}, type_name)


def _padding(offset: int, align: int) -> int:
    return -(offset - _ORIGIN) % align


@dataclasses.dataclass(frozen=True)
class Layout:
    """Where every byte lies in a message whose sequences and strings have the given lengths."""

    lengths: tuple[int, ...]    # elements of each sequence, bytes of each string with its NUL, in field order
    size: int                   # bytes, encapsulation included
    columns: tuple[tuple[str, Any, int], ...]   # each field's path, numpy format and offset
    record: np.dtype            # the whole message as one numpy record: decoding is one frombuffer
    packer: struct.Struct       # the whole message, padding included: encoding is one pack
    prefixes: struct.Struct     # reads the length prefixes, to tell whether a message has this layout


# A field placed: offset of its length prefix (None: it has none), offset of its first element, elements.
Placed = tuple[int | None, int, int]


def _place(fields: tuple[Field, ...], length_of: Callable[[int, int], int]) -> tuple[list[Placed], int]:
    """Each field placed, and the message size; `length_of(i, offset)` is the i-th sequence's or
    string's length, its prefix at `offset`."""
    placed: list[Placed] = []
    offset, sized = _ORIGIN, 0
    for field in fields:
        prefix, count = None, field.count
        if field.kind in (SEQUENCE, STRING):
            prefix = offset + _padding(offset, 4)
            count = length_of(sized, prefix)
            sized += 1
            offset = prefix + 4
        if count:   # an empty sequence has no elements to align
            offset += _padding(offset, field.align)
        placed.append((prefix, offset, count))
        offset += count * np.dtype(field.dtype).itemsize
    return placed, offset


def layout(fields: tuple[Field, ...], lengths: tuple[int, ...]) -> Layout:
    """The layout of a message of these fields whose sequences and strings have `lengths`."""
    placed, size = _place(fields, lambda i, offset: lengths[i])
    packing, packed = ['<4s'], _ORIGIN     # the format so far, and the bytes it covers
    checking, checked = ['<'], 0
    columns = []
    for field, (prefix, offset, count) in zip(fields, placed, strict=True):
        if prefix is not None:
            packing.append(f'{prefix - packed}xI')
            checking.append(f'{prefix - checked}xI')
            packed = checked = prefix + 4
        packing.append(f'{offset - packed}x{count}{field.char}')
        packed = offset + count * np.dtype(field.dtype).itemsize
        columns.append((field.path, f'S{count}' if field.kind == STRING else
                        field.dtype if field.kind == SCALAR else (field.dtype, (count,)), offset))
    return Layout(lengths, size, tuple(columns), record(columns, size), struct.Struct(''.join(packing)),
                  struct.Struct(''.join(checking)))


def record(columns: Sequence[tuple[str, Any, int]], itemsize: int) -> np.dtype:
    """A numpy record of these (path, format, offset) columns, `itemsize` bytes long."""
    names, formats, offsets = zip(*columns, strict=True) if columns else ((), (), ())
    spec: Any = {'names': list(names), 'formats': list(formats), 'offsets': list(offsets), 'itemsize': itemsize}
    return np.dtype(spec)


class Decoded(Mapping[str, Any]):
    """A decoded message: its fields by path, each converted when read (a node reads a few of
    many). Numbers are Python scalars, strings str, arrays numpy arrays of their own: writable
    like those of an in-process run, so the compiled kernels see the types they were compiled for."""

    __slots__ = ('_record', '_kinds')

    def __init__(self, record: np.void, kinds: Mapping[str, str]) -> None:
        self._record = record
        self._kinds = kinds

    def __getitem__(self, path: str) -> Any:
        kind = self._kinds[path]
        value = self._record[path]
        return value.item() if kind == SCALAR else value.decode() if kind == STRING else value.copy()

    def __iter__(self) -> Iterator[str]:
        return iter(self._kinds)

    def __len__(self) -> int:
        return len(self._kinds)


class Codec:
    """Encode and decode one message type's CDR bytes, its fields given by `fields_of` (an rclpy
    class) or `fields_in_store` (a rosbags typestore).

    A layout is built for each combination of sequence and string lengths met, once; a graph
    run meets one per type, so after its first message a message costs one struct pack to
    write and one numpy frombuffer to read.
    """

    def __init__(self, name: str, fields: tuple[Field, ...]) -> None:
        self.name = name.rsplit('/', 1)[-1]
        self.fields = fields
        self.paths = frozenset(field.path for field in self.fields)
        self._kinds = {field.path: field.kind for field in self.fields}
        self._layouts: dict[tuple[int, ...], Layout] = {}
        self._last = self._layout(tuple(0 if f.kind == SEQUENCE else 1 for f in self.fields
                                        if f.kind in (SEQUENCE, STRING)))

    def _layout(self, lengths: tuple[int, ...]) -> Layout:
        found = self._layouts.get(lengths)
        if found is None:
            found = self._layouts[lengths] = layout(self.fields, lengths)
        return found

    def decode(self, data: bytes) -> Decoded:
        """The fields of a serialized message, each read when asked (bytes past its end are
        ignored, as rclpy does). ValueError, naming the type, if it is not little-endian CDR or
        is cut short."""
        if data[:2] != ENCAPSULATION[:2]:
            raise ValueError(f'{self.name}: not little-endian CDR (encapsulation {bytes(data[:4]).hex()})')
        found = self._last
        if len(data) < found.size or found.prefixes.unpack_from(data) != found.lengths:
            found = self._last = self._layout(self._lengths(data))
            if len(data) < found.size:
                raise ValueError(f'{self.name}: message cut short ({len(data)} of {found.size} bytes)')
        return Decoded(np.frombuffer(data, found.record, 1)[0], self._kinds)

    def decode_all(self, messages: Sequence[bytes]) -> dict[str, np.ndarray] | None:
        """Every numeric field of many messages of one layout as one array each, a row per
        message (strings are left out); None when they do not all share the first one's layout
        (then decode them one by one)."""
        if not messages:
            return None
        found = self._layout(self._lengths(messages[0]))
        size = len(messages[0])
        if size < found.size or any(len(data) != size or data[:2] != ENCAPSULATION[:2]
                                    or found.prefixes.unpack_from(data) != found.lengths for data in messages):
            return None
        # Messages may carry bytes past their end (as rclpy's do): the rows are that much longer.
        rows: Any = np.frombuffer(b''.join(messages), record(found.columns, size))
        return {field.path: rows[field.path].copy() for field in self.fields if field.kind != STRING}

    def _lengths(self, data: bytes) -> tuple[int, ...]:
        """The lengths of the message's sequences and strings, read from their prefixes."""
        lengths: list[int] = []

        def read(i: int, offset: int) -> int:
            if offset + 4 > len(data):
                raise ValueError(f'{self.name}: message cut short ({len(data)} bytes, a length at byte {offset})')
            lengths.append(_LENGTH.unpack_from(data, offset)[0])
            return lengths[-1]
        _place(self.fields, read)
        return tuple(lengths)

    def encode(self, values: Mapping[str, Any]) -> bytes:
        """The CDR bytes of a message with these fields, every one of them given."""
        if values.keys() != self.paths:
            missing, extra = sorted(self.paths - values.keys()), sorted(values.keys() - self.paths)
            raise KeyError(f'{self.name}: fields missing {missing}, not fields of the type {extra}')
        items: list[Any] = [ENCAPSULATION]
        lengths = []
        for field in self.fields:
            value = values[field.path]
            if field.kind == SCALAR:
                items.append(value)
                continue
            if field.kind == STRING:
                value = value.encode() + b'\x00'
                items += (len(value), value)
            else:
                # Python numbers, so that struct checks each against its field's range (numpy would wrap).
                value = value.tolist() if isinstance(value, np.ndarray) else list(value)
                if field.kind == SEQUENCE:
                    items.append(len(value))
                elif len(value) != field.count:
                    raise ValueError(f'{self.name}.{field.path}: {field.count} elements expected, got {len(value)}')
                items += value
            if field.kind != ARRAY:
                lengths.append(len(value))
        try:
            return self._layout(tuple(lengths)).packer.pack(*items)
        except struct.error as error:
            raise ValueError(f'{self.name}: a value out of its field\'s range ({error})') from None


def stamp_ns(data: bytes) -> int:
    """Stamp of a CDR message whose first field is a Time (std_msgs/Header, rosgraph_msgs/Clock) [ns]."""
    sec, nanosec = _STAMP.unpack_from(data, _ORIGIN)
    return sec * 1_000_000_000 + nanosec


@functools.cache
def codec(cls: type) -> Codec:
    """The codec of an rclpy message class, built once per process."""
    return Codec(cls.__name__, fields_of(cls))
