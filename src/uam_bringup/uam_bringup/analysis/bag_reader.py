"""Read a recorded run back into per-topic arrays, without ROS (mcap + rosbags only).

The .mcap of a rosbag2 directory is read sequentially, so a bag cut off half-way (a
killed recorder, no metadata.yaml, no MCAP summary) still yields every message up to
its last complete chunk, and says it is partial. The CRCs of the chunks and of the data section
are checked where the writer gave them (uam_sim.recording.bag; 0 means none, as in older bags): a
chunk that fails its check ends the reading there and the recording is corrupt, naming the chunk
and the span of its messages. Message definitions come from the
file's own schemas; the run's scenario and parameters from its run info message.
Topics are those of the graph's contract (uam_sim.topics), in any namespace. The
arrays have the layout of the in-process runner's record: for each topic (by its
contract name) a dict of numpy arrays, one per field, plus `step` (stamp / dt).
"""

from __future__ import annotations

import dataclasses
import io
import struct
from collections.abc import Iterator
from pathlib import Path
from typing import Any, BinaryIO

import numpy as np
import yaml
from mcap.data_stream import ReadDataStream
from mcap.exceptions import McapError
from mcap.opcode import Opcode
from mcap.records import Channel, Chunk, Footer, Message, Schema
from mcap.stream_reader import CRCValidationError, StreamReader, get_chunk_data_stream
from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from rosbags.typesys.store import Typestore

from uam_bringup.analysis.consistency import contradiction
from uam_bringup.configuration.run_info import RunInfo, model_named
from uam_bringup.record import Recording, Topics, run_end
from uam_sim import topics as contract
from uam_sim.cdr import Codec, fields_in_store
from uam_sim.params import DT, ParameterError, UamParams, quoted, shortened
from uam_sim.yaml_loading import load_yaml

REQUIRED = (contract.STATE, contract.EE_REFERENCE)
DECODED = (*contract.STEPPED, contract.IMPULSE_APPLIED, contract.RUN_END)   # the topics read into arrays


class BagError(Exception):
    """A path that cannot be scored; the message is one line naming what is wrong."""


def _mcap_file(path: Path) -> Path:
    """The .mcap of a bag: the file itself, or in a rosbag2 directory the one its metadata.yaml
    names; without metadata.yaml (a recorder killed before writing it) the directory's only .mcap."""
    if not path.exists():
        raise BagError(f'{path}: no such file or directory')
    if path.is_file() and path.suffix == '.mcap':
        return path
    if not path.is_dir():
        raise BagError(f'{path}: not a bag (a rosbag2 directory with an .mcap file)')
    files = sorted(path.glob('*.mcap'))
    if not files:
        raise BagError(f'{path}: not a rosbag2 MCAP bag (no .mcap file in it)')
    metadata = path / 'metadata.yaml'
    if metadata.exists():
        return path / _named_file(metadata)
    if len(files) > 1:
        raise BagError(f'{path}: {len(files)} .mcap files ({", ".join(f.name for f in files[:3])}) and no '
                       'metadata.yaml to name the bag\'s')
    return files[0]


def _named_file(metadata: Path) -> str:
    """The one .mcap file that a rosbag2 metadata.yaml names, there beside it."""
    try:
        data = load_yaml(metadata)
        names = data['rosbag2_bagfile_information']['relative_file_paths']
    except (OSError, UnicodeDecodeError, yaml.YAMLError, ParameterError, KeyError, TypeError) as error:
        reason = str(error).splitlines()[0] if not isinstance(error, (KeyError, TypeError)) else (
            'no rosbag2_bagfile_information.relative_file_paths')
        raise BagError(f'{metadata}: not a rosbag2 metadata file ({shortened(reason)})') from None
    if not isinstance(names, list) or len(names) != 1 or not isinstance(names[0], str):
        raise BagError(f'{metadata}: relative_file_paths is {quoted(names)}; a bag here has one .mcap file')
    named = metadata.parent / names[0]
    if Path(names[0]).name != names[0] or named.suffix != '.mcap' or not named.is_file():
        raise BagError(f'{metadata}: names {quoted(names[0])}, which is not an .mcap file in {metadata.parent}')
    return names[0]


def read_recording(path: str | Path) -> Recording:
    path = Path(path)
    store = get_typestore(Stores.ROS2_KILTED)
    scan, problem = _scan(path, store)
    channels, raw = scan.channels, scan.raw
    run_info, unreadable = _run_info(scan.run_info_text)
    dt = run_info.scenario.dt if run_info else DT
    missing = [topic.bag_name for topic in REQUIRED if not raw[topic]]
    if missing:
        raise BagError(f'{path}: no {" and no ".join(missing)} messages; it is not a recording of the uam graph')
    types = {topic: msgtype for topic, msgtype in channels.values() if topic is not None}
    topics, damage = _decode(store, raw, types, dt)
    problem = problem or damage
    if not len(topics[contract.STATE.name]['step']):
        raise BagError(f'{path}: {damage}, and nothing before it can be scored')
    problem = problem or _missing_steps(topics, run_info, dt)
    if problem is not None:
        problem = f'{problem}; scored up to t = {topics[contract.STATE.name]["step"][-1] * dt:.3f} s'
    recording = Recording(path, topics, run_info, problem,
                          fallback_model=UamParams().model if run_info else model_named(scan.run_info_text))
    contradicted = contradiction(topics, run_info, recording.impulses) if run_info else None
    recording.corrupt = '; '.join(filter(None, (scan.corrupt, _sequence_damage(topics), unreadable,
                                                contradicted))) or None
    return recording


def read_intact(path: str | Path) -> Recording:
    """read_recording for the commands that carry a run on rather than judge it (export, animate,
    replay): a corrupt recording is a BagError naming the damage."""
    recording = read_recording(path)
    if recording.corrupt:
        raise BagError(f'{path}: corrupt: {recording.corrupt}')
    return recording


Channels = dict[int, tuple[contract.Topic | None, str]]   # channel id: (its contract topic or None, its type)
Raw = dict[contract.Topic, list[tuple[int, bytes]]]        # per decoded topic: (log time, CDR bytes) per message


@dataclasses.dataclass
class _Scan:
    """What a pass over an .mcap file has found so far."""

    store: Typestore     # the project's message definitions are registered in it from the file's schemas
    schemas: dict[int, Schema] = dataclasses.field(default_factory=dict)
    channels: Channels = dataclasses.field(default_factory=dict)
    raw: Raw = dataclasses.field(default_factory=lambda: {topic: [] for topic in DECODED})
    run_info_text: str = ''
    complete: bool = False   # the footer was read
    corrupt: str | None = None   # a CRC that failed: where

    def take(self, record: Any) -> None:
        if isinstance(record, Schema):
            self.schemas[record.id] = record
            if record.name.startswith('uam_interfaces/'):
                self.store.register(get_types_from_msg(record.data.decode(), record.name))
        elif isinstance(record, Channel):
            known = [t for t in (*contract.RECORDED, contract.RUN_INFO) if t.matches(record.topic)]
            self.channels[record.id] = (known[0] if known else None, self.schemas[record.schema_id].name)
        elif isinstance(record, Message):
            topic, msgtype = self.channels[record.channel_id]
            if topic in self.raw:
                self.raw[topic].append((record.log_time, record.data))
            elif topic == contract.RUN_INFO:
                self.run_info_text = str(getattr(self.store.deserialize_cdr(record.data, msgtype), 'data', ''))
        elif isinstance(record, Footer):
            self.complete = True


def _scan(path: Path, store: Typestore) -> tuple[_Scan, str | None]:
    """One pass over the bag's .mcap: what it holds (_Scan) and why it is incomplete (None: it is whole)."""
    scan, problem = _Scan(store), None
    mcap = _mcap_file(path)
    with open(mcap, 'rb') as handle:
        try:
            for record in _records(handle, mcap.stat().st_size):
                scan.take(record)
        except _CrcMismatch as error:
            scan.corrupt = str(error)
            if error.in_chunk:
                problem = 'the .mcap is read up to its chunk that fails its CRC check'
            else:   # the data section ends at DataEnd: every message has been read, only the summary is not
                scan.complete = True
        except McapError as error:
            if not scan.channels:
                raise BagError(f'{path}: not a readable MCAP file ({type(error).__name__}: {error})') from None
            problem = f'the .mcap ends early ({type(error).__name__})'
        except (EOFError, ValueError, KeyError, OSError, struct.error) as error:
            if not scan.channels:
                raise BagError(f'{path}: not a readable MCAP file ({type(error).__name__}: {error})') from None
            problem = f'the .mcap is damaged after its last complete chunk ({type(error).__name__})'
    if not scan.complete and problem is None:
        problem = 'the .mcap has no footer'
    return scan, problem


def _run_info(text: str) -> tuple[RunInfo | None, str | None]:
    """(the run info of its message's text, None for none or one that cannot be read; what makes it
    unreadable, None for a readable or absent one)."""
    try:
        return (RunInfo.from_yaml(text) if text else None), None
    except ValueError as error:
        return None, f'its run info cannot be read ({shortened(str(error))})'


def _missing_steps(topics: Topics, run_info: RunInfo | None, dt: float) -> str | None:
    """How many steps of the run's end (or of its scenario) the state topic lacks; None when none
    does or the bag has no run info to tell."""
    recorded = len(topics[contract.STATE.name]['step'])
    end = run_end(topics, dt)
    if run_info is not None and recorded < (end.step if end else run_info.scenario.steps) + 1:
        return f'{recorded - 1} of {end.step if end else run_info.scenario.steps} steps recorded'
    return None


MAX_CHUNK = 64 * 2**20   # [bytes] uncompressed; rosbags writes chunks of about 1 MiB


class _StrictReader(StreamReader):
    """mcap's sequential reader, refusing the record opcodes the MCAP spec reserves: zeros read
    as opcode 0 records of length 0, which the reader would otherwise skip nine bytes at a time.
    Message indexes it skips unread: every message is read anyway (they cost a third of reading
    a run's bag)."""

    def _read_record(self, opcode: int, length: int) -> Any:
        if opcode == 0 or 0x10 <= opcode < 0x80:
            raise McapError(f'invalid record opcode {opcode:#04x}')
        if opcode == Opcode.MESSAGE_INDEX:
            self._stream.read(length)
            return None
        return super()._read_record(opcode, length)


class _CrcMismatch(McapError):
    """A chunk (`in_chunk`), or the data section, whose bytes are not those its CRC was computed from."""

    def __init__(self, message: str, in_chunk: bool) -> None:
        super().__init__(message)
        self.in_chunk = in_chunk


def _records(handle: BinaryIO, size: int) -> Iterator[Any]:
    """The records of an .mcap of `size` bytes, chunks opened one by one, with every length
    checked before anything is allocated: no record longer than the file, no chunk that
    inflates beyond MAX_CHUNK. Damage raises McapError (or a read error) where it starts; a CRC
    that fails, _CrcMismatch naming the chunk and its messages' span of log time, or the data section."""
    chunks = 0
    try:
        for record in _StrictReader(handle, emit_chunks=True, record_size_limit=size, validate_crcs=True).records:
            if isinstance(record, Chunk):
                if record.uncompressed_size > MAX_CHUNK:
                    raise McapError(f'a chunk claims {record.uncompressed_size} bytes uncompressed')
                chunks += 1
                yield from _chunk_records(record)
            else:
                yield record
    except CRCValidationError as error:
        record = error.record
        if isinstance(record, Chunk):
            span = f'{record.message_start_time / 1e9:.3f} .. {record.message_end_time / 1e9:.3f} s'
            raise _CrcMismatch(f'chunk {chunks} of the .mcap (messages at t = {span}) fails its CRC check',
                               in_chunk=True) from None
        raise _CrcMismatch('the data section of the .mcap fails its CRC check (every chunk passes its own: '
                           'the damage is outside the messages)', in_chunk=False) from None


_RECORD_START = struct.Struct('<BQ')       # opcode, length
_MESSAGE_START = struct.Struct('<HIQQ')    # channel id, sequence, log time, publish time


def _chunk_records(chunk: Chunk) -> Iterator[Any]:
    """The records of a chunk, its messages read here with one struct call each (mcap's reader
    reads each of their fields by itself, most of reading a bag), any other
    record by mcap; a record that runs past its chunk raises McapError."""
    stream, size = get_chunk_data_stream(chunk, validate_crc=True)
    data = stream.read(size)
    offset = 0
    while offset < len(data):
        opcode, length = _RECORD_START.unpack_from(data, offset)
        start, offset = offset + _RECORD_START.size, offset + _RECORD_START.size + length
        if offset > len(data):
            raise McapError(f'a record of {length} bytes runs past the end of its chunk')
        if opcode == Opcode.MESSAGE:
            if length < _MESSAGE_START.size:
                raise McapError(f'a message record of {length} bytes')
            channel_id, sequence, log_time, publish_time = _MESSAGE_START.unpack_from(data, start)
            yield Message(channel_id=channel_id, log_time=log_time, data=data[start + _MESSAGE_START.size:offset],
                          publish_time=publish_time, sequence=sequence)
        elif opcode in (Opcode.CHANNEL, Opcode.SCHEMA):
            record = ReadDataStream(io.BytesIO(data[start:offset]))
            yield Channel.read(record) if opcode == Opcode.CHANNEL else Schema.read(record)


def _sequence_damage(topics: Topics) -> str | None:
    """What breaks "one message per step, in step order, from step 0" on the recorded topics
    (a run cut short is partial, not damaged: only what lies inside the recorded span counts)."""
    found = []
    for topic in contract.STEPPED:
        steps = topics[topic.name]['step']
        if not len(steps):
            continue
        distinct = np.unique(steps)
        counts = {'duplicated': len(steps) - len(distinct), 'out of order': int(np.sum(np.diff(steps) < 0)),
                  'missing': int(distinct[-1]) + 1 - int(np.sum(distinct >= 0))}   # of the steps 0 .. last
        if any(counts.values()):
            found.append(f'{topic.bag_name}: ' + ', '.join(f'{n} {what}' for what, n in counts.items() if n)
                         + f' of {len(steps)} messages')
    return '; '.join(found) or None


def _decode(store: Typestore, raw: dict[contract.Topic, list[tuple[int, bytes]]],
            types: dict[contract.Topic, str], dt: float, batch: bool = True) -> tuple[Topics, str | None]:
    """Each topic's fields as arrays, and where a message could not be decoded (None: nowhere);
    every topic is then cut before that step, so what precedes the damage is scored as partial. A
    topic whose messages all have one layout (a run's do) is read in one numpy call per topic
    (uam_sim.cdr); any other one message at a time by rosbags, which `batch=False` asks for every
    topic (the test that both agree)."""
    dt_ns = int(round(dt * 1e9))
    topics: Topics = {}
    damage: tuple[int, str] | None = None   # (step, what)
    for topic, messages in raw.items():
        steps = np.array([int(round(timestamp / dt_ns)) for timestamp, _ in messages], dtype=int)
        data = [data for _, data in messages]
        fields = _decode_batch(store, data, types[topic]) if batch and data else None
        if fields is not None:
            fields = _upgraded(topic, fields)
        if fields is None or not set(topic.fields) <= fields.keys():
            fields, decoded = _decode_each(store, data, types.get(topic, ''), topic)
            if decoded < len(data) and (damage is None or steps[decoded] < damage[0]):
                damage = (int(steps[decoded]), f'a {topic.bag_name} message cannot be decoded')
            steps = steps[:decoded]
        topics[topic.name] = {'step': steps, **{name: fields[name] for name in topic.fields}}
    if damage is None:
        return topics, None
    cut, what = damage
    return ({name: {field: values[table['step'] < cut] for field, values in table.items()}
             for name, table in topics.items()}, f'{what} at t = {cut * dt:.3f} s')


# Fields of today's messages that a bag recorded before the messages took the model's sizes
# (docs/architecture.md, "Messages") holds under other names: ThrustCommand's `actuation` was
# `u1` and `u2`. Such a bag is read as if recorded today, the columns side by side.
RENAMED = {(contract.THRUST.name, 'actuation'): ('u1', 'u2')}


def _upgraded(topic: contract.Topic, fields: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """`fields` with each field of `topic` that a bag of an older definition holds under its old names."""
    for (name, field), sources in RENAMED.items():
        if name == topic.name and field not in fields and all(source in fields for source in sources):
            fields = {**fields, field: np.column_stack([fields[source] for source in sources])}
    return fields


def _field(message: Any, topic: contract.Topic, name: str) -> Any:
    """A field of a deserialized message, from its old names in a bag of an older definition
    (RENAMED); NaN for a field added since."""
    sources = RENAMED.get((topic.name, name))
    if sources and not hasattr(message, name) and all(hasattr(message, source) for source in sources):
        return np.array([getattr(message, source) for source in sources])
    return getattr(message, name, np.nan)


def _decode_batch(store: Typestore, messages: list[bytes], msgtype: str) -> dict[str, np.ndarray] | None:
    try:
        return Codec(msgtype, fields_in_store(store, msgtype)).decode_all(messages)
    except (TypeError, ValueError):
        # A type the codec does not read, or a damaged message: rosbags, one message at a time,
        # reads it or says which.
        return None


def _decode_each(store: Typestore, messages: list[bytes], msgtype: str, topic: contract.Topic
                 ) -> tuple[dict[str, np.ndarray], int]:
    """The fields of the messages up to the first that cannot be decoded, and how many were."""
    names = topic.fields
    columns: dict[str, list[Any]] = {name: [] for name in names}
    decoded = 0
    for data in messages:
        try:
            message = store.deserialize_cdr(data, msgtype)
        except Exception:  # rosbags raises SerdeError, or whatever garbage makes its parser raise
            break
        for name in names:
            columns[name].append(_field(message, topic, name))
        decoded += 1
    return {name: np.array(values) for name, values in columns.items()}, decoded


def read_topics(path: str | Path) -> Topics:
    """Every stepped topic of a recorded run as arrays (see read_recording)."""
    return read_recording(path).topics
