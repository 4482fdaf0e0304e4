"""A rosbag2 directory (metadata.yaml + one .mcap) written from serialized messages.

MCAP profile `ros2`, message encoding `cdr`, schemas `ros2msg` with the full
message definitions (the project's own types included), so rosbags, `ros2 bag
info` and Foxglove decode every topic. rosbags writes the MCAP in chunks of about
1 MiB, so a recording cut off half-way holds everything up to its last chunk. Each chunk carries
the CRC-32 of its records and the data section its own (rosbags writes 0, "none"), so a reader
finds any byte changed since (uam_bringup.analysis.bag_reader).
The message timestamps are the messages' own stamps: simulated time.
"""

from __future__ import annotations

import zlib
from collections.abc import Mapping
from pathlib import Path

from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.rosbag2.storage_mcap import McapWriter
from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from rosbags.typesys.store import Typestore

from uam_sim.topics import QOS_DEPTH, RUN_INFO

# The QoS every graph topic is offered with (uam_sim.nodes.runtime.GRAPH_QOS).
_INFINITE = QosTime(sec=2147483647, nsec=4294967295)
OFFERED_QOS = (Qos(QosHistory.KEEP_LAST, QOS_DEPTH, QosReliability.RELIABLE, QosDurability.TRANSIENT_LOCAL,
                   _INFINITE, _INFINITE, QosLiveliness.AUTOMATIC, _INFINITE, False),)


MESSAGE_SOURCES = Path(__file__).resolve().parents[3] / 'uam_interfaces' / 'msg'


def message_dir() -> Path:
    """The uam_interfaces .msg files: the installed share directory, else the source tree."""
    try:
        from ament_index_python.packages import get_package_share_directory
        return Path(get_package_share_directory('uam_interfaces')) / 'msg'
    except (ImportError, LookupError, ValueError):
        return MESSAGE_SOURCES


def project_typestore(msg_dir: Path) -> Typestore:
    """Kilted's standard types plus uam_interfaces/msg/*.msg from `msg_dir`."""
    store = get_typestore(Stores.ROS2_KILTED)
    types = {}
    for path in sorted(Path(msg_dir).glob('*.msg')):
        types.update(get_types_from_msg(path.read_text(), f'uam_interfaces/msg/{path.stem}'))
    store.register(types)
    return store


_RECORD_START = 9          # an MCAP record's opcode (1 byte) and length (8)
_CHUNK_CRC_AT = 24         # the uncompressed CRC in a Chunk record: after its start, end and size (3 x 8)
_FOOTER_SIZE = 29          # opcode, length, summary start, summary offset start, summary CRC
_DATA_END_SIZE = 13        # opcode, length, data section CRC
_MAGIC_SIZE = 8


class _McapWriterWithCrcs(McapWriter):
    """rosbags' MCAP writer, with the CRCs it leaves 0 filled in: each chunk's as it is written,
    the data section's once the file is closed (from the magic to its DataEnd record, as the MCAP
    spec and the mcap library define it)."""

    def close_chunk(self) -> None:
        crc = zlib.crc32(self.chunk.bio.getbuffer())   # uncompressed: the bag's compression is none
        start = self.bio.tell()
        super().close_chunk()
        end = self.bio.tell()
        self.bio.seek(start + _RECORD_START + _CHUNK_CRC_AT)
        self.bio.write(crc.to_bytes(4, 'little'))
        self.bio.seek(end)

    def close(self, version: int, metadata: str) -> None:
        super().close(version, metadata)
        with self.path.open('r+b') as handle:
            handle.seek(-(_FOOTER_SIZE + _MAGIC_SIZE), 2)
            footer = handle.read(_FOOTER_SIZE)
            data_end = int.from_bytes(footer[_RECORD_START:_RECORD_START + 8], 'little') - _DATA_END_SIZE
            handle.seek(0)
            crc, remaining = 0, data_end
            while remaining:
                block = handle.read(min(remaining, 2**20))
                crc, remaining = zlib.crc32(block, crc), remaining - len(block)
            handle.seek(data_end + _RECORD_START)
            handle.write(crc.to_bytes(4, 'little'))


class _Writer(Writer):
    STORAGE_PLUGINS = {**Writer.STORAGE_PLUGINS, StoragePlugin.MCAP: _McapWriterWithCrcs}


class BagWriter:
    """Write serialized messages of known topics into a new rosbag2 MCAP directory."""

    def __init__(self, path: Path, topics: Mapping[str, str], typestore: Typestore,
                 custom_data: Mapping[str, str] | None = None) -> None:
        self.path = Path(path)
        self.typestore = typestore
        self._writer = _Writer(self.path, version=9, storage_plugin=StoragePlugin.MCAP)
        for key, value in (custom_data or {}).items():
            self._writer.set_custom_data(key, value)
        self._writer.open()
        self._connections = {topic: self._writer.add_connection(topic, msgtype, typestore=typestore,
                                                                serialization_format='cdr',
                                                                offered_qos_profiles=OFFERED_QOS)
                             for topic, msgtype in topics.items()}
        self.closed = False

    def write(self, topic: str, timestamp_ns: int, data: bytes | memoryview) -> None:
        self._writer.write(self._connections[topic], timestamp_ns, data)

    def write_run_info(self, text: str) -> None:
        """The run's scenario, parameters and revision as a std_msgs/String at t = 0."""
        name = RUN_INFO.bag_name
        if name not in self._connections:
            self._connections[name] = self._writer.add_connection(
                name, RUN_INFO.msgtype, typestore=self.typestore, serialization_format='cdr',
                offered_qos_profiles=OFFERED_QOS)
        message = self.typestore.types[RUN_INFO.msgtype](data=text)
        self.write(name, 0, self.typestore.serialize_cdr(message, RUN_INFO.msgtype))

    def close(self) -> None:
        if not self.closed:
            self._writer.close()
            self.closed = True
