"""A live view of a running graph in Foxglove, with no ROS install on the viewing side: a
Foxglove WebSocket server (foxglove-sdk) on 127.0.0.1, fed by the recorder with what it records
(docs/viewing.md, "Live").

Every `every`-th step of the forwarded topics goes out as it is (CDR, schema `ros2msg`, the
message definitions of the bag), so Foxglove decodes them as it decodes the bag; `uam/ee_pose`,
`uam/ee_pose_reference` and `uam/ee_error` (the true end-effector error) are built from that
step's state and reference as `uam export` builds them (uam_sim.recording.standard); `/tf` carries
the URDF's frames of that step's state (the plant model's `frames`) as foxglove FrameTransforms,
`uam/markers` the desired path and the end-effector's trace so far (every tenth such step), and
`/robot_description` the URDF (the plant's, relayed), sent again to each client that subscribes.
The server broadcasts the simulated time. A client may publish impulse requests on `/uam/impulse` (JSON with
the fields of uam_interfaces/ImpulseRequest); they are handed to `on_impulse`.
"""

from __future__ import annotations

import json
import logging
import sys
from collections.abc import Callable
from typing import Any

import foxglove
import numpy as np
from foxglove import Capability, Channel, Schema
from foxglove.channels import FrameTransformsChannel
from foxglove.messages import FrameTransform, FrameTransforms, Quaternion, Timestamp, Vector3
from foxglove.websocket import StatusLevel
from rosbags.typesys.store import Typestore

from uam_sim import topics as contract
from uam_sim.models.base import FrameTrack
from uam_sim.params import ParameterError, UamParams, check_number, quoted
from uam_sim.recording.standard import StandardMessages

PORT = 8765               # Foxglove's default
HOST = '127.0.0.1'        # this host only, as the graph's DDS traffic
FORWARDED = (contract.STATE, contract.EE_REFERENCE, contract.CLIK_STATUS, contract.THRUST, contract.DISTURBANCE)
IMPULSE_FIELDS = contract.IMPULSE_APPLIED.fields   # what a client's request may hold
MARKER_EVERY = 10         # shown states between two updates of the path and trace
REFUSED_STATUS = 'uam-impulse-refused'   # the id of the status a refused request gets (a new one replaces it)
# Every topic the server offers (SERVED) and takes from clients (TAKEN): what a layout may name.
SERVED = (*FORWARDED, *contract.EE_TRACKING, contract.TF, contract.MARKERS, contract.ROBOT_DESCRIPTION)
TAKEN = (contract.IMPULSE,)


def address(port: int) -> str:
    """The viewer's WebSocket address on `port`, as Foxglove's "Open connection" takes it."""
    return f'ws://{HOST}:{port}'


def _timestamp(stamp_ns: int) -> Timestamp:
    seconds, nanoseconds = divmod(stamp_ns, 1_000_000_000)
    return Timestamp(sec=seconds, nsec=nanoseconds)


def _frame_transform(stamp: Timestamp, track: FrameTrack) -> FrameTransform:
    """The first (only) step of a track as a foxglove FrameTransform."""
    (x, y, z), (qx, qy, qz, qw) = track.translation[0].tolist(), track.rotation[0].tolist()
    return FrameTransform(timestamp=stamp, parent_frame_id=track.parent, child_frame_id=track.child,
                          translation=Vector3(x=x, y=y, z=z), rotation=Quaternion(x=qx, y=qy, z=qz, w=qw))


def impulse_request(data: bytes) -> dict[str, Any]:
    """The fields of an ImpulseRequest from a client's JSON: an object with some of IMPULSE_FIELDS,
    numbers as numbers (JSON has one number type: `12` means 12.0; `true` is not one), the profile
    as text; anything else is refused naming the field."""
    try:
        request = json.loads(data)
    except ValueError as error:     # UnicodeDecodeError and JSONDecodeError are ValueErrors
        raise ParameterError(f'not JSON: {error}') from None
    if not isinstance(request, dict):
        raise ParameterError(f'expected a JSON object with fields of {", ".join(IMPULSE_FIELDS)}, '
                             f'got {quoted(request)}')
    unknown = sorted(set(request) - set(IMPULSE_FIELDS) - {'header'})   # the plant stamps it: a header is ignored
    if unknown:
        raise ParameterError(f'unknown field {quoted(unknown[0])}; allowed: {", ".join(IMPULSE_FIELDS)}')
    profile = request.get('profile', '')
    if not isinstance(profile, str):
        raise ParameterError(f'impulse.profile: expected text, got {quoted(profile)}')
    return {name: profile if name == 'profile' else check_number(f'impulse.{name}', value)
            for name, value in request.items() if name != 'header'}


class _Listener(foxglove.ServerListener):
    """Impulse requests from clients, and the URDF again for each new subscriber."""

    def __init__(self, view: LiveView) -> None:
        self.view = view
        self.client_topics: dict[tuple[int, int], str] = {}

    def on_subscribe(self, client: Any, channel: Any) -> None:
        if channel.topic == contract.ROBOT_DESCRIPTION.bag_name:
            self.view.send_description()

    def on_client_advertise(self, client: Any, channel: Any) -> None:
        self.client_topics[(client.id, channel.id)] = channel.topic

    def on_message_data(self, client: Any, client_channel_id: int, data: bytes) -> None:
        if self.client_topics.get((client.id, client_channel_id)) != contract.IMPULSE.bag_name:
            return
        try:
            fields = impulse_request(data)
        except ParameterError as error:
            logging.getLogger(__name__).warning('impulse request from Foxglove refused: %s', error)
            print(f'recorder: impulse request from Foxglove refused: {error}', file=sys.stderr, flush=True)
            self.view.refused(f'{contract.IMPULSE.bag_name} refused: {error}')
            return
        self.view.on_impulse(fields)


class LiveView:
    """The server and its channels; `forward` and `state` are called by the recorder per message."""

    def __init__(self, port: int, store: Typestore, names: dict[contract.Topic, str], params: UamParams,
                 every: int, on_impulse: Callable[[dict[str, Any]], None]) -> None:
        self.params, self.every, self.on_impulse = params, every, on_impulse
        self._description = ''
        self.channels = {topic: self._raw_channel(names[topic], topic.msgtype, store) for topic in FORWARDED}
        self.description_channel = self._raw_channel(contract.ROBOT_DESCRIPTION.bag_name,
                                                     contract.ROBOT_DESCRIPTION.msgtype, store)
        self.tf = FrameTransformsChannel(contract.TF.bag_name)
        self.markers = self._raw_channel(contract.MARKERS.bag_name, contract.MARKERS.msgtype, store)
        self.tracking = {topic: self._raw_channel(topic.bag_name, topic.msgtype, store)
                         for topic in contract.EE_TRACKING}
        self._states: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}   # by stamp, awaiting the reference
        self._references: dict[int, np.ndarray] = {}                               # by stamp, awaiting the state
        self._build = StandardMessages(store, params)
        self._path: list[np.ndarray] = []
        self._trace: list[np.ndarray] = []
        self.server = foxglove.start_server(name='uam', host=HOST, port=port, server_listener=_Listener(self),
                                            capabilities=[Capability.ClientPublish, Capability.Time],
                                            supported_encodings=['json'])

    @staticmethod
    def _raw_channel(name: str, msgtype: str, store: Typestore) -> Channel:
        definition, _ = store.generate_msgdef(msgtype, ros_version=2)
        return Channel(name, schema=Schema(name=msgtype, encoding='ros2msg', data=definition.encode()),
                       message_encoding='cdr')

    @property
    def port(self) -> int:
        return int(self.server.port)

    def due(self, step: int) -> bool:
        return step % self.every == 0

    def forward(self, topic: contract.Topic, stamp_ns: int, data: bytes) -> None:
        """A recorded message of a FORWARDED topic, as it is."""
        self.channels[topic].log(bytes(data), log_time=stamp_ns)

    def reference(self, stamp_ns: int, position: np.ndarray) -> None:
        """The reference position [m] (the model's world axes) of a shown step: the desired path so far, and with the
        step's state the end-effector's messages."""
        position = np.asarray(position, dtype=float)
        self._path.append(position)
        state = self._states.pop(stamp_ns, None)
        if state is None:
            self._references[stamp_ns] = position
        else:
            self._track(stamp_ns, *state, position)

    def _track(self, stamp_ns: int, base_pose: np.ndarray, q: np.ndarray, ee_position: np.ndarray,
               reference: np.ndarray) -> None:
        for topic, data in self._build.tracking(stamp_ns, base_pose, q, ee_position, reference):
            self.tracking[topic].log(data, log_time=stamp_ns)

    def state(self, stamp_ns: int, base_pose: np.ndarray, q: np.ndarray, ee_position: np.ndarray) -> None:
        """The frames of one state on /tf, the simulated time, with the step's reference the
        end-effector's messages, and now and then the path and trace (SI units: m, rad)."""
        self._trace.append(np.asarray(ee_position, dtype=float))
        reference = self._references.pop(stamp_ns, None)
        if reference is None:
            self._states[stamp_ns] = (np.asarray(base_pose), np.asarray(q), self._trace[-1])
        else:
            self._track(stamp_ns, np.asarray(base_pose), np.asarray(q), self._trace[-1], reference)
        if len(self._trace) % MARKER_EVERY == 1:
            path, trace = np.array(self._path).reshape(-1, len(self._build.axes)), np.array(self._trace)
            self.markers.log(self._build.markers(stamp_ns, path, trace), log_time=stamp_ns)
        stamp = _timestamp(stamp_ns)
        tracks = self._build.model.frames(np.asarray(base_pose, dtype=float)[None], np.asarray(q, dtype=float)[None])
        transforms = [_frame_transform(stamp, track) for track in tracks]
        self.tf.log(FrameTransforms(transforms=transforms), log_time=stamp_ns)
        self.server.broadcast_time(stamp_ns)

    def set_description(self, urdf: str) -> None:
        self._description = urdf
        self.send_description()

    def send_description(self) -> None:
        if not self._description:
            return
        self.description_channel.log(self._build.description(self._description))

    def refused(self, reason: str) -> None:
        """A refused impulse request (here or by the plant) to the clients, whose Problems panel shows it: the
        request may have been theirs. One status at a time (REFUSED_STATUS): a new refusal replaces it."""
        self.server.publish_status(reason, StatusLevel.Error, REFUSED_STATUS)

    def close(self) -> None:
        self.server.stop()
