"""Write a record in the in-process runner's layout (per-topic arrays) as a rosbag2 MCAP
bag with the topics, types and run info of a recording of the node graph. Lets the
in-process runner's results, or a synthetic test signal, go through `uam score`."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from uam_bringup.configuration.run_info import METADATA_KEY, RunInfo
from uam_bringup.record import Topics
from uam_sim import topics as contract
from uam_sim.recording.bag import BagWriter, message_dir, project_typestore


def write_bag(path: Path, topics: Topics, run_info: RunInfo) -> Path:
    """A new bag at `path` holding `topics`, stamped on the run's dt, with its run info."""
    store = project_typestore(message_dir())
    text = run_info.to_yaml()
    bag = BagWriter(Path(path), {t.bag_name: t.msgtype for t in contract.RECORDED}, store, {METADATA_KEY: text})
    bag.write_run_info(text)
    Time = store.types['builtin_interfaces/msg/Time']
    Header = store.types['std_msgs/msg/Header']
    dt_ns = int(round(run_info.scenario.dt * 1e9))
    extra = {'step': lambda step: step, 'algorithm': lambda _: run_info.scenario.clik.algorithm}
    # /clock has one message per state; each row: (stamp, name, topic, index in the topic's arrays)
    rows = [(int(step) * dt_ns, contract.CLOCK.bag_name, contract.CLOCK, i)
            for i, step in enumerate(topics[contract.STATE.name]['step'])]
    for topic in (*contract.STEPPED, contract.RUN_END):
        table = topics.get(topic.name)
        for i, step in enumerate(table['step'] if table else ()):
            rows.append((int(step) * dt_ns, topic.bag_name, topic, i))
    for stamp_ns, _, topic, i in sorted(rows, key=lambda row: (row[0], row[1])):
        stamp = Time(sec=stamp_ns // 1_000_000_000, nanosec=stamp_ns % 1_000_000_000)
        cls = store.types[topic.msgtype]
        if topic is contract.CLOCK:
            message = cls(clock=stamp)
        else:
            table = topics[topic.name]
            fields = {name: _field(table[name][i]) for name in topic.fields}
            fields.update({name: extra[name](stamp_ns // dt_ns) for name in topic.extra})
            message = cls(header=Header(stamp=stamp, frame_id='world'), **fields)
        data = store.serialize_cdr(message, topic.msgtype)
        # rclpy's serializer pads a message to a multiple of 4 bytes; so do we, for equal bytes.
        bag.write(topic.bag_name, stamp_ns, bytes(data) + bytes(-len(data) % 4))
    bag.close()
    return Path(path)


def _field(value: Any) -> Any:
    if isinstance(value, str):   # numpy's str_ too
        return str(value)
    if isinstance(value, np.ndarray):
        return value.astype(np.uint8 if value.dtype == np.uint8 else np.float64)
    if isinstance(value, (np.bool_, bool)):
        return bool(value)
    return float(value)
