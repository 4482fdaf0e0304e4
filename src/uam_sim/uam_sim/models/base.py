"""The plant-model interface: what the simulation, the nodes, recording and the controllers ask
of a plant model, and the state and inputs it works on (docs/architecture.md, "Plant models").

A model is one object built from the plant's parameters (`uam_sim.models.registry.make_model`,
by the scenario key `plant.model`): its dimensions, its compiled data for the controllers'
kernels (`chain`, dispatched by uam_sim.models.compiled), and its algorithms, as pinocchio's
Model carries its dimensions and the algorithms work on the matrices it returns.
"""

from __future__ import annotations

import dataclasses
from typing import Any, ClassVar, NamedTuple, Protocol

import numpy as np

from uam_sim.model_error import InertialFactors
from uam_sim.models.compiled import ModelTerms
from uam_sim.models.start import InitialCondition, InitialParams
from uam_sim.params import JointLimits, UamParams, WindParams
from uam_sim.vectors import Vector

NO_ACTUATORS = np.zeros(0)   # the actuator state of a model without actuator dynamics (never written to)


@dataclasses.dataclass(slots=True)
class PlantState:
    """State of the plant at one instant (SI units, angles in rad)."""

    base_pose: np.ndarray    # the model's base coordinates (Dimensions.base_pose)
    base_twist: np.ndarray   # their rates (Dimensions.base_twist)
    q: np.ndarray            # (n,)
    dq: np.ndarray           # (n,)
    actuators: np.ndarray = dataclasses.field(default_factory=lambda: NO_ACTUATORS)
                             # the model's actuator states: the spatial model's rotor thrusts under motor
                             # lag [N]; empty for a model whose actuation acts at once


@dataclasses.dataclass(slots=True)
class PlantInputs:
    """What acts on the plant during one step, held constant over it."""

    actuation: np.ndarray   # the model's actuation, named by Dimensions.actuation (planar: U1 [N], U2 [N m])
    ddq: np.ndarray         # joint accelerations [rad/s^2]
    wind_force: np.ndarray  # on the base CoG [N]
    ee_force: np.ndarray    # on the end-effector [N]


@dataclasses.dataclass(slots=True)
class Observation:
    """Ground truth derived from a state and the inputs acting on it (UamState fields)."""

    base_acceleration: np.ndarray   # the base twist's rate
    tau: np.ndarray                 # joint torques of the prescribed motion [N m]
    ee_position: np.ndarray         # (t,)
    ee_velocity: np.ndarray         # (t,)
    cog_position: np.ndarray        # the whole system's CoG [m]
    momentum: np.ndarray            # (m,) about the base CoG


WORLD = 'world'     # the fixed frame at the root of every model's URDF tree (z up)


@dataclasses.dataclass(frozen=True)
class FrameTrack:
    """One transform of a model's URDF tree over the steps of a run: the child frame in its parent's, as
    TF carries it (what robot_state_publisher computes from the joint positions; PlantModel.frames)."""

    parent: str
    child: str
    translation: np.ndarray     # (N, 3) the child's origin in the parent frame [m]
    rotation: np.ndarray        # (N, 4) the child's axes in the parent's, unit quaternion (x, y, z, w) (ROS order)


def world_placements(tracks: list[FrameTrack], root: str = WORLD) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Each frame's (origin (N, 3) [m], rotation matrix (N, 3, 3), its axes in world axes) in the frame
    `root`, composed along the tree of `tracks` (each track's parent before it, as PlantModel.frames gives them)."""
    steps = len(tracks[0].translation)
    placed = {root: (np.zeros((steps, 3)), np.tile(np.eye(3), (steps, 1, 1)))}
    for track in tracks:
        position, rotation = placed[track.parent]
        x, y, z, w = np.asarray(track.rotation, dtype=float).T
        local = np.stack([np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
                          np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
                          np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1)], -2)
        placed[track.child] = (position + np.einsum('nij,nj->ni', rotation, track.translation), rotation @ local)
    return placed


class Dimensions(NamedTuple):
    """The names of a model's coordinates, which size every array of its messages and records."""

    base_pose: tuple[str, ...]     # e.g. ('x', 'z', 'pitch')
    base_twist: tuple[str, ...]    # e.g. ('vx', 'vz', 'pitch_rate')
    pose_tangent: tuple[str, ...]  # a small displacement of the pose (PlantModel.displaced): the pose's
                                   # own coordinates where they are a vector space, e.g. ('x', 'z', 'pitch');
                                   # position and rotation vector where an attitude lives on SO(3)
    task: tuple[str, ...]          # the end-effector's coordinates, e.g. ('x', 'z'): the model's world axes, names
                                   # of ('x', 'y', 'z'), in which the wind and end-effector forces are given too
    momentum: tuple[str, ...]      # e.g. ('px', 'pz', 'K')
    joints: int
    actuation: tuple[str, ...]     # what the base controller commands, e.g. ('u1', 'u2'): thrust [N], torque [N m]
    angular: frozenset[str]        # the base coordinates (pose, its tangent, twist) that are angles [rad] or
                                   # rates [rad/s]


class PlantModel(Protocol):
    """A plant model (docs/architecture.md, "Plant models"); the planar one is
    uam_sim.models.planar.model.PlanarModel."""

    name: ClassVar[str]           # its value of plant.model
    hover: ClassVar[str]          # the base controller that holds it (uam_sim.control.registry)
    dimensions: Dimensions
    chain: Any                    # its compiled data, a NamedTuple of its own type (models/compiled.py)
    joint_limits: JointLimits     # the servo's limits, one entry a joint (plant.joint_limits, or the model's own)
    reach: float                  # [m] the arm stretched out, joint 1 to the end-effector (the singularity scale)

    def __init__(self, params: UamParams) -> None:
        """The model of the plant `params` (the scenario's `plant` section)."""

    def believed(self, factors: InertialFactors) -> PlantModel:
        """The model a controller believes in: its inertial parameters times (1 + factor) (Table 5)."""

    def initial_condition(self, initial: InitialParams) -> InitialCondition:
        """The state a run of the scenario section `initial` starts from, and its hover command."""

    def description(self, wind: WindParams) -> str:
        """Its URDF (robot_description, the viewers' model), the base drawn as the body the wind acts on."""

    def at_rest(self, base_pose: Vector, q: Vector, actuation: Vector) -> PlantState:
        """The state at (base_pose, q) with every rate zero, its actuators settled to `actuation`."""

    def displaced(self, base_pose: Vector, delta: np.ndarray) -> np.ndarray:
        """The pose `base_pose` moved by the small displacement `delta` (Dimensions.pose_tangent): what
        the sensor's noise does to a pose."""

    def coordinates(self, base_pose: np.ndarray) -> np.ndarray:
        """Base poses (k, len(base_pose)) in the coordinates Dimensions.pose_tangent names (k, len(pose_tangent)):
        what scoring and plots read (the pose itself where it is a vector space)."""

    def step(self, state: PlantState, inputs: PlantInputs, dt: float) -> PlantState:
        """The state dt [s] later with `inputs` held over the step."""

    def observe(self, state: PlantState, inputs: PlantInputs) -> Observation:
        """Everything the plant publishes about `state` while `inputs` act on it."""

    def torque_map(self, state: PlantState, inputs: PlantInputs) -> tuple[np.ndarray, np.ndarray]:
        """(A, b): the joint torques tau = A q_ddot + b in `state` under `inputs` (the servo's rule 4)."""

    def terms(self, base_pose: Vector, q: Vector) -> ModelTerms:
        """J_b, J, H_b, H_bm, the end-effector and the link CoGs of a configuration."""

    def base_position(self, state: PlantState) -> np.ndarray:
        """The base CoG's position [m] (what the divergence check measures)."""

    # What the viewers ask (uam_sim.recording.standard: /tf, joint_states, the end-effector's pose; uam animate):
    # VIEWING names these methods.

    def frames(self, base_pose: np.ndarray, q: np.ndarray) -> list[FrameTrack]:
        """Every transform of its URDF tree (`description`) from `world`, parent to child, each parent's
        track before its children's, for the states (base_pose (N, len(base_pose)), q (N, n))."""

    def joint_names(self) -> tuple[str, ...]:
        """The URDF's movable joints, in the order of joint_state's arrays (sensor_msgs/JointState)."""

    def joint_state(self, state: PlantState) -> tuple[np.ndarray, np.ndarray]:
        """(positions, velocities) of the URDF's movable joints (joint_names) in `state` [m or rad, m/s or rad/s]."""

    def base_effort(self, base_pose: Vector, actuation: Vector, wind_force: Vector) -> np.ndarray:
        """The generalized forces [N or N m] that the actuation and the wind force apply to the URDF's base joints
        (the first of joint_names that are not the arm's) at `base_pose`; empty where the base is no joint."""

    def ee_orientation(self, base_pose: np.ndarray, q: np.ndarray) -> np.ndarray:
        """(N, 4) the end-effector frame's axes in world axes, unit quaternions (x, y, z, w), for the states
        (base_pose (N, len(base_pose)), q (N, n))."""

    def arm_frames(self) -> tuple[str, ...]:
        """The frames of `frames` the drawn arm joins, from the base to the end-effector (uam animate)."""


VIEWING = ('frames', 'joint_names', 'joint_state', 'base_effort', 'ee_orientation', 'arm_frames')
