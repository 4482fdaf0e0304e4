"""Read a recorded run back into per-topic arrays, without ROS (mcap + rosbags only).

The .mcap of a rosbag2 directory is read sequentially, so a bag cut off half-way (a
killed recorder, no metadata.yaml, no MCAP summary) still yields every message up to
its last complete chunk, and says it is partial. Message definitions come from the
file's own schemas; the run's scenario and parameters from its /uam/run_info message.
The arrays have the layout of the in-process runner's record: for each topic a dict
of numpy arrays, one per message field, plus `step` (stamp / dt).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from mcap.exceptions import McapError
from mcap.records import Channel, Footer, Message, Schema
from mcap.stream_reader import StreamReader
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from uam_clik.scoring.metrics import Topics

FIELDS = {
    '/uam/state': ('base_pose', 'base_twist', 'q', 'dq', 'ddq', 'tau', 'ee_position', 'ee_velocity',
                   'cog_position', 'momentum'),
    '/uam/disturbance': ('wind_velocity', 'wind_force', 'ee_force'),
    '/uam/measured': ('base_pose', 'base_twist'),
    '/uam/thrust': ('u1', 'u2'),
    '/uam/joint_command': ('q', 'dq', 'ddq'),
    '/uam/ee_reference': ('position', 'velocity', 'acceleration'),
    '/uam/clik_status': ('error', 'error_norm', 'manipulability', 'singular'),
}
REQUIRED = ('/uam/state', '/uam/ee_reference')
RUN_INFO_TOPIC = '/uam/run_info'


class BagError(Exception):
    """A path that cannot be scored; the message is one line naming what is wrong."""


@dataclasses.dataclass
class Recording:
    path: Path
    topics: Topics
    run_info: dict[str, Any]
    dt: float
    partial: str | None        # why the recording is incomplete, None when it is whole

    @property
    def scenario(self) -> dict[str, Any]:
        return self.run_info.get('scenario') or {}

    def node_parameter(self, node: str, name: str, default: Any = None) -> Any:
        return (self.run_info.get('node_parameters') or {}).get(node, {}).get(name, default)


def _mcap_file(path: Path) -> Path:
    if not path.exists():
        raise BagError(f'{path}: no such file or directory')
    if path.is_file() and path.suffix == '.mcap':
        return path
    if not path.is_dir():
        raise BagError(f'{path}: not a bag (a rosbag2 directory with an .mcap file)')
    files = sorted(path.glob('*.mcap'))
    if not files:
        raise BagError(f'{path}: not a rosbag2 MCAP bag (no .mcap file in it)')
    return files[0]


def read_recording(path: str | Path) -> Recording:
    path = Path(path)
    store = get_typestore(Stores.ROS2_KILTED)
    schemas: dict[int, Schema] = {}
    channels: dict[int, tuple[str, str]] = {}
    raw: dict[str, list[tuple[int, bytes]]] = {topic: [] for topic in FIELDS}
    run_info_text, complete, problem = '', False, None
    with open(_mcap_file(path), 'rb') as handle:
        try:
            for record in StreamReader(handle).records:
                if isinstance(record, Schema):
                    schemas[record.id] = record
                    if record.name.startswith('uam_interfaces/'):
                        store.register(get_types_from_msg(record.data.decode(), record.name))
                elif isinstance(record, Channel):
                    channels[record.id] = (record.topic, schemas[record.schema_id].name)
                elif isinstance(record, Message):
                    topic, msgtype = channels[record.channel_id]
                    if topic in raw:
                        raw[topic].append((record.log_time, record.data))
                    elif topic == RUN_INFO_TOPIC:
                        run_info_text = store.deserialize_cdr(record.data, msgtype).data
                elif isinstance(record, Footer):
                    complete = True
        except McapError as error:
            if not channels:
                raise BagError(f'{path}: not a readable MCAP file ({type(error).__name__}: {error})') from None
            problem = f'the .mcap ends early ({type(error).__name__})'
        except (EOFError, ValueError, KeyError, OSError) as error:
            if not channels:
                raise BagError(f'{path}: not a readable MCAP file ({type(error).__name__}: {error})') from None
            problem = f'the .mcap is damaged after its last complete chunk ({type(error).__name__})'
    if not complete and problem is None:
        problem = 'the .mcap has no footer'
    try:
        run_info = yaml.safe_load(run_info_text) or {} if run_info_text else {}
    except yaml.YAMLError:
        run_info = {}
    dt = float((run_info.get('node_parameters') or {}).get('plant', {}).get('dt')
               or (run_info.get('scenario') or {}).get('dt') or 1e-3)
    missing = [topic for topic in REQUIRED if not raw[topic]]
    if missing:
        raise BagError(f'{path}: no {" and no ".join(missing)} messages; it is not a recording of the uam graph')
    topics = _decode(store, raw, {topic: msgtype for topic, msgtype in channels.values()}, dt)
    steps = (run_info.get('node_parameters') or {}).get('plant', {}).get('steps')
    if problem is None and steps is not None and len(topics['/uam/state']['step']) < steps + 1:
        problem = f'{len(topics["/uam/state"]["step"]) - 1} of {steps} steps recorded'
    if problem is not None:
        last = topics['/uam/state']['step'][-1] * dt
        problem = f'{problem}; scored up to t = {last:.3f} s'
    return Recording(path, topics, run_info, dt, problem)


def _decode(store, raw: dict[str, list[tuple[int, bytes]]], types: dict[str, str], dt: float) -> Topics:
    dt_ns = int(round(dt * 1e9))
    topics: Topics = {}
    for topic, fields in FIELDS.items():
        columns: dict[str, list] = {name: [] for name in fields}
        steps = []
        for timestamp, data in raw[topic]:
            message = store.deserialize_cdr(data, types[topic])
            steps.append(int(round(timestamp / dt_ns)))
            for name in fields:
                columns[name].append(getattr(message, name))
        topics[topic] = {'step': np.array(steps, dtype=int), **{name: np.array(values) for name, values in
                                                                columns.items()}}
    return topics


def read_topics(path: str | Path) -> Topics:
    """Every graph topic of a recorded run as arrays (see read_recording)."""
    return read_recording(path).topics


def read_run_info(path: str | Path) -> dict[str, Any]:
    """The scenario, parameters, seed and revision stored with the run."""
    return read_recording(path).run_info
