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
nested messages; others raise TypeError when the codec is built.
"""

from __future__ import annotations

import dataclasses
import functools
import importlib
import struct
from collections.abc import Callable, Iterator, Mapping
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


def _message_class(type_name: str) -> type:
    """'std_msgs/Header' or 'std_msgs/msg/Header' -> std_msgs.msg.Header."""
    package, *_, name = type_name.split('/')
    return getattr(importlib.import_module(f'{package}.msg'), name)


def fields_of(cls: type, prefix: str = '') -> tuple[Field, ...]:
    """The fields of an rclpy message class in CDR order, nested messages flattened to paths."""
    fields: list[Field] = []
    for name, kind in cls.get_fields_and_field_types().items():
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
            fields.extend(fields_of(_message_class(kind), f'{path}.'))
        else:
            raise TypeError(f'{cls.__name__}.{name}: field type {kind} is not supported by the CDR codec')
    return tuple(fields)


def _padding(offset: int, align: int) -> int:
    return -(offset - _ORIGIN) % align


@dataclasses.dataclass(frozen=True)
class Layout:
    """Where every byte lies in a message whose sequences and strings have the given lengths."""

    lengths: tuple[int, ...]    # elements of each sequence, bytes of each string with its NUL, in field order
    size: int                   # bytes, encapsulation included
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
    names, formats, offsets = [], [], []
    for field, (prefix, offset, count) in zip(fields, placed):
        if prefix is not None:
            packing.append(f'{prefix - packed}xI')
            checking.append(f'{prefix - checked}xI')
            packed = checked = prefix + 4
        packing.append(f'{offset - packed}x{count}{field.char}')
        packed = offset + count * np.dtype(field.dtype).itemsize
        names.append(field.path)
        offsets.append(offset)
        formats.append(f'S{count}' if field.kind == STRING else
                       field.dtype if field.kind == SCALAR else (field.dtype, (count,)))
    record = np.dtype({'names': names, 'formats': formats, 'offsets': offsets, 'itemsize': size})
    return Layout(lengths, size, record, struct.Struct(''.join(packing)), struct.Struct(''.join(checking)))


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
    """Encode and decode one message type's CDR bytes (its rclpy class, e.g. uam_interfaces.msg.UamState).

    A layout is built for each combination of sequence and string lengths met, once; a graph
    run meets one per type, so after its first message a message costs one struct pack to
    write and one numpy frombuffer to read.
    """

    def __init__(self, cls: type) -> None:
        self.name = cls.__name__
        self.fields = fields_of(cls)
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

    def _lengths(self, data: bytes) -> tuple[int, ...]:
        def length_of(i: int, offset: int) -> int:
            if offset + 4 > len(data):
                raise ValueError(f'{self.name}: message cut short ({len(data)} bytes, a length at byte {offset})')
            return _LENGTH.unpack_from(data, offset)[0]
        lengths = []
        _place(self.fields, lambda i, offset: lengths.append(length_of(i, offset)) or lengths[-1])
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
    """The codec of a message class, built once per process."""
    return Codec(cls)
