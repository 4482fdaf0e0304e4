"""The planar model of the paper (plant.model: planar): the arm moves as commanded, the base obeys
Eq 5 (paper Sec 3, 4).

The joint acceleration given to `step` is applied exactly (the paper's servo; with
joint limits, the servo of servo.py decides it first). The base then follows the first block row of Eq 5,

    H_b x_b_ddot = F_b + J_b^T F_e - c_b - g_b - H_bm q_ddot,

with F_b the thrust U1 along the body z axis, the torque U2 (its actuation, (U1, U2)) and the wind force
on the base CoG; gravity acts on every body (g_b) and F_e on the end-effector.

Integration: classical 4th-order Runge-Kutta on (x_b, q, x_b_dot, q_dot) with
every input held over the step (zero-order hold, as a digital controller
applies it). The joint part is then integrated exactly (constant q_ddot), the
base part with a local error O(dt^5), global O(dt^4).
"""

from __future__ import annotations

import dataclasses
from typing import Any, ClassVar

import numpy as np

from uam_sim.model_error import InertialFactors
from uam_sim.models.base import Dimensions, FrameTrack, Observation, PlantInputs, PlantState
from uam_sim.models.compiled import ModelTerms
from uam_sim.models.planar import compiled as _compiled, frames, kernels  # noqa: F401 (_compiled: its compiled interface)
from uam_sim.models.planar.initial_condition import initial_condition
from uam_sim.models.planar.newton_euler import chain
from uam_sim.models.planar.snapshot import snapshot
from uam_sim.models.planar.urdf import END_EFFECTOR, joint_names, link_names, urdf
from uam_sim.models.start import InitialCondition, InitialParams
from uam_sim.params import ArmParams, JointLimits, ParameterError, UamParams, WindParams, quoted
from uam_sim.vectors import Vector

ACTUATION = ('u1', 'u2')   # thrust along the body z axis [N], torque on the base [N m]


class PlanarModel:
    """The plant's equations for one parameter set (the arithmetic: kernels.py); the
    PlantModel of uam_sim.models.base."""

    name: ClassVar[str] = 'planar'
    hover: ClassVar[str] = 'pid'    # its base controller (uam_sim.control.registry)

    def __init__(self, params: UamParams) -> None:
        if params.vehicle:
            raise ParameterError(f'plant.vehicle: the planar model is its plant.uav and plant.arm, got a vehicle file '
                                 f'{quoted(params.vehicle)} (a vehicle file is for plant.model: spatial)')
        self.params = params
        self.n = params.arm.n
        self.joint_limits: JointLimits = params.joint_limits
        self.reach = sum(params.arm.lengths)    # [m] the arm stretched out, joint 1 to the end-effector
        self.chain = chain(params)
        self.dimensions = Dimensions(
            base_pose=('x', 'z', 'pitch'), base_twist=('vx', 'vz', 'pitch_rate'), pose_tangent=('x', 'z', 'pitch'),
            task=('x', 'z'),
            momentum=('px', 'pz', 'K'), joints=self.n, actuation=ACTUATION, angular=frozenset(('pitch', 'pitch_rate')))

    def believed(self, factors: InertialFactors) -> PlanarModel:
        """The model with m_B, I_B, m_i and I_Gi times (1 + factor) (Table 5), the geometry as it is."""
        if factors.uav_axes.any():
            raise ParameterError('model_error.inertia_axes: the planar base inertia is one moment about y, it has no '
                                 'axes to turn; allowed 0 (a 3x3 error is for plant.model: spatial)')
        true = self.params
        uav = dataclasses.replace(true.uav, mass=true.uav.mass * (1 + factors.uav_mass),
                                  inertia=true.uav.inertia * (1 + factors.uav_inertia))
        arm = ArmParams(tuple(np.asarray(true.arm.masses) * (1 + factors.link_mass)),
                        tuple(np.asarray(true.arm.inertias) * (1 + factors.link_inertia)),
                        true.arm.lengths, true.arm.com_distances)
        return PlanarModel(dataclasses.replace(true, uav=uav, arm=arm))

    def initial_condition(self, initial: InitialParams) -> InitialCondition:
        """The run's start (paper Sec 4): at the posture initial.q, or solved for initial.ee_start (both in the
        x-z plane)."""
        return initial_condition(self.params, initial.in_the_plane(self.name))

    def description(self, wind: WindParams) -> str:
        """Its URDF (urdf.py)."""
        return urdf(self.params, wind)

    def at_rest(self, base_pose: Vector, q: Vector, actuation: Vector) -> PlantState:
        joints = np.asarray(q, float)
        return PlantState(np.asarray(base_pose, float), np.zeros(3), joints, np.zeros_like(joints))

    def displaced(self, base_pose: Vector, delta: np.ndarray) -> np.ndarray:
        """base_pose + delta: (x, z, pitch) is a vector space."""
        return np.asarray(base_pose) + delta

    def coordinates(self, base_pose: np.ndarray) -> np.ndarray:
        """The poses themselves: (x, z, pitch) are the scored coordinates."""
        return np.asarray(base_pose)

    def _arguments(self, state: PlantState, inputs: PlantInputs) -> tuple[Any, ...]:
        actuation, wind, ee = inputs.actuation, inputs.wind_force, inputs.ee_force
        return (self.chain.base, self.chain.links, state.base_pose, state.q, state.base_twist, state.dq,
                float(actuation[0]), float(actuation[1]), np.asarray(inputs.ddq, dtype=np.float64), float(wind[0]),
                float(wind[1]), float(ee[0]), float(ee[1]))

    def base_acceleration(self, state: PlantState, inputs: PlantInputs) -> np.ndarray:
        """x_b_ddot (3,) from the first block row of Eq 5 (see the module docstring)."""
        return np.array(kernels.base_acceleration(*self._arguments(state, inputs)))

    def step(self, state: PlantState, inputs: PlantInputs, dt: float) -> PlantState:
        """Advance the plant by dt [s]: RK4 with the inputs held over the step."""
        n = self.n
        end = kernels.rk4_step(*self._arguments(state, inputs), dt)
        return PlantState(end[:3], end[3 + n:6 + n], end[3:3 + n], end[6 + n:])

    def torque_map(self, state: PlantState, inputs: PlantInputs) -> tuple[np.ndarray, np.ndarray]:
        """(A (n, n), b (n,)): the joint torques tau = A q_ddot + b [N m] in `state` under the
        inputs' thrust and forces, for any joint acceleration q_ddot held over the step."""
        a, b = kernels.torque_map(*self._arguments(state, inputs))
        return a, b

    def observe(self, state: PlantState, inputs: PlantInputs) -> Observation:
        """Everything the plant publishes about `state` while `inputs` act on it."""
        return Observation(*kernels.observe(*self._arguments(state, inputs)))

    def terms(self, base_pose: Vector, q: Vector) -> ModelTerms:
        """The model terms of the configuration (base_pose, q) (snapshot.py, Eqs 3, 5, 6)."""
        return snapshot(self.params, base_pose, q)

    def base_position(self, state: PlantState) -> np.ndarray:
        """(x, z) of the base CoG [m]."""
        return state.base_pose[:2]

    def frames(self, base_pose: np.ndarray, q: np.ndarray) -> list[FrameTrack]:
        """The URDF's transforms, world -> base_x_link -> base_z_link -> base_link -> link_1 .. -> end_effector
        (frames.frame_tracks), for base poses (N, 3) = (x, z, pitch) and joint angles (N, n)."""
        return frames.frame_tracks(self.params, base_pose, q)

    def joint_names(self) -> tuple[str, ...]:
        """base_x, base_z, base_pitch, joint_1 .. joint_n: the base pose's coordinates, then the arm's."""
        return joint_names(self.n)

    def joint_state(self, state: PlantState) -> tuple[np.ndarray, np.ndarray]:
        """(x, z, pitch, q) and (vx, vz, pitch_rate, q_dot): the URDF's joint positions are the coordinates."""
        return np.concatenate([state.base_pose, state.q]), np.concatenate([state.base_twist, state.dq])

    def base_effort(self, base_pose: Vector, actuation: Vector, wind_force: Vector) -> np.ndarray:
        """The force [N] and moment [N m] on the base in world axes (frames.base_effort)."""
        return frames.base_effort(base_pose, actuation, wind_force)

    def ee_orientation(self, base_pose: np.ndarray, q: np.ndarray) -> np.ndarray:
        """The last link's axes: a rotation by pitch + q_1 + .. + q_n about -y (frames.plane_quaternion)."""
        return frames.plane_quaternion(frames.end_effector_angle(base_pose, q))

    def arm_frames(self) -> tuple[str, ...]:
        return (*link_names(self.n), END_EFFECTOR)
