"""Write per-topic arrays (the in-process runner's record layout) as a rosbag2 MCAP bag,
with the same topics, types and run info as a recording of the node graph. Lets the
in-process runner's results, or a synthetic test signal, go through `uam score`."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import yaml

from uam_clik.scoring.bag_reader import FIELDS
from uam_clik.scoring.metrics import Topics
from uam_sim.recording.bag import BagWriter, project_typestore

MSG_DIR = Path(__file__).resolve().parents[3] / 'uam_interfaces' / 'msg'
TYPES = {
    '/clock': 'rosgraph_msgs/msg/Clock',
    '/uam/state': 'uam_interfaces/msg/UamState',
    '/uam/disturbance': 'uam_interfaces/msg/Disturbance',
    '/uam/measured': 'uam_interfaces/msg/BaseMeasurement',
    '/uam/thrust': 'uam_interfaces/msg/ThrustCommand',
    '/uam/joint_command': 'uam_interfaces/msg/JointCommand',
    '/uam/ee_reference': 'uam_interfaces/msg/EndEffectorReference',
    '/uam/clik_status': 'uam_interfaces/msg/ClikStatus',
}


def _msg_dir() -> Path:
    """The .msg files: the installed share directory, else the source tree."""
    try:
        from ament_index_python.packages import get_package_share_directory
        return Path(get_package_share_directory('uam_interfaces')) / 'msg'
    except (ImportError, LookupError, ValueError):
        return MSG_DIR


def write_bag(path: Path, topics: Topics, dt: float, run_info: dict[str, Any], algorithm: str = '') -> Path:
    """A new bag at `path` holding `topics`; `run_info` as the graph's recorder stores it."""
    store = project_typestore(_msg_dir())
    text = yaml.safe_dump(run_info, sort_keys=False)
    bag = BagWriter(Path(path), TYPES, store, {'run_info': text})
    bag.write_run_info(text)
    Time = store.types['builtin_interfaces/msg/Time']
    Header = store.types['std_msgs/msg/Header']
    dt_ns = int(round(dt * 1e9))
    rows = []
    for topic, fields in FIELDS.items():
        table = topics.get(topic)
        if not table:
            continue
        for i, step in enumerate(table['step']):
            rows.append((int(step) * dt_ns, topic, {name: table[name][i] for name in fields if name in table}))
    for step in topics['/uam/state']['step']:
        rows.append((int(step) * dt_ns, '/clock', {}))
    for stamp_ns, topic, values in sorted(rows, key=lambda row: (row[0], row[1])):
        stamp = Time(sec=stamp_ns // 1_000_000_000, nanosec=stamp_ns % 1_000_000_000)
        cls = store.types[TYPES[topic]]
        if topic == '/clock':
            message = cls(clock=stamp)
        else:
            kwargs = {name: _field(value) for name, value in values.items()}
            if topic == '/uam/state':
                kwargs['step'] = stamp_ns // dt_ns
            if topic == '/uam/clik_status':
                kwargs['algorithm'] = algorithm
            message = cls(header=Header(stamp=stamp, frame_id='world'), **kwargs)
        bag.write(topic, stamp_ns, store.serialize_cdr(message, TYPES[topic]))
    bag.close()
    return Path(path)


def _field(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        return value.astype(np.float64)
    if isinstance(value, (np.bool_, bool)):
        return bool(value)
    return float(value)
