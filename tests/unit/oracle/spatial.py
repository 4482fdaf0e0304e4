"""The spatial model against pinocchio on the same URDF with a free-flyer root joint: random vehicles
(arms of revolute and prismatic joints with arbitrary axes, poses and inertias), random states, and
the worst difference of each quantity. tests/unit/test_spatial_oracle.py holds a few hundred states to
1e-10; bench/spatial_oracle.py runs 10,000 and prints the worst errors.

Pinocchio's free-flyer: q = (p, qx, qy, qz, qw, joints), its velocity (R^T v, omega_b, q_dot) in the
base frame. Ours is xi = (v, omega_b, q_dot) with v in world axes: v_pin = T xi, T = diag(R^T, I, I),
so M = T^T M_pin T, and from a_pin = T xi_dot + T_dot xi (T_dot xi = (-omega_b x R^T v, 0, 0)) the
bias is b = T^T (nle_pin + M_pin T_dot xi); the generalized forces are T^T of pinocchio's.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from uam_sim.models.base import PlantInputs, PlantState
from uam_sim.models.spatial import kernels
from uam_sim.models.spatial.model import SpatialModel
from uam_sim.models.spatial.params import ArmJoint, SpatialArm, SpatialParams, octocopter_rotors
from uam_sim.models.spatial.urdf import END_EFFECTOR
from uam_sim.params import UamParams, WindParams

QUANTITIES = ('mass matrix', 'bias', 'ee position', 'ee velocity', 'ee jacobian', 'momentum',
              'base acceleration', 'joint torques', 'ee drift', 'momentum drift')


def random_rotation(rng: np.random.Generator) -> np.ndarray:
    quat = rng.normal(size=4)
    return pin.Quaternion(*(quat / np.linalg.norm(quat))).toRotationMatrix()


def random_inertia(rng: np.random.Generator, mass: float) -> tuple[tuple[float, ...], ...]:
    """A box's inertia about its CoG (sides 0.02-0.3 m), turned by a random rotation."""
    a, b, c = rng.uniform(0.02, 0.3, 3)
    principal = mass / 12.0 * np.diag([b * b + c * c, a * a + c * c, a * a + b * b])
    rotation = random_rotation(rng)
    return tuple(map(tuple, rotation @ principal @ rotation.T))


def random_vehicle(rng: np.random.Generator, n: int, gravity: float = 9.81) -> SpatialParams:
    """A base with the octocopter's rotors and a random n-joint arm (about 1 in 3 joints prismatic)."""
    joints = []
    for i in range(n):
        axis = rng.normal(size=3)
        mass = float(rng.uniform(0.1, 1.0))
        joints.append(ArmJoint(name=f'joint_{i + 1}', kind='prismatic' if rng.uniform() < 0.3 else 'revolute',
                               xyz=tuple(rng.uniform(-0.2, 0.2, 3)), rpy=tuple(rng.uniform(-math.pi, math.pi, 3)),
                               axis=tuple(axis / np.linalg.norm(axis)), mass=mass, cog=tuple(rng.uniform(-0.1, 0.1, 3)),
                               inertia=random_inertia(rng, mass)))
    arm = SpatialArm(tuple(joints), mount_xyz=tuple(rng.uniform(-0.1, 0.1, 3)),
                     mount_rpy=tuple(rng.uniform(-math.pi, math.pi, 3)), ee=tuple(rng.uniform(-0.2, 0.2, 3)))
    mass = float(rng.uniform(2.0, 5.0))
    return SpatialParams(mass=mass, inertia=random_inertia(rng, mass * 10.0), rotors=octocopter_rotors(), arm=arm,
                         gravity=gravity)


def random_state(rng: np.random.Generator, model: SpatialModel) -> PlantState:
    n = model.n
    quat = rng.normal(size=4)
    pose = np.concatenate([rng.uniform(-1.0, 1.0, 3), quat / np.linalg.norm(quat)])
    q = np.where(model.chain.kinds == 1, rng.uniform(-0.3, 0.3, n), rng.uniform(-math.pi, math.pi, n))
    return PlantState(pose, rng.normal(size=6), q, rng.normal(size=n))


def random_inputs(rng: np.random.Generator, model: SpatialModel) -> PlantInputs:
    """A wrench the rotors give unsaturated, random q_ddot, wind and end-effector forces."""
    wrench = np.array([rng.uniform(30.0, 60.0), *rng.uniform(-1.0, 1.0, 3)])
    return PlantInputs(wrench, rng.normal(size=model.n), rng.normal(size=3), rng.normal(size=3))


class Oracle:
    """Pinocchio's model of the vehicle, from the URDF the spatial model writes."""

    def __init__(self, model: SpatialModel) -> None:
        self.model = model
        self.pin = pin.buildModelFromXML(model.description(WindParams()), pin.JointModelFreeFlyer())
        self.pin.gravity.linear = np.array([0.0, 0.0, -model.vehicle.gravity])
        self.data = self.pin.createData()
        self.ee = self.pin.getFrameId(END_EFFECTOR)

    @staticmethod
    def coordinates(state: PlantState) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(R, q_pin, v_pin): the base's rotation and pinocchio's free-flyer q and v of `state` (the module's
        docstring: v_pin = T xi, the base velocity in base axes)."""
        pose, twist = state.base_pose, state.base_twist
        rotation = pin.Quaternion(pose[3], pose[4], pose[5], pose[6]).toRotationMatrix()
        q_pin = np.concatenate([pose[:3], pose[4:7], pose[3:4], state.q])
        return rotation, q_pin, np.concatenate([rotation.T @ twist[:3], twist[3:6], state.dq])

    def errors(self, state: PlantState, inputs: PlantInputs) -> dict[str, float]:
        """The worst absolute difference of each of QUANTITIES in this state under these inputs."""
        model, data, n = self.model, self.data, self.model.n
        pose, twist = state.base_pose, state.base_twist
        rotation, q_pin, v_pin = self.coordinates(state)
        v_local = v_pin[:3]
        t = np.eye(6 + n)
        t[:3, :3] = rotation.T
        t_dot_xi = np.zeros(6 + n)
        t_dot_xi[:3] = -np.cross(twist[3:6], v_local)
        mass_pin = pin.crba(self.pin, data, q_pin)
        mass_pin = np.triu(mass_pin) + np.triu(mass_pin, 1).T
        mass = t.T @ mass_pin @ t
        bias = t.T @ (pin.nonLinearEffects(self.pin, data, q_pin, v_pin) + mass_pin @ t_dot_xi)
        pin.forwardKinematics(self.pin, data, q_pin, v_pin)
        pin.updateFramePlacements(self.pin, data)
        pin.computeJointJacobians(self.pin, data, q_pin)
        jacobian = pin.getFrameJacobian(self.pin, data, self.ee, pin.LOCAL_WORLD_ALIGNED)[:3] @ t
        ee = data.oMf[self.ee].translation
        ee_velocity = pin.getFrameVelocity(self.pin, data, self.ee, pin.LOCAL_WORLD_ALIGNED).linear
        centroidal = pin.computeCentroidalMomentum(self.pin, data, q_pin, v_pin)
        cog = data.com[0]
        momentum = np.concatenate([centroidal.linear,
                                   centroidal.angular + np.cross(cog - pose[:3], centroidal.linear)])
        # The base's rows with q_ddot prescribed, from pinocchio's M and b: the rotors' wrench (force in
        # world axes, moment in base axes), the wind on the base CoG, F_e through the Jacobian.
        body = model.body_wrench(inputs.actuation)
        forces = np.concatenate([rotation @ body[:3] + inputs.wind_force, body[3:6], np.zeros(n)])
        forces += jacobian.T @ inputs.ee_force
        base_acc = np.linalg.solve(mass[:6, :6], (forces - bias - mass[:, 6:] @ inputs.ddq)[:6])
        tau = mass[6:, :6] @ base_acc + mass[6:, 6:] @ inputs.ddq + bias[6:] - jacobian[:, 6:].T @ inputs.ee_force
        # The drift terms (zero generalized acceleration: a_pin = T_dot xi); L_B's rate from L_G's:
        # L_B = L_G + (G - p_B) x P, so L_B_dot = L_G_dot + (v_G - v_B) x P + (G - p_B) x P_dot.
        pin.forwardKinematics(self.pin, data, q_pin, v_pin, t_dot_xi)
        pin.updateFramePlacements(self.pin, data)
        ee_drift = pin.getFrameClassicalAcceleration(self.pin, data, self.ee, pin.LOCAL_WORLD_ALIGNED).linear
        rate = pin.computeCentroidalMomentumTimeVariation(self.pin, data, q_pin, v_pin, t_dot_xi)
        linear = data.hg.linear
        momentum_drift = np.concatenate([rate.linear, rate.angular + np.cross(data.vcom[0] - twist[:3], linear)
                                         + np.cross(data.com[0] - pose[:3], rate.linear)])
        drift = kernels.zero_acceleration_terms(model.chain, pose, twist, state.q, state.dq)
        terms = model.terms(pose, state.q)
        seen = model.observe(state, inputs)
        ours = {'mass matrix': (model.mass_matrix(pose, state.q), mass), 'bias': (model.bias(state), bias),
                'ee position': (terms.ee, ee), 'ee velocity': (seen.ee_velocity, ee_velocity),
                'ee jacobian': (np.hstack([terms.jb, terms.jm]), jacobian),
                'momentum': (seen.momentum, momentum), 'base acceleration': (seen.base_acceleration, base_acc),
                'joint torques': (seen.tau, tau), 'ee drift': (drift[0], ee_drift),
                'momentum drift': (drift[1], momentum_drift)}
        return {name: float(np.abs(a - b).max()) for name, (a, b) in ours.items()}


def worst_of(model: SpatialModel, rng: np.random.Generator, states: int,
             found: dict[str, float] | None = None) -> dict[str, float]:
    """The worst error of each quantity over `states` random states and inputs of `model` (into `found`)."""
    found = dict.fromkeys(QUANTITIES, 0.0) if found is None else found
    oracle = Oracle(model)
    for _ in range(states):
        for name, error in oracle.errors(random_state(rng, model), random_inputs(rng, model)).items():
            found[name] = max(found[name], error)
    return found


def worst(seed: int, vehicles: int, states: int, joints: tuple[int, ...] = (1, 2, 3, 4, 5, 6)) -> dict[str, float]:
    """The worst error of each quantity over `vehicles` random vehicles per joint count, `states` states each."""
    rng = np.random.default_rng(seed)
    found = dict.fromkeys(QUANTITIES, 0.0)
    for n in joints:
        for _ in range(vehicles):
            worst_of(SpatialModel(UamParams(), random_vehicle(rng, n)), rng, states, found)
    return found
