"""`uam export BAG`: a recorded run with standard ROS 2 messages beside its own (uam_sim.topics,
STANDARD; docs/viewing.md), so that evo, Foxglove and RViz read it.

The new bag holds every message of the recording as it was, and, derived from the recorded
state, reference, thrust and disturbance, on the same simulated stamps:

- `robot_description` (std_msgs/String, at t = 0): the URDF of the run's plant;
- `joint_states` (sensor_msgs/JointState, every step): the URDF's joints (base_x, base_z,
  base_pitch, joint_1 ..), positions and velocities of the true state, efforts: the base's
  applied force and moment in the world frame (thrust and wind, -U1 sin pitch + F_wx,
  U1 cos pitch + F_wz, U2) and the arm's torques, each of the interval that ends at the state
  (as UamState.tau; at t = 0 the first step's);
- `uam/ee_pose`, `uam/ee_pose_reference` (geometry_msgs/PoseStamped in `world`, every step): the
  end-effector and its reference at (x, 0, z), both with the orientation of the last link (the
  reference has none of its own), so that a pose error is the position error;
- `uam/ee_wrench` (geometry_msgs/WrenchStamped in `world`, every step): the impulse force on the
  end-effector;
- `/tf` (tf2_msgs/TFMessage, at `tf_rate`): every transform of the URDF tree, world to
  end_effector (uam_sim.model.frames).
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
from rosbags.rosbag2 import Reader
from rosbags.typesys.store import Typestore

from uam_bringup.run_info import METADATA_KEY
from uam_bringup.scoring.bag_reader import Recording, read_recording
from uam_sim import topics as contract
from uam_sim.model.frames import FrameTrack, end_effector_angle, frame_tracks, plane_quaternion
from uam_sim.model.urdf import WORLD, joint_names, urdf
from uam_sim.params import ParameterError
from uam_sim.recording.bag import BagWriter, message_dir, project_typestore
from uam_sim.vectors import Vector

TF_RATE = 100.0          # [Hz] what a viewer needs; crazyswarm2 settled on the same

Message = tuple[int, str, bytes]    # (stamp [ns], bag topic name, CDR)


class _Messages:
    """Builds and serializes the standard messages with the bag's typestore."""

    def __init__(self, store: Typestore) -> None:
        self.store = store
        self.types = store.types

    def serialize(self, message: Any, topic: contract.Topic) -> bytes:
        data = bytes(self.store.serialize_cdr(message, topic.msgtype))
        return data + bytes(-len(data) % 4)    # rclpy pads to 4 bytes; bags of the graph do too

    def header(self, stamp_ns: int, frame: str) -> Any:
        seconds, nanoseconds = divmod(stamp_ns, 1_000_000_000)
        time = self.types['builtin_interfaces/msg/Time'](sec=seconds, nanosec=nanoseconds)
        return self.types['std_msgs/msg/Header'](stamp=time, frame_id=frame)

    def vector(self, xyz: Vector) -> Any:
        return self.types['geometry_msgs/msg/Vector3'](x=float(xyz[0]), y=float(xyz[1]), z=float(xyz[2]))

    def quaternion(self, xyzw: Vector) -> Any:
        return self.types['geometry_msgs/msg/Quaternion'](x=float(xyzw[0]), y=float(xyzw[1]), z=float(xyzw[2]),
                                                          w=float(xyzw[3]))

    def pose(self, stamp_ns: int, position: np.ndarray, rotation: np.ndarray) -> Any:
        point = self.types['geometry_msgs/msg/Point'](x=float(position[0]), y=0.0, z=float(position[1]))
        pose = self.types['geometry_msgs/msg/Pose'](position=point, orientation=self.quaternion(rotation))
        return self.types[contract.EE_POSE.msgtype](header=self.header(stamp_ns, WORLD), pose=pose)


def _aligned(recording: Recording) -> tuple[np.ndarray, dict[str, dict[str, np.ndarray]]]:
    """The steps every needed topic has, and each topic's fields at those steps."""
    needed = (contract.STATE, contract.EE_REFERENCE, contract.THRUST, contract.DISTURBANCE)
    steps = recording.topics[contract.STATE.name]['step']
    for topic in needed[1:]:
        steps = np.intersect1d(steps, recording.topics[topic.name]['step'])
    if not len(steps):
        raise ParameterError(f'{recording.path}: no step has the state, reference, thrust and disturbance together')
    tables = {}
    for topic in needed:
        table = recording.topics[topic.name]
        index = np.searchsorted(table['step'], steps)
        tables[topic.name] = {name: np.asarray(table[name])[index] for name in topic.fields}
    return steps, tables


def standard_messages(recording: Recording, store: Typestore, tf_rate: float = TF_RATE) -> Iterator[Message]:
    """Every message of the STANDARD topics for a recorded run (see the module docstring)."""
    if recording.run_info is None:
        raise ParameterError(f'{recording.path}: the bag has no run info, so its plant (and URDF) is unknown')
    scenario = recording.run_info.scenario
    build = _Messages(store)
    steps, tables = _aligned(recording)
    dt_ns = int(round(scenario.dt * 1e9))
    stamps = steps.astype(np.int64) * dt_ns
    state, reference = tables[contract.STATE.name], tables[contract.EE_REFERENCE.name]
    thrust, disturbance = tables[contract.THRUST.name], tables[contract.DISTURBANCE.name]
    n = state['q'].shape[1]

    description = store.types[contract.ROBOT_DESCRIPTION.msgtype](data=urdf(scenario.plant, scenario.wind))
    yield 0, contract.ROBOT_DESCRIPTION.bag_name, build.serialize(description, contract.ROBOT_DESCRIPTION)

    # The efforts of the interval that ends at each state: the commands of the step before.
    before = np.maximum(np.arange(len(steps)) - 1, 0)
    pitch = state['base_pose'][:, 2]
    u1, u2, wind = thrust['u1'][before], thrust['u2'][before], disturbance['wind_force'][before]
    base_force = np.column_stack([-u1 * np.sin(pitch[before]) + wind[:, 0], u1 * np.cos(pitch[before]) + wind[:, 1],
                                  u2])
    positions = np.hstack([state['base_pose'], state['q']])
    velocities = np.hstack([state['base_twist'], state['dq']])
    efforts = np.hstack([base_force, state['tau']])
    names = list(joint_names(n))
    rotation = plane_quaternion(end_effector_angle(state['base_pose'], state['q']))
    joint_state = store.types[contract.JOINT_STATES.msgtype]
    wrench = store.types['geometry_msgs/msg/Wrench']
    wrench_stamped = store.types[contract.EE_WRENCH.msgtype]
    for i, stamp in enumerate(stamps.tolist()):
        yield stamp, contract.JOINT_STATES.bag_name, build.serialize(joint_state(
            header=build.header(stamp, ''), name=names, position=positions[i], velocity=velocities[i],
            effort=efforts[i]), contract.JOINT_STATES)
        yield stamp, contract.EE_POSE.bag_name, build.serialize(
            build.pose(stamp, state['ee_position'][i], rotation[i]), contract.EE_POSE)
        yield stamp, contract.EE_POSE_REFERENCE.bag_name, build.serialize(
            build.pose(stamp, reference['position'][i], rotation[i]), contract.EE_POSE_REFERENCE)
        force = disturbance['ee_force'][i]
        yield stamp, contract.EE_WRENCH.bag_name, build.serialize(wrench_stamped(
            header=build.header(stamp, WORLD), wrench=wrench(force=build.vector((force[0], 0.0, force[1])),
                                                             torque=build.vector((0.0, 0.0, 0.0)))), contract.EE_WRENCH)
    every = max(1, int(round(1.0 / (tf_rate * scenario.dt))))
    picked = np.arange(0, len(steps), every)
    tracks = frame_tracks(scenario.plant, state['base_pose'][picked], state['q'][picked])
    for row, stamp in enumerate(stamps[picked].tolist()):
        yield stamp, contract.TF.bag_name, build.serialize(
            store.types[contract.TF.msgtype](transforms=[_transform(build, stamp, track, row) for track in tracks]),
            contract.TF)


def _transform(build: _Messages, stamp: int, track: FrameTrack, row: int) -> Any:
    transform = build.types['geometry_msgs/msg/Transform'](translation=build.vector(track.translation[row]),
                                                           rotation=build.quaternion(track.rotation[row]))
    return build.types['geometry_msgs/msg/TransformStamped'](header=build.header(stamp, track.parent),
                                                              child_frame_id=track.child, transform=transform)


def export(bag: Path, out: Path, tf_rate: float = TF_RATE) -> Path:
    """Write the bag at `out`: every message of `bag`, and the standard topics derived from it."""
    if not 1.0 <= tf_rate <= 10_000.0:
        raise ParameterError(f'--tf-rate: {tf_rate:g} Hz is outside the allowed range [1, 10000]')
    if out.exists():
        raise ParameterError(f'--out: {out} exists; name a new directory')
    recording = read_recording(bag)
    store = project_typestore(message_dir())
    messages: list[Message] = list(standard_messages(recording, store, tf_rate))
    with Reader(bag) as reader:
        recorded = {connection.topic: connection.msgtype for connection in reader.connections}
        messages += [(stamp, connection.topic, bytes(data)) for connection, stamp, data in reader.messages()]
    assert recording.run_info is not None     # standard_messages has checked it
    topics = {**recorded, **{topic.bag_name: topic.msgtype for topic in contract.STANDARD}}
    writer = BagWriter(out, topics, store, {METADATA_KEY: recording.run_info.to_yaml()})
    try:
        for stamp, name, data in sorted(messages, key=lambda message: (message[0], message[1])):
            writer.write(name, stamp, data)
    finally:
        writer.close()
    return out
