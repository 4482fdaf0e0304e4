"""The standard ROS 2 messages of a run (uam_sim.topics: STANDARD), serialized to CDR: one builder
for `uam export` (from a recorded run) and for the standard_topics node (live), so a bag gets the
same bytes either way (docs/viewing.md).

What is the model's comes from it (uam_sim.models.base.PlantModel, the methods VIEWING names): its
URDF's transforms, its joints and their efforts, the end-effector's orientation. Points and forces are in
the model's world axes (Dimensions.task: the planar model's x and z, the spatial model's x, y and z) and
go into the world's x, y, z with 0 on an axis the model lacks (the planar plane is y = 0).

Per step, from the state, the reference, and the thrust and wind of the interval that ends at
the state (as UamState.tau is):

- `joint_states`: the URDF's movable joints (model.joint_names: planar base_x, base_z, base_pitch,
  joint_1 ..; spatial the arm's joints only, the base being placed by /tf), positions and velocities
  of the true state; efforts: the model's base_effort at the interval's start (planar: the force and
  moment applied to the base in the world frame, (-U1 sin pitch + F_wx, U1 cos pitch + F_wz, U2);
  spatial: none) and the arm's torques;
- `uam/ee_pose`, `uam/ee_pose_reference` (frame `world`): the end-effector and its reference, both
  with the end-effector frame's orientation (the reference has none of its own), so that a pose
  error is the position error;
- `uam/ee_error` (frame `world`): the true end-effector error, the end-effector less its
  reference [m] (what the two poses differ by; the CLIK's `error` is its estimate);
- `uam/ee_wrench` (frame `world`): the impulse force on the end-effector [N].

And `/tf`, every transform of the URDF tree (model.frames), the URDF itself, and `uam/markers`: the
desired path and the end-effector's trace as two line strips in `world`.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np
from rosbags.typesys.store import Typestore

from uam_sim import topics as contract
from uam_sim.disturbances.base import in_space, world_indices
from uam_sim.models.base import VIEWING, WORLD, FrameTrack, PlantModel, PlantState
from uam_sim.models.registry import make_model
from uam_sim.params import ParameterError, UamParams, quoted
from uam_sim.vectors import Vector

MARKER_LINE = 0.004                           # [m] width of the drawn path and trace
MARKER_COLORS = {'desired path': (0.2, 0.75, 0.9), 'end-effector trace': (0.1, 0.3, 0.8)}

# The inputs of a step's messages, and the messages every step has.
INPUTS = (contract.STATE, contract.EE_REFERENCE, contract.THRUST, contract.DISTURBANCE)
PER_STEP = (contract.JOINT_STATES, *contract.EE_TRACKING, contract.EE_WRENCH)


@dataclasses.dataclass(frozen=True)
class StepValues:
    """What a step's standard messages are made of (SI units; see the module docstring)."""

    base_pose: np.ndarray        # the state's (Dimensions.base_pose)
    base_twist: np.ndarray       # (Dimensions.base_twist)
    q: np.ndarray                # (n,)
    dq: np.ndarray               # (n,)
    tau: np.ndarray              # (n,) over the interval that ends at the state
    ee_position: np.ndarray      # (t,) in the model's world axes (Dimensions.task) [m]
    reference: np.ndarray        # (t,) the reference position of the step [m]
    ee_force: np.ndarray         # (t,) on the end-effector [N]
    actuation: np.ndarray        # the step's actuation (Dimensions.actuation), acting over [t_k, t_k+1)
    wind_force: np.ndarray       # (t,) the step's wind force on the base, over [t_k, t_k+1) [N]


def drawn_model(params: UamParams) -> PlantModel:
    """The model of `params` if it gives what the standard topics, the live view, the export and the
    animation draw (the methods VIEWING names); a ParameterError naming plant.model otherwise (a model
    by import path may lack them)."""
    model = make_model(params)
    missing = [name for name in VIEWING if not callable(getattr(model, name, None))]
    if missing:
        raise ParameterError(f'plant.model: {quoted(params.model)} lacks what the standard topics, the live '
                             f"view, the export and the animation draw ({', '.join(missing)} of "
                             'uam_sim.models.base.PlantModel); its own topics are recorded and scored as any run\'s')
    return model


def check_drawn(params: UamParams) -> UamParams:
    """`params` if the standard topics (and the animation) draw its model (drawn_model); else a ParameterError."""
    drawn_model(params)
    return params


class StandardMessages:
    """Builds the standard messages of one run's plant with a typestore that knows their types.
    `step` is called once per step, in step order: a step's efforts are the thrust and wind of the
    step before (at t = 0, its own), which it keeps."""

    def __init__(self, store: Typestore, params: UamParams) -> None:
        self.store, self.types, self.params = store, store.types, params
        self.model = drawn_model(params)
        self.axes = world_indices(self.model.dimensions.task)     # the model's world axes in (x, y, z)
        self.names = list(self.model.joint_names())
        self._before: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None   # base pose, actuation, wind

    def in_space(self, values: Vector) -> tuple[float, float, float]:
        """A point or force in the model's world axes as (x, y, z), 0 on an axis the model lacks (in_space)."""
        x, y, z = in_space(np.asarray(values, dtype=float), self.axes).tolist()
        return x, y, z

    def serialize(self, message: Any, topic: contract.Topic) -> bytes:
        data = bytes(self.store.serialize_cdr(message, topic.msgtype))
        return data + bytes(-len(data) % 4)    # rclpy pads a message to 4 bytes; so do we, for equal bytes

    def header(self, stamp_ns: int, frame: str) -> Any:
        seconds, nanoseconds = divmod(stamp_ns, 1_000_000_000)
        time = self.types['builtin_interfaces/msg/Time'](sec=seconds, nanosec=nanoseconds)
        return self.types['std_msgs/msg/Header'](stamp=time, frame_id=frame)

    def vector(self, xyz: Vector) -> Any:
        return self.types['geometry_msgs/msg/Vector3'](x=float(xyz[0]), y=float(xyz[1]), z=float(xyz[2]))

    def point(self, values: Vector) -> Any:
        """A geometry_msgs/Point of a point in the model's world axes (in_space)."""
        x, y, z = self.in_space(values)
        return self.types['geometry_msgs/msg/Point'](x=x, y=y, z=z)

    def quaternion(self, xyzw: Vector) -> Any:
        return self.types['geometry_msgs/msg/Quaternion'](x=float(xyzw[0]), y=float(xyzw[1]), z=float(xyzw[2]),
                                                          w=float(xyzw[3]))

    def _pose(self, stamp_ns: int, position: np.ndarray, rotation: np.ndarray) -> Any:
        pose = self.types['geometry_msgs/msg/Pose'](position=self.point(position),
                                                    orientation=self.quaternion(rotation))
        return self.types[contract.EE_POSE.msgtype](header=self.header(stamp_ns, WORLD), pose=pose)

    def step(self, stamp_ns: int, v: StepValues) -> list[tuple[contract.Topic, bytes]]:
        """The messages of PER_STEP of one step, in that order."""
        now = (np.asarray(v.base_pose, dtype=float), np.asarray(v.actuation, dtype=float),
               np.asarray(v.wind_force, dtype=float))
        pose, actuation, wind = self._before or now
        self._before = now
        position, velocity = self.model.joint_state(PlantState(v.base_pose, v.base_twist, v.q, v.dq))
        joints = self.types[contract.JOINT_STATES.msgtype](
            header=self.header(stamp_ns, ''), name=self.names,
            position=np.asarray(position).astype(np.float64), velocity=np.asarray(velocity).astype(np.float64),
            effort=np.concatenate([self.model.base_effort(pose, actuation, wind), v.tau]).astype(np.float64))
        wrench = self.types['geometry_msgs/msg/Wrench'](force=self.vector(self.in_space(v.ee_force)),
                                                        torque=self.vector((0.0, 0.0, 0.0)))
        messages = (joints, *self._tracking(stamp_ns, v.base_pose, v.q, v.ee_position, v.reference),
                    self.types[contract.EE_WRENCH.msgtype](header=self.header(stamp_ns, WORLD), wrench=wrench))
        return [(topic, self.serialize(message, topic)) for topic, message in zip(PER_STEP, messages, strict=True)]

    def _tracking(self, stamp_ns: int, base_pose: Vector, q: Vector, ee_position: Vector,
                  reference: Vector) -> tuple[Any, Any, Any]:
        """The messages of EE_TRACKING: the end-effector's pose, its reference's, and the true error
        (end-effector less reference [m], world axes), from a state's base pose and joint positions, its
        end-effector position [m] and the step's reference [m] (in the model's world axes)."""
        rotation = self.model.ee_orientation(np.asarray(base_pose, dtype=float)[None],
                                             np.asarray(q, dtype=float)[None])[0]
        error = np.asarray(ee_position, dtype=float) - np.asarray(reference, dtype=float)
        return (self._pose(stamp_ns, np.asarray(ee_position), rotation),
                self._pose(stamp_ns, np.asarray(reference), rotation),
                self.types[contract.EE_ERROR.msgtype](header=self.header(stamp_ns, WORLD),
                                                      vector=self.vector(self.in_space(error))))

    def tracking(self, stamp_ns: int, base_pose: Vector, q: Vector, ee_position: Vector,
                 reference: Vector) -> list[tuple[contract.Topic, bytes]]:
        """The messages of EE_TRACKING of one step, serialized (those of `step`; for the live view)."""
        messages = self._tracking(stamp_ns, base_pose, q, ee_position, reference)
        return [(topic, self.serialize(message, topic))
                for topic, message in zip(contract.EE_TRACKING, messages, strict=True)]

    def tf(self, stamp_ns: int, base_pose: Vector, q: Vector) -> bytes:
        """/tf with every transform of the URDF tree in one state."""
        tracks = self.model.frames(np.asarray(base_pose, dtype=float)[None], np.asarray(q, dtype=float)[None])
        message = self.types[contract.TF.msgtype](transforms=[self._transform(stamp_ns, t) for t in tracks])
        return self.serialize(message, contract.TF)

    def _transform(self, stamp_ns: int, track: FrameTrack) -> Any:
        transform = self.types['geometry_msgs/msg/Transform'](translation=self.vector(track.translation[0]),
                                                              rotation=self.quaternion(track.rotation[0]))
        return self.types['geometry_msgs/msg/TransformStamped'](header=self.header(stamp_ns, track.parent),
                                                                 child_frame_id=track.child, transform=transform)

    def markers(self, stamp_ns: int, path: np.ndarray, trace: np.ndarray) -> bytes:
        """uam/markers: the desired path and the end-effector trace ((K, t) points in the model's world axes each)."""
        types = self.types
        marker: Any = types['visualization_msgs/msg/Marker']     # its constants are class attributes
        identity = types['geometry_msgs/msg/Pose'](position=types['geometry_msgs/msg/Point'](x=0.0, y=0.0, z=0.0),
                                                   orientation=self.quaternion((0.0, 0.0, 0.0, 1.0)))
        strips = []
        for i, (name, points) in enumerate(zip(MARKER_COLORS, (path, trace), strict=True)):
            strips.append(marker(
                header=self.header(stamp_ns, WORLD), ns=name, id=i, type=marker.LINE_STRIP, action=marker.ADD,
                pose=identity, scale=self.vector((MARKER_LINE, 0.0, 0.0)),
                color=types['std_msgs/msg/ColorRGBA'](r=MARKER_COLORS[name][0], g=MARKER_COLORS[name][1],
                                                      b=MARKER_COLORS[name][2], a=1.0),
                lifetime=types['builtin_interfaces/msg/Duration'](sec=0, nanosec=0), frame_locked=False,
                points=[self.point(p) for p in points],
                colors=[], texture_resource='',
                texture=types['sensor_msgs/msg/CompressedImage'](header=self.header(0, ''), format='',
                                                                 data=np.zeros(0, np.uint8)),
                uv_coordinates=[], text='', mesh_resource='',
                mesh_file=types['visualization_msgs/msg/MeshFile'](filename='', data=np.zeros(0, np.uint8)),
                mesh_use_embedded_materials=False))
        return self.serialize(types[contract.MARKERS.msgtype](markers=strips), contract.MARKERS)

    def description(self, urdf: str) -> bytes:
        """robot_description: the URDF text as a std_msgs/String."""
        message = self.types[contract.ROBOT_DESCRIPTION.msgtype](data=urdf)
        return self.serialize(message, contract.ROBOT_DESCRIPTION)
