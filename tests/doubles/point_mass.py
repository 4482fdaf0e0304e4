"""A test double of the plant-model interface (uam_sim.models.base; docs/architecture.md, "Plant
models"): a point-mass base that its actuation pushes directly, a force (f_x, f_z) [N] and no
attitude, carrying a planar arm of massless links with a point mass at the end of each (the
plant's arm masses and lengths; inertias and CoG distances are not used), joint 1 at the base's
joint offset. Base coordinates (x, z), momentum the linear one (p_x, p_z): other sizes than the
planar model's, so that a run of it shows which layers size their arrays from the model.

Everything a model needs is here: its equations, its compiled interface for the CLIK kernels
(the overloads below), its initial condition, its base controller and its URDF. A scenario names
it by its import path, `plant.model: doubles.point_mass:PointMassModel` (uam_sim.plugins), and it
runs through the in-process runner, the graph, recording and scoring with no line changed
anywhere else (tests/graph/test_model_double.py).

Equations. With the joint angles q (relative, as the planar arm's; angle k of link k the sum
theta_k = q_1 + ... + q_k, CCW from +x toward +z), the masses sit at p_i = r_B + o + sum_k<=i l_k
u(theta_k), u = (cos, sin). The linear momentum is p = M v_B + H_bm q_dot with M the total mass and
H_bm = sum_i m_i dp_i/dq; its rate equals the forces: actuation, wind on the base, the
end-effector force on the last mass and gravity on every mass, so

    M a_B = F - H_bm q_ddot - h_dot_0,    h_dot_0 = sum_i m_i c_i,

c_i the acceleration of mass i with q_ddot = 0 and the base at rest. Joint torques from virtual
work: tau = sum_i m_i (dp_i/dq)^T (a_i + g z) - (dp_n/dq)^T F_e.
"""

from __future__ import annotations

import dataclasses
import math
from typing import ClassVar, NamedTuple
from xml.etree import ElementTree

import numpy as np
from numba import njit, types
from numba.extending import overload

from uam_sim.control.base import BaseCommand
from uam_sim.control.pid_hover import PidGains
from uam_sim.model_error import InertialFactors
from uam_sim.models import compiled
from uam_sim.models.base import WORLD, Dimensions, FrameTrack, Observation, PlantInputs, PlantState
from uam_sim.models.compiled import ModelTerms
from uam_sim.models.planar.frames import plane_quaternion
from uam_sim.models.start import InitialCondition, InitialParams
from uam_sim.params import ParameterError, UamParams, WindParams
from uam_sim.vectors import Vector


class PointChain(NamedTuple):
    """The double's compiled data, the type its overloads dispatch on."""

    base: np.ndarray     # (m_B, x_o, z_o, g, M = m_B + sum m_i)
    links: np.ndarray    # (n, 2): m_i, l_i


@njit(cache=True)
def kinematics(chain, pose, q, dq):
    """The masses' positions (n, 2), their Jacobians dp_i/dq (n, 2, n) and their accelerations
    c_i (n, 2) with q_ddot = 0 and the base at rest."""
    n = q.shape[0]
    points, jacobians, drift = np.empty((n, 2)), np.zeros((n, 2, n)), np.empty((n, 2))
    x, z = pose[0] + chain.base[1], pose[1] + chain.base[2]
    theta = rate = ax = az = 0.0
    for k in range(n):
        theta += q[k]
        rate += dq[k]
        length = chain.links[k, 1]
        c, s = math.cos(theta), math.sin(theta)
        x, z = x + length * c, z + length * s
        ax, az = ax - length * c * rate * rate, az - length * s * rate * rate
        points[k, 0], points[k, 1], drift[k, 0], drift[k, 1] = x, z, ax, az
        for i in range(k, n):        # link k turns with every joint j <= k and carries every mass i >= k
            for j in range(k + 1):
                jacobians[i, 0, j] -= length * s
                jacobians[i, 1, j] += length * c
    return points, jacobians, drift


@njit(cache=True)
def point_terms(chain, pose, q):
    """(ee, J_b, J, H_b, H_bm, the masses' positions) of a configuration."""
    n = q.shape[0]
    points, jacobians, _ = kinematics(chain, pose, q, np.zeros(n))
    hbm = np.zeros((2, n))
    for i in range(n):
        hbm += chain.links[i, 0] * jacobians[i]
    return points[n - 1].copy(), np.eye(2), jacobians[n - 1].copy(), chain.base[4] * np.eye(2), hbm, points


@njit(cache=True)
def zero_acceleration(chain, pose, q, dq):
    """(x_e_ddot_0, h_dot_0): the end-effector's acceleration and the momentum's rate with
    q_ddot = 0 and the base at rest."""
    _, _, drift = kinematics(chain, pose, q, dq)
    h_dot = np.zeros(2)
    for i in range(q.shape[0]):
        h_dot += chain.links[i, 0] * drift[i]
    return drift[q.shape[0] - 1].copy(), h_dot


def _point(model: types.Type) -> bool:
    return isinstance(model, types.BaseNamedTuple) and model.instance_class is PointChain


@overload(compiled.terms)
def _terms(model, pose, q):
    if _point(model):
        return lambda model, pose, q: ModelTerms(*point_terms(model, pose, q))
    return None


@overload(compiled.zero_acceleration_terms)
def _zero_acceleration_terms(model, pose, twist, q, dq):
    if _point(model):
        return lambda model, pose, twist, q, dq: zero_acceleration(model, pose, q, dq)
    return None


@overload(compiled.known_wrench)
def _known_wrench(model, pose, cogs, actuation):
    """The actuation and the weight: (f_x, f_z - M g)."""
    if _point(model):
        return lambda model, pose, cogs, actuation: np.array([actuation[0],
                                                              actuation[1] - model.base[4] * model.base[3]])
    return None


@overload(compiled.momentum_rate)
def _momentum_rate(model, wrench, twist, p):
    """The linear momentum's rate is the wrench."""
    if _point(model):
        return lambda model, wrench, twist, p: wrench.copy()
    return None


@overload(compiled.arm_offset_cost)
def _arm_offset_cost(model, pose, cogs):
    """1/2 d^2, d [m] the masses' mean horizontal offset from the base."""
    if _point(model):
        def arm_offset_cost(model, pose, cogs):
            total = moment = 0.0
            for i in range(cogs.shape[0]):
                total += model.links[i, 0]
                moment += model.links[i, 0] * (cogs[i, 0] - pose[0])
            return 0.5 * (moment / total) ** 2
        return arm_offset_cost
    return None


class PointMassModel:
    """The double's PlantModel."""

    name: ClassVar[str] = 'point_mass'
    hover: ClassVar[str] = 'doubles.point_mass:holding'

    def __init__(self, params: UamParams) -> None:
        self.params = params
        self.n = params.arm.n
        self.joint_limits = params.joint_limits
        self.reach = sum(params.arm.lengths)
        self.chain = PointChain(np.array([params.uav.mass, *params.uav.joint_offset, params.gravity,
                                          params.total_mass]),
                                np.array([params.arm.masses, params.arm.lengths]).T.copy())
        self.dimensions = Dimensions(base_pose=('x', 'z'), base_twist=('vx', 'vz'), pose_tangent=('x', 'z'),
                                     task=('x', 'z'),
                                     momentum=('px', 'pz'), joints=self.n, actuation=('fx', 'fz'),
                                     angular=frozenset())

    def believed(self, factors: InertialFactors) -> PointMassModel:
        """Point masses have no inertia: the base's and the links' masses times (1 + factor)."""
        arm = dataclasses.replace(self.params.arm, masses=tuple(np.multiply(self.params.arm.masses,
                                                                            1 + factors.link_mass)))
        uav = dataclasses.replace(self.params.uav, mass=self.params.uav.mass * (1 + factors.uav_mass))
        return PointMassModel(dataclasses.replace(self.params, uav=uav, arm=arm))

    def initial_condition(self, initial: InitialParams) -> InitialCondition:
        """At rest at initial.base_pose's (x, z) (its pitch must be 0), q given or, for two links, the
        elbow-down solution that puts the end-effector at initial.ee_start; the actuation the weight."""
        x, z, pitch = initial.base_pose
        if pitch != 0.0:
            raise ParameterError(f'initial.base_pose: the point-mass base has no pitch; expected 0, got {pitch:g}')
        pose = np.array([x, z])
        q = np.array(initial.q) if initial.q else self._reach(pose, np.array(initial.ee_start))
        return InitialCondition(pose, q, np.array([0.0, self.params.total_mass * self.params.gravity]))

    def _reach(self, pose: np.ndarray, ee: np.ndarray) -> np.ndarray:
        if self.n != 2:
            raise ParameterError(f'initial.q: needed for an arm of {self.n} links (solved for 2 only)')
        (l1, l2), d = self.params.arm.lengths, ee - pose - np.array(self.params.uav.joint_offset)
        cosine = (d @ d - l1 ** 2 - l2 ** 2) / (2 * l1 * l2)
        if abs(cosine) > 1.0:
            raise ParameterError(f'initial.ee_start: {ee.tolist()} is out of the arm\'s reach')
        q2 = -math.acos(cosine)
        return np.array([math.atan2(d[1], d[0]) - math.atan2(l2 * math.sin(q2), l1 + l2 * math.cos(q2)), q2])

    def description(self, wind: WindParams) -> str:
        """A URDF: the base on two prismatic joints, the links revolute about +y (x-z plane)."""
        robot = ElementTree.Element('robot', name='point_mass')
        parent = 'world'
        ElementTree.SubElement(robot, 'link', name=parent)
        joints = [('base_x', 'prismatic', '1 0 0'), ('base_z', 'prismatic', '0 0 1')]
        joints += [(f'joint_{i + 1}', 'revolute', '0 -1 0') for i in range(self.n)]
        for i, (name, kind, axis) in enumerate(joints):
            child = f'{name}_link'
            ElementTree.SubElement(robot, 'link', name=child)
            joint = ElementTree.SubElement(robot, 'joint', name=name, type=kind)
            ElementTree.SubElement(joint, 'parent', link=parent)
            ElementTree.SubElement(joint, 'child', link=child)
            # joint 1 at the base's joint offset, joint k + 1 at the end of link k
            x_o, z_o = self.params.uav.joint_offset if i == 2 else (self.params.arm.lengths[i - 3] if i > 2 else 0.0,
                                                                    0.0)
            ElementTree.SubElement(joint, 'origin', xyz=f'{x_o} 0 {z_o}', rpy='0 0 0')
            ElementTree.SubElement(joint, 'axis', xyz=axis)
            ElementTree.SubElement(joint, 'limit', effort='1000', velocity='100', lower='-1000', upper='1000')
            parent = child
        ElementTree.SubElement(robot, 'link', name='end_effector')    # the last mass, at the end of the last link
        joint = ElementTree.SubElement(robot, 'joint', name='end_effector_joint', type='fixed')
        ElementTree.SubElement(joint, 'parent', link=parent)
        ElementTree.SubElement(joint, 'child', link='end_effector')
        ElementTree.SubElement(joint, 'origin', xyz=f'{self.params.arm.lengths[-1]} 0 0', rpy='0 0 0')
        return ElementTree.tostring(robot, encoding='unicode')

    def frames(self, base_pose: np.ndarray, q: np.ndarray) -> list[FrameTrack]:
        """The URDF's transforms: world -> base_x_link (x) -> base_z_link (z) -> joint_1_link (at the joint
        offset, turned by q_1 about -y) -> .. -> joint_n_link -> end_effector (l_n along the last link)."""
        base_pose, q = np.asarray(base_pose, float), np.asarray(q, float)
        steps, n = q.shape
        zero, none = np.zeros(steps), plane_quaternion(np.zeros(steps))

        def at(x, z):
            return np.column_stack([np.broadcast_to(x, (steps,)), zero, np.broadcast_to(z, (steps,))])
        tracks = [FrameTrack(WORLD, 'base_x_link', at(base_pose[:, 0], 0.0), none),
                  FrameTrack('base_x_link', 'base_z_link', at(0.0, base_pose[:, 1]), none)]
        parent, origin = 'base_z_link', self.params.uav.joint_offset
        for i in range(n):
            tracks.append(FrameTrack(parent, f'joint_{i + 1}_link', at(*origin), plane_quaternion(q[:, i])))
            parent, origin = f'joint_{i + 1}_link', (self.params.arm.lengths[i], 0.0)
        tracks.append(FrameTrack(parent, 'end_effector', at(*origin), none))
        return tracks

    def joint_names(self) -> tuple[str, ...]:
        return ('base_x', 'base_z', *(f'joint_{i + 1}' for i in range(self.n)))

    def joint_state(self, state: PlantState) -> tuple[np.ndarray, np.ndarray]:
        return np.concatenate([state.base_pose, state.q]), np.concatenate([state.base_twist, state.dq])

    def base_effort(self, base_pose: Vector, actuation: Vector, wind_force: Vector) -> np.ndarray:
        """The actuation and the wind force on the point (x, z) [N]."""
        return np.asarray(actuation, float) + np.asarray(wind_force, float)

    def ee_orientation(self, base_pose: np.ndarray, q: np.ndarray) -> np.ndarray:
        return plane_quaternion(np.asarray(q, float).sum(axis=1))

    def arm_frames(self) -> tuple[str, ...]:
        return ('base_z_link', *(f'joint_{i + 1}_link' for i in range(self.n)), 'end_effector')

    def at_rest(self, base_pose: Vector, q: Vector, actuation: Vector) -> PlantState:
        joints = np.asarray(q, float)
        return PlantState(np.asarray(base_pose, float), np.zeros(2), joints, np.zeros_like(joints))

    def displaced(self, base_pose: Vector, delta: np.ndarray) -> np.ndarray:
        return np.asarray(base_pose) + delta

    def coordinates(self, base_pose: np.ndarray) -> np.ndarray:
        return np.asarray(base_pose)

    def _base_acceleration(self, pose: np.ndarray, q: np.ndarray, dq: np.ndarray, inputs: PlantInputs) -> np.ndarray:
        _, _, _, _, hbm, _ = point_terms(self.chain, pose, q)
        _, h_dot = zero_acceleration(self.chain, pose, q, dq)
        return (self._force(inputs) - hbm @ inputs.ddq - h_dot) / self.params.total_mass

    def _force(self, inputs: PlantInputs) -> np.ndarray:
        weight = np.array([0.0, self.params.total_mass * self.params.gravity])
        return inputs.actuation + inputs.wind_force + inputs.ee_force - weight

    def step(self, state: PlantState, inputs: PlantInputs, dt: float) -> PlantState:
        """RK4 on the base with the inputs held; the joints exactly, with q_ddot constant."""
        def rate(pose: np.ndarray, twist: np.ndarray, time: float) -> tuple[np.ndarray, np.ndarray]:
            q = state.q + time * state.dq + 0.5 * time ** 2 * inputs.ddq
            return twist, self._base_acceleration(pose, q, state.dq + time * inputs.ddq, inputs)
        k1 = rate(state.base_pose, state.base_twist, 0.0)
        k2 = rate(state.base_pose + 0.5 * dt * k1[0], state.base_twist + 0.5 * dt * k1[1], 0.5 * dt)
        k3 = rate(state.base_pose + 0.5 * dt * k2[0], state.base_twist + 0.5 * dt * k2[1], 0.5 * dt)
        k4 = rate(state.base_pose + dt * k3[0], state.base_twist + dt * k3[1], dt)
        pose = state.base_pose + dt / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        twist = state.base_twist + dt / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        return PlantState(pose, twist, state.q + dt * state.dq + 0.5 * dt ** 2 * inputs.ddq, state.dq + dt * inputs.ddq)

    def torque_map(self, state: PlantState, inputs: PlantInputs) -> tuple[np.ndarray, np.ndarray]:
        """(A, b) with tau = A q_ddot + b (the module docstring)."""
        points, jacobians, drift = kinematics(self.chain, state.base_pose, state.q, state.dq)
        masses, total = self.params.arm.masses, self.params.total_mass
        hbm = sum(m * jacobian for m, jacobian in zip(masses, jacobians, strict=True))
        _, h_dot = zero_acceleration(self.chain, state.base_pose, state.q, state.dq)
        base = (self._force(inputs) - h_dot) / total + np.array([0.0, self.params.gravity])
        a = sum(m * jacobian.T @ (jacobian - hbm / total) for m, jacobian in zip(masses, jacobians, strict=True))
        b = sum(m * jacobian.T @ (base + c) for m, jacobian, c in zip(masses, jacobians, drift, strict=True))
        return np.asarray(a), np.asarray(b) - jacobians[-1].T @ inputs.ee_force

    def observe(self, state: PlantState, inputs: PlantInputs) -> Observation:
        ee, _, jm, hb, hbm, points = point_terms(self.chain, state.base_pose, state.q)
        a, b = self.torque_map(state, inputs)
        masses = np.array(self.params.arm.masses)
        cog = (self.params.uav.mass * state.base_pose + masses @ points) / self.params.total_mass
        return Observation(self._base_acceleration(state.base_pose, state.q, state.dq, inputs), a @ inputs.ddq + b,
                           ee, state.base_twist + jm @ state.dq, cog, hb @ state.base_twist + hbm @ state.dq)

    def terms(self, base_pose: Vector, q: Vector) -> ModelTerms:
        return ModelTerms(*point_terms(self.chain, np.asarray(base_pose, float), np.asarray(q, float)))

    def base_position(self, state: PlantState) -> np.ndarray:
        return state.base_pose


class PointHover:
    """The double's base controller: a PID on the position, F = F_ff - K_P e - K_D v - K_I int e dt,
    e = r - r_0, with pid.kp_z, kd_z and ki_z on both axes."""

    def __init__(self, gains: PidGains, feedforward: np.ndarray, reference: np.ndarray) -> None:
        self.gains, self.feedforward, self.reference = gains, feedforward, reference
        self.integral = np.zeros(2)

    def update(self, base_pose: Vector, base_twist: Vector, dt: float) -> BaseCommand:
        g = self.gains
        error = np.asarray(base_pose, float) - self.reference
        self.integral = self.integral + error * dt
        return BaseCommand(self.feedforward - g.kp_z * error - g.kd_z * np.asarray(base_twist, float)
                           - g.ki_z * self.integral)


def holding(model: PointMassModel, gains: PidGains, initial: InitialCondition) -> PointHover:
    """The controller that holds the start `initial` (uam_sim.control.registry's factory)."""
    return PointHover(gains, np.array(initial.actuation, float), np.array(initial.base_pose, float))
