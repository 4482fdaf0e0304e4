"""Read a recorded run back into per-topic arrays, without ROS (rosbags only).

The result has the layout of the in-process runner's record: for each topic a
dict of numpy arrays, one per message field, plus `step` (stamp / dt). The
message definitions come from the bag itself, so no ROS installation is needed.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml
from rosbags.rosbag2 import Reader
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


def read_run_info(path: Path) -> dict:
    """The scenario, parameters, seed and revision stored with the run (metadata.yaml custom_data)."""
    metadata = yaml.safe_load((Path(path) / 'metadata.yaml').read_text())
    custom = metadata['rosbag2_bagfile_information'].get('custom_data') or {}
    return yaml.safe_load(custom.get('run_info', '') or '{}') or {}


def read_topics(path: Path, dt: float) -> Topics:
    """Every graph topic of the bag at `path` as arrays indexed by message."""
    store = get_typestore(Stores.ROS2_KILTED)
    dt_ns = int(round(dt * 1e9))
    rows: dict[str, dict[str, list]] = {topic: {'step': []} for topic in FIELDS}
    with Reader(path) as reader:
        types = {}
        for connection in reader.connections:
            if connection.msgtype.startswith('uam_interfaces/'):
                types.update(get_types_from_msg(connection.msgdef.data, connection.msgtype))
        store.register(types)
        connections = [c for c in reader.connections if c.topic in FIELDS]
        for connection, timestamp, data in reader.messages(connections=connections):
            message = store.deserialize_cdr(data, connection.msgtype)
            table = rows[connection.topic]
            table['step'].append(int(round(timestamp / dt_ns)))
            for name in FIELDS[connection.topic]:
                table.setdefault(name, []).append(getattr(message, name))
    return {topic: {name: np.array(values) for name, values in table.items()} for topic, table in rows.items()}
