"""The spatial plant (plant.model: spatial; docs/spatial_model.md): a rigid base with rotors, free in
space, carrying a serial arm whose joints move as commanded while the base obeys its six rows of the
dynamics,

    H_bb xi_b_ddot = Q_b(rotors, wind, F_e) - H_bm q_ddot - b_b,

integrated by RK4 with every input held over the step and the attitude on SO(3) (kernels.rk4_step).

State: base pose (x, y, z, qw, qx, qy, qz), the base CoG in the world and the attitude quaternion in
the order (w, x, y, z); base twist (vx, vy, vz, wx, wy, wz), the CoG's velocity in world axes and the
angular velocity in base axes. Actuation: the body wrench (thrust along base z [N], tau_x, tau_y, tau_z
[N m] about the base CoG) allocated to the rotors within their limits (rotors.py), or the rotor thrusts
themselves (plant.actuation: rotors). Wind: a force on the base CoG (world, 3); end-effector force
(world, 3). Momentum: (P, L) with L about the base CoG, world axes, as the planar model's.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any, ClassVar

import numpy as np

from uam_sim.model_error import InertialFactors
from uam_sim.models.base import NO_ACTUATORS, Dimensions, FrameTrack, Observation, PlantInputs, PlantState
from uam_sim.models.compiled import ModelTerms
from uam_sim.models.spatial import compiled as _compiled, frames, kernels  # noqa: F401 (_compiled: its compiled interface)
from uam_sim.models.spatial.chain import build
from uam_sim.models.spatial.params import ArmJoint, Matrix3, SpatialArm, SpatialParams
from uam_sim.models.spatial.rotations import matrix_quaternion, quaternion_rpy, rpy_matrix
from uam_sim.models.spatial.rotors import Allocation, allocate, applied_wrench, clipped
from uam_sim.models.spatial.urdf import urdf
from uam_sim.models.spatial.vehicle import vehicle_file
from uam_sim.models.start import IN_SPACE, InitialCondition, InitialParams
from uam_sim.params import JointLimits, ParameterError, UamParams, WindParams
from uam_sim.vectors import Vector

WRENCH = ('thrust', 'tau_x', 'tau_y', 'tau_z')
REACH_STEPS, REACH_TOLERANCE, REACH_DAMPING, POLISH_STEPS = 200, 1e-10, 1e-3, 3


def pitch_pose(x: float, z: float, pitch: float) -> np.ndarray:
    """The pose (x, 0, z) turned by the planar model's pitch: a rotation by `pitch` about -y (which
    turns +x toward +z, the planar angle's sense), quaternion (cos(pitch/2), 0, -sin(pitch/2), 0)."""
    return np.array([x, 0.0, z, math.cos(0.5 * pitch), 0.0, -math.sin(0.5 * pitch), 0.0])


def start_pose(x: float, y: float, z: float, roll: float, pitch: float, yaw: float) -> np.ndarray:
    """The pose (x, y, z) [m] with the attitude R = Rz(yaw) Ry(pitch) Rx(roll) [rad] (the angles of
    `coordinates`), as (x, y, z, qw, qx, qy, qz), qw >= 0."""
    qx, qy, qz, qw = matrix_quaternion(rpy_matrix((roll, pitch, yaw)))
    return np.array([x, y, z, qw, qx, qy, qz])


def vehicle_limits(arm: SpatialArm, limits: JointLimits) -> JointLimits:
    """The servo's limits of the arm `arm`: each kind plant.joint_limits gives (sized to the arm), else the
    arm's own (a URDF's lower/upper, velocity and effort); no joint acceleration limit but plant.joint_limits'."""
    given = limits.sized(arm.n)
    joints: tuple[ArmJoint, ...] = arm.joints
    own = JointLimits(position=tuple((j.lower, j.upper) for j in joints), velocity=tuple(j.velocity for j in joints),
                      torque=tuple(j.effort for j in joints)).sized(arm.n)
    return JointLimits(**{kind.name: getattr(given, kind.name) or getattr(own, kind.name)
                          for kind in dataclasses.fields(JointLimits)})


def _scaled(matrix: Matrix3, factor: float) -> Matrix3:
    x, y, z = ((a * factor, b * factor, c * factor) for a, b, c in matrix)
    return x, y, z


def _turned(matrix: Matrix3, rotation_vector: np.ndarray) -> Matrix3:
    """R matrix R^T, R the rotation by `rotation_vector` [rad]; `matrix` itself for a zero vector."""
    if not rotation_vector.any():
        return matrix
    quaternion, rotation = np.empty(4), np.empty((3, 3))
    kernels.exp_product(np.array([1.0, 0.0, 0.0, 0.0]), np.asarray(rotation_vector, np.float64), quaternion)
    kernels.quaternion_matrix(quaternion, rotation)
    (a, b, c), (d, e, f), (g, h, i) = (rotation @ np.array(matrix) @ rotation.T).tolist()
    return (a, b, c), (d, e, f), (g, h, i)


class SpatialModel:
    """The PlantModel of uam_sim.models.base for a spatial vehicle (SpatialParams)."""

    name: ClassVar[str] = 'spatial'
    hover: ClassVar[str] = 'spatial_pid'    # its base controller (uam_sim.control.registry)

    def __init__(self, params: UamParams, vehicle: SpatialParams | None = None) -> None:
        """The vehicle `vehicle`; by default the vehicle file plant.vehicle, or without one the planar plant
        `params` as a spatial one (SpatialParams.from_planar)."""
        self.params = params
        if vehicle is None:
            vehicle = vehicle_file(params.vehicle) if params.vehicle else SpatialParams.from_planar(params)
        self.vehicle = vehicle
        self.joint_limits = vehicle_limits(vehicle.arm, params.joint_limits)
        arm = vehicle.arm
        # [m] the arm along its links, joint 1 to the end-effector (the planar arm's sum of l_i)
        self.reach = sum(math.dist(j.xyz, (0.0, 0.0, 0.0)) for j in arm.joints[1:]) + math.dist(arm.ee, (0.0, 0.0, 0.0))
        self.time_constants = np.array([rotor.time_constant for rotor in self.vehicle.rotors])   # [s]
        self.lagged = bool(self.time_constants.any())
        self.n = self.vehicle.arm.n
        self.chain, self.rotors = build(self.vehicle)
        self.urdf_frames = frames.VehicleFrames(self.vehicle)
        self._positions = kernels.workspace(self.n)[:4]     # rot, inertia, vec, tmp of kernels.positions
        rotors = len(self.vehicle.rotors)
        actuation = WRENCH if self.vehicle.actuation == 'wrench' else tuple(f'f_{i + 1}' for i in range(rotors))
        self.dimensions = Dimensions(
            base_pose=('x', 'y', 'z', 'qw', 'qx', 'qy', 'qz'), base_twist=('vx', 'vy', 'vz', 'wx', 'wy', 'wz'),
            pose_tangent=('x', 'y', 'z', 'roll', 'pitch', 'yaw'), task=('x', 'y', 'z'),
            momentum=('px', 'py', 'pz', 'Lx', 'Ly', 'Lz'), joints=self.n, actuation=actuation,
            angular=frozenset(('roll', 'pitch', 'yaw', 'wx', 'wy', 'wz')))

    def believed(self, factors: InertialFactors) -> SpatialModel:
        """The model with the base's mass and inertia tensor and each link's mass and inertia tensor (about its
        CoG) times (1 + factor) (Table 5 in 3-D), the base tensor's axes turned by factors.uav_axes (R I R^T, R
        its rotation), the geometry and the rotors as they are."""
        vehicle = self.vehicle
        joints = tuple(dataclasses.replace(joint, mass=joint.mass * (1 + float(mass)),
                                           inertia=_scaled(joint.inertia, 1 + float(inertia)))
                       for joint, mass, inertia in zip(vehicle.arm.joints, factors.link_mass, factors.link_inertia,
                                                       strict=True))
        return SpatialModel(self.params, dataclasses.replace(
            vehicle, mass=vehicle.mass * (1 + float(factors.uav_mass)),
            inertia=_turned(_scaled(vehicle.inertia, 1 + float(factors.uav_inertia)), factors.uav_axes),
            arm=dataclasses.replace(vehicle.arm, joints=joints)))

    def allocate(self, actuation: Vector) -> Allocation:
        """The rotor thrusts the actuation gives, with the saturation report (rotors.py)."""
        if self.vehicle.actuation == 'wrench':
            return allocate(self.rotors, np.asarray(actuation, dtype=np.float64))
        return clipped(self.rotors, np.asarray(actuation, dtype=np.float64))

    def body_wrench(self, actuation: Vector) -> np.ndarray:
        """The rotors' force and moment about the base CoG (6, base axes) for the actuation (the thrusts of
        `allocate`, in one compiled call: rotors.applied_wrench)."""
        r = self.rotors
        return applied_wrench(r.effectiveness, r.controlled, r.inverse, r.f_max, np.asarray(actuation, np.float64),
                              self.vehicle.actuation == 'wrench')

    def initial_condition(self, initial: InitialParams) -> InitialCondition:
        """At rest at initial.base_pose, (x, z, pitch) in the x-z plane (pitch_pose) or (x, y, z, roll, pitch,
        yaw) in space (start_pose), q given or solved for the end-effector at initial.ee_start ((x, 0, z) from
        the plane's two values) by damped least squares from q = 0; the hover command the total weight along
        base z and the torque against the start's gravity moment about the base CoG."""
        base = initial.base_pose
        pose = start_pose(*base) if len(base) == len(IN_SPACE.base_pose) else pitch_pose(*base)
        if initial.q:
            if len(initial.q) != self.n:
                raise ParameterError(f'initial.q: expected {self.n} values, got {len(initial.q)}')
            q = np.array(initial.q)
        else:
            q = self._reach(pose, np.array(initial.ee_start_in_space()))
        terms = self.terms(pose, q)
        masses = np.asarray(self.chain.masses)
        first_moment = masses @ (terms.cogs - pose[:3])
        rotation = np.empty((3, 3))
        kernels.quaternion_matrix(pose[3:7], rotation)
        torque = rotation.T @ np.cross(first_moment, [0.0, 0.0, self.vehicle.gravity])
        wrench = np.array([self.vehicle.total_mass * self.vehicle.gravity, *torque])
        actuation = wrench if self.vehicle.actuation == 'wrench' else allocate(self.rotors, wrench).thrusts
        return InitialCondition(pose, q, actuation)

    def _reach(self, pose: np.ndarray, target: np.ndarray) -> np.ndarray:
        """q that puts the end-effector at `target`: damped least squares from q = 0 to REACH_TOLERANCE, then
        Gauss-Newton steps (the least-squares solve, undamped) to rounding, so that the start is the planar
        model's to the last digits where the arm is planar (a CLIK answers a start error of 1e-11 m)."""
        q = np.zeros(self.n)
        for _ in range(REACH_STEPS):
            terms = self.terms(pose, q)
            error = target - terms.ee
            if float(np.linalg.norm(error)) < REACH_TOLERANCE:
                for _ in range(POLISH_STEPS):
                    q = q + np.linalg.lstsq(terms.jm, error, rcond=None)[0]
                    terms = self.terms(pose, q)
                    error = target - terms.ee
                return q
            jm = terms.jm
            q = q + jm.T @ np.linalg.solve(jm @ jm.T + REACH_DAMPING * np.eye(3), error)
        raise ParameterError(f'initial.ee_start: {target.tolist()} (x, y, z) is out of the arm\'s reach '
                             f'(error {float(np.linalg.norm(error)):.3g} m); give initial.q')

    def description(self, wind: WindParams) -> str:
        """Its URDF (urdf.py), the base drawn as the wind's cylinder."""
        return urdf(self.vehicle, wind.cylinder_radius, wind.cylinder_height)

    def at_rest(self, base_pose: Vector, q: Vector, actuation: Vector) -> PlantState:
        """At rest, the rotors (under motor lag) turning at the thrusts `actuation` gives."""
        joints = np.asarray(q, float)
        rotors = self.allocate(actuation).thrusts if self.lagged else NO_ACTUATORS
        return PlantState(np.asarray(base_pose, float), np.zeros(6), joints, np.zeros_like(joints), rotors)

    def lag(self, thrusts: np.ndarray, actuation: Vector, dt: float) -> tuple[np.ndarray, np.ndarray]:
        """(mean, end) [N]: the rotors' thrusts over a step of dt [s] from `thrusts` under the command
        `actuation` held over it, f' = (f_c - f) / tau per rotor (f_c the commanded thrusts: the
        allocation's, or the thrusts clipped): f(dt) = f_c + (f - f_c) e^(-dt/tau), and the step's mean
        f_c + (f - f_c) (tau/dt) (1 - e^(-dt/tau)), which held over the step gives its impulse exactly
        (a rotor with tau = 0 follows at once)."""
        commanded = self.allocate(actuation).thrusts
        tau = self.time_constants
        lagging = tau > 0.0
        decay = np.where(lagging, np.exp(-dt / np.where(lagging, tau, 1.0)), 0.0)
        mean_share = np.where(lagging, tau / dt * (1.0 - decay), 0.0)
        return commanded + (thrusts - commanded) * mean_share, commanded + (thrusts - commanded) * decay

    def displaced(self, base_pose: Vector, delta: np.ndarray) -> np.ndarray:
        """The position moved by delta[:3] [m]; the attitude turned by the rotation vector delta[3:] [rad]
        in base axes, q exp(delta/2) (a small rotation of the body, as an attitude sensor errs; its
        components are small roll, pitch and yaw increments)."""
        pose = np.asarray(base_pose, dtype=np.float64)
        out = np.empty(7)
        out[:3] = pose[:3] + delta[:3]
        kernels.exp_product(pose[3:7], np.asarray(delta[3:6], np.float64), out[3:7])
        return out

    def coordinates(self, base_pose: np.ndarray) -> np.ndarray:
        """Base poses (k, 7) as (x, y, z, roll, pitch, yaw) (k, 6) [m, rad], the angles Z-Y-X about the base's
        axes (rotations.quaternion_rpy); the planar model's pitch is this pitch's negative (about -y)."""
        pose = np.asarray(base_pose, dtype=float)
        return np.concatenate([pose[..., :3], quaternion_rpy(pose[..., 3:7])], axis=-1)

    def _arguments(self, state: PlantState, inputs: PlantInputs, wrench: np.ndarray | None = None) -> tuple[Any, ...]:
        """The kernels' arguments; the rotors' wrench `wrench`, by default that of the state's thrusts under
        motor lag, else of the actuation."""
        floats = np.float64
        if wrench is None:
            wrench = (self.rotors.effectiveness @ state.actuators if self.lagged
                      else self.body_wrench(inputs.actuation))
        return (self.chain, np.asarray(state.base_pose, floats), np.asarray(state.base_twist, floats),
                np.asarray(state.q, floats), np.asarray(state.dq, floats), wrench,
                np.asarray(inputs.ddq, floats), np.asarray(inputs.wind_force, floats),
                np.asarray(inputs.ee_force, floats))

    def step(self, state: PlantState, inputs: PlantInputs, dt: float) -> PlantState:
        """Advance the plant by dt [s]: RK4 with the inputs held over the step (kernels.rk4_step); under
        motor lag the rotors' wrench is that of their mean thrusts over the step (`lag`)."""
        n = self.n
        if self.lagged:
            mean, rotors = self.lag(state.actuators, inputs.actuation, dt)
            end = kernels.rk4_step(*self._arguments(state, inputs, self.rotors.effectiveness @ mean), dt)
        else:
            rotors = NO_ACTUATORS
            end = kernels.rk4_step(*self._arguments(state, inputs), dt)
        return PlantState(end[:7], end[7:13], end[13:13 + n], end[13 + n:], rotors)

    def observe(self, state: PlantState, inputs: PlantInputs) -> Observation:
        """Base acceleration (dv/dt world, d(omega_b)/dt base axes), joint torques, end-effector position and
        velocity, system CoG, momentum (P, L about the base CoG, world axes); under motor lag with the state's
        rotor thrusts."""
        return Observation(*kernels.observe(*self._arguments(state, inputs)))

    def torque_map(self, state: PlantState, inputs: PlantInputs) -> tuple[np.ndarray, np.ndarray]:
        """(A (n, n), b (n,)): tau = A q_ddot + b, A = H_mm - H_mb H_bb^-1 H_bm (the base's reaction
        to q_ddot removed), b the torques at q_ddot = 0 under the inputs."""
        mass = self.mass_matrix(state.base_pose, state.q)
        a = mass[6:, 6:] - mass[6:, :6] @ np.linalg.solve(mass[:6, :6], mass[:6, 6:])
        still = PlantInputs(inputs.actuation, np.zeros(self.n), inputs.wind_force, inputs.ee_force)
        return a, self.observe(state, still).tau

    def terms(self, base_pose: Vector, q: Vector) -> ModelTerms:
        """ee (3), J_b (3, 6), J (3, n), H_b (6, 6), H_bm (6, n), link CoGs (n, 3) of a configuration
        (kernels.crba); the momentum rows (P, L about the base CoG) in world axes."""
        return ModelTerms(*kernels.crba(self.chain, np.asarray(base_pose, np.float64), np.asarray(q, np.float64))[:6])

    def mass_matrix(self, base_pose: Vector, q: Vector) -> np.ndarray:
        """The mass matrix (6+n, 6+n) for (v, omega_b, q_dot) (kernels.mass_matrix)."""
        return kernels.mass_matrix(self.chain, np.asarray(base_pose, np.float64), np.asarray(q, np.float64))

    def bias(self, state: PlantState) -> np.ndarray:
        """The generalized forces (6+n) at zero acceleration: Coriolis, centrifugal and gravity (kernels.bias)."""
        return kernels.bias(self.chain, np.asarray(state.base_pose, np.float64),
                            np.asarray(state.base_twist, np.float64), np.asarray(state.q, np.float64),
                            np.asarray(state.dq, np.float64), self.vehicle.gravity)

    def base_position(self, state: PlantState) -> np.ndarray:
        """(x, y, z) of the base CoG [m]."""
        return state.base_pose[:3]

    def frames(self, base_pose: np.ndarray, q: np.ndarray) -> list[FrameTrack]:
        """Its URDF's transforms (frames.VehicleFrames): world -> base_link by the pose, the rotors and the arm
        mount fixed, the arm's joints, the end-effector; base poses (N, 7), joint positions (N, n)."""
        return self.urdf_frames.tracks(base_pose, q)

    def joint_names(self) -> tuple[str, ...]:
        """The arm's joints only: the URDF has no joint for the base (pinocchio's free flyer; /tf places it)."""
        return tuple(joint.name for joint in self.vehicle.arm.joints)

    def joint_state(self, state: PlantState) -> tuple[np.ndarray, np.ndarray]:
        """(q, q_dot) [rad or m, rad/s or m/s]."""
        return np.asarray(state.q), np.asarray(state.dq)

    def base_effort(self, base_pose: Vector, actuation: Vector, wind_force: Vector) -> np.ndarray:
        """None: the base is no joint of the URDF (its wrench is in uam/thrust and uam/disturbance)."""
        return np.zeros(0)

    def ee_orientation(self, base_pose: np.ndarray, q: np.ndarray) -> np.ndarray:
        """The end-effector frame's axes in world axes: the last link's rotation (kernels.positions; the
        end-effector is fixed to it), as quaternions (x, y, z, w), for base poses (N, 7) and joint positions (N, n)."""
        poses, joints = np.asarray(base_pose, dtype=np.float64), np.asarray(q, dtype=np.float64)
        rot, inertia, vec, tmp = self._positions
        out = np.empty((len(poses), 4))
        for k, (pose, angles) in enumerate(zip(poses, joints, strict=True)):
            kernels.positions(self.chain, np.ascontiguousarray(pose[:3]), np.ascontiguousarray(pose[3:7]),
                              np.ascontiguousarray(angles), rot, inertia, vec, tmp)
            out[k] = matrix_quaternion(rot[self.n])
        return out

    def arm_frames(self) -> tuple[str, ...]:
        return self.urdf_frames.arm_path()
