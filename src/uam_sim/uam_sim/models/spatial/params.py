"""The spatial plant's parameters (docs/spatial_model.md): the base, its rotors and the arm, as frozen
dataclasses that check every field on construction (a ParameterError naming the key and its range,
as uam_sim.params does).

Frames. The base frame B has its origin at the base CoG; its inertia is about that point in B's axes.
A rotor's position is in B from the base CoG. The arm is a serial chain: joint i's frame sits at
(`xyz`, `rpy`) in link i-1's frame (link 0 the base, after the mount pose `mount_xyz`, `mount_rpy`),
link i's frame is the joint frame moved by q_i about (revolute) or along (prismatic) `axis`, as in
a URDF. A link's CoG and inertia (about its CoG) are in its own frame. The end-effector is the point
`ee` of the last link's frame.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence
from typing import Any, TypeVar

import numpy as np

from uam_sim.params import ParameterError, UamParams, check_number, from_mapping, positive, quoted, vector

Triple = tuple[float, float, float]
Matrix3 = tuple[Triple, Triple, Triple]
KINDS = ('revolute', 'prismatic')
PRISMATIC_KIND = KINDS[1]
ACTUATIONS = ('wrench', 'rotors')
AXIS_TOLERANCE = 1e-9      # |axis| must be 1 within this (a URDF's axes are written unit)
SYMMETRY_TOLERANCE = 1e-9  # relative asymmetry an inertia tensor may have


def unit(key: str, value: Any) -> Triple:
    """A unit 3-vector, normalized; a ParameterError if its norm is not 1 within AXIS_TOLERANCE."""
    x, y, z = vector(key, value, 3)
    norm = math.sqrt(x * x + y * y + z * z)
    if abs(norm - 1.0) > AXIS_TOLERANCE:
        raise ParameterError(f'{key}: must be a unit vector, got norm {norm:g}')
    return x / norm, y / norm, z / norm


def inertia_tensor(key: str, value: Any, zero: bool = False) -> Matrix3:
    """A 3x3 inertia tensor about a CoG (rows; or six numbers ixx, ixy, ixz, iyy, iyz, izz as a
    URDF writes them): symmetric, its principal moments > 0 (>= 0 if `zero`) and each at most the
    sum of the other two (the triangle inequality of a real body)."""
    if not isinstance(value, (str, bytes)) and hasattr(value, '__len__') and len(value) == 6:
        ixx, ixy, ixz, iyy, iyz, izz = vector(key, value, 6)
        value = ((ixx, ixy, ixz), (ixy, iyy, iyz), (ixz, iyz, izz))
    if isinstance(value, (str, bytes)) or not hasattr(value, '__len__') or len(value) != 3:
        raise ParameterError(f'{key}: expected 3 rows of 3 numbers or 6 numbers (ixx ixy ixz iyy iyz izz), '
                             f'got {quoted(value)}')
    rows = tuple(vector(f'{key}[{i}]', row, 3) for i, row in enumerate(value))
    matrix = np.array(rows)
    scale = float(np.abs(matrix).max())
    if float(np.abs(matrix - matrix.T).max()) > SYMMETRY_TOLERANCE * max(scale, 1e-300):
        raise ParameterError(f'{key}: must be symmetric, got {quoted(rows)}')
    moments = np.linalg.eigvalsh(0.5 * (matrix + matrix.T))
    slack = 1e-12 * max(scale, 1e-300)
    if moments[0] < -slack or not zero and moments[0] <= 0.0:
        raise ParameterError(f'{key}: principal moments must be {">=" if zero else ">"} 0, got '
                             f'{", ".join(f"{m:g}" for m in moments)}')
    if moments[2] > moments[0] + moments[1] + slack:
        raise ParameterError(f'{key}: principal moments {", ".join(f"{m:g}" for m in moments)} break the '
                             'triangle inequality (the largest must not exceed the sum of the other two)')
    return rows  # type: ignore[return-value]


def diagonal(x: float, y: float, z: float) -> Matrix3:
    return (x, 0.0, 0.0), (0.0, y, 0.0), (0.0, 0.0, z)


T = TypeVar('T')


def _entry(cls: type[T], value: Any, key: str) -> T:
    """An entry of a list of `cls` (RotorParams, ArmJoint): one already built, or a mapping of its fields."""
    if isinstance(value, cls):
        return value
    if not isinstance(value, Mapping):
        raise ParameterError(f'{key}: expected a mapping, got {quoted(value)}')
    return from_mapping(cls, {**value, 'key': key}, key)


@dataclasses.dataclass(frozen=True)
class RotorParams:
    """One rotor: where it is, which way it pushes, which way it turns, what it can give. Its thrust f
    [N] is its input; at rotor speed w, f = k_f w^2 and the drag torque k_m w^2, so the reaction torque
    on the base is -spin (k_m / k_f) f along `axis` (a rotor turning about +axis drags the base the
    other way)."""

    position: Triple = (0.0, 0.0, 0.0)       # from the base CoG, base frame [m]
    axis: Triple = (0.0, 0.0, 1.0)           # thrust direction, base frame (unit)
    spin: int = 1                            # +1 turns about +axis (counter-clockwise seen from its tip), -1
    thrust_coefficient: float = 1.0e-5       # k_f [N s^2/rad^2]
    drag_coefficient: float = 1.6e-7         # k_m [N m s^2/rad^2]
    f_max: float = 15.0                      # thrust limit [N]; the range is [0, f_max]
    time_constant: float = 0.0               # first-order motor lag [s]; 0: ideal (docs/spatial_model.md)
    key: str = dataclasses.field(default='plant.rotors[0]', compare=False, repr=False)

    def __post_init__(self) -> None:
        k = self.key
        object.__setattr__(self, 'position', vector(f'{k}.position', self.position, 3))
        object.__setattr__(self, 'axis', unit(f'{k}.axis', self.axis))
        if self.spin not in (1, -1) or isinstance(self.spin, bool):
            raise ParameterError(f'{k}.spin: expected 1 or -1, got {quoted(self.spin)}')
        object.__setattr__(self, 'thrust_coefficient', positive(f'{k}.thrust_coefficient', self.thrust_coefficient))
        object.__setattr__(self, 'drag_coefficient', check_number(f'{k}.drag_coefficient', self.drag_coefficient, 0.0))
        object.__setattr__(self, 'f_max', positive(f'{k}.f_max', self.f_max))
        object.__setattr__(self, 'time_constant', check_number(f'{k}.time_constant', self.time_constant, 0.0, 1.0))

    @property
    def torque_per_thrust(self) -> float:
        """k_m / k_f [m]: the drag torque per newton of thrust."""
        return self.drag_coefficient / self.thrust_coefficient


@dataclasses.dataclass(frozen=True)
class ArmJoint:
    """Joint i of the arm and the link it moves (the body after it), as a URDF joint and its child."""

    name: str = 'joint_1'
    kind: str = 'revolute'                   # revolute | prismatic
    xyz: Triple = (0.0, 0.0, 0.0)            # joint frame in the parent link's frame [m]
    rpy: Triple = (0.0, 0.0, 0.0)            # its roll, pitch, yaw (URDF: R = Rz(yaw) Ry(pitch) Rx(roll)) [rad]
    axis: Triple = (0.0, 0.0, 1.0)           # in the joint frame (unit)
    mass: float = 0.3                        # of the link [kg], >= 0 (a massless frame between two joints)
    cog: Triple = (0.0, 0.0, 0.0)            # link CoG in the link frame [m]
    inertia: Matrix3 = diagonal(1e-4, 1e-4, 1e-4)   # about the CoG, link axes [kg m^2]
    lower: float = -math.inf                 # position limits [rad | m]
    upper: float = math.inf
    effort: float = math.inf                 # [N m | N]
    velocity: float = math.inf               # [rad/s | m/s]
    key: str = dataclasses.field(default='plant.arm.joints[0]', compare=False, repr=False)

    def __post_init__(self) -> None:
        k = self.key
        if not isinstance(self.name, str) or not self.name:
            raise ParameterError(f'{k}.name: expected a name, got {quoted(self.name)}')
        if self.kind not in KINDS:
            raise ParameterError(f"{k}.kind: {quoted(self.kind)} is not one of {', '.join(KINDS)}")
        object.__setattr__(self, 'xyz', vector(f'{k}.xyz', self.xyz, 3))
        object.__setattr__(self, 'rpy', vector(f'{k}.rpy', self.rpy, 3))
        object.__setattr__(self, 'axis', unit(f'{k}.axis', self.axis))
        object.__setattr__(self, 'mass', check_number(f'{k}.mass', self.mass, 0.0))
        object.__setattr__(self, 'cog', vector(f'{k}.cog', self.cog, 3))
        object.__setattr__(self, 'inertia', inertia_tensor(f'{k}.inertia', self.inertia, zero=True))
        for name in ('lower', 'upper'):
            value = getattr(self, name)
            if not (isinstance(value, float) and math.isinf(value)):
                object.__setattr__(self, name, check_number(f'{k}.{name}', value))
        if not self.lower < self.upper:
            raise ParameterError(f'{k}: the lower limit {self.lower:g} must be below the upper one {self.upper:g}')
        for name in ('effort', 'velocity'):
            value = getattr(self, name)
            if not (isinstance(value, float) and value == math.inf):
                object.__setattr__(self, name, positive(f'{k}.{name}', value))


@dataclasses.dataclass(frozen=True)
class SpatialArm:
    """A serial arm mounted on the base: joint 1's parent frame is at (mount_xyz, mount_rpy) in the base
    frame; the end-effector is the point `ee` of the last link's frame."""

    joints: tuple[ArmJoint, ...] = ()
    mount_xyz: Triple = (0.0, 0.0, 0.0)      # [m], base frame from the base CoG
    mount_rpy: Triple = (0.0, 0.0, 0.0)      # [rad]
    ee: Triple = (0.0, 0.0, 0.0)             # end-effector in the last link's frame [m]

    def __post_init__(self) -> None:
        joints = self.joints
        if isinstance(joints, (str, bytes)) or not isinstance(joints, Sequence) or not joints:
            raise ParameterError(f'plant.arm.joints: need at least one joint, got {quoted(joints)}')
        built = tuple(_entry(ArmJoint, j, f'plant.arm.joints[{i}]') for i, j in enumerate(joints))
        names = [j.name for j in built]
        if len(set(names)) != len(names):
            raise ParameterError(f'plant.arm.joints: joint names must differ, got {quoted(names)}')
        object.__setattr__(self, 'joints', built)
        object.__setattr__(self, 'mount_xyz', vector('plant.arm.mount_xyz', self.mount_xyz, 3))
        object.__setattr__(self, 'mount_rpy', vector('plant.arm.mount_rpy', self.mount_rpy, 3))
        object.__setattr__(self, 'ee', vector('plant.arm.ee', self.ee, 3))

    @property
    def n(self) -> int:
        return len(self.joints)


def octocopter_rotors(radius: float = 0.454, f_max: float = 15.0) -> tuple[RotorParams, ...]:
    """Eight rotors on a circle of `radius` in the base CoG's plane, at 22.5 deg + k 45 deg from +x
    (the X configuration: no rotor on a body axis), thrust along body +z, spins alternating from +1
    (docs/spatial_model.md, "Reference vehicle")."""
    rotors = []
    for k in range(8):
        angle = math.radians(22.5 + 45.0 * k)
        rotors.append(RotorParams(position=(radius * math.cos(angle), radius * math.sin(angle), 0.0),
                                  spin=1 if k % 2 == 0 else -1, f_max=f_max, key=f'plant.rotors[{k}]'))
    return tuple(rotors)


PITCH_AXIS = (0.0, -1.0, 0.0)   # a rotation about -y turns +x toward +z: the planar model's positive angle
ROD_RADIUS = 0.01               # [m] the links' tube radius for their inertia about their own axis


def planar_arm(params: UamParams) -> SpatialArm:
    """The planar model's arm (uam_sim.params.ArmParams) in the base's x-z plane: joint i about -y, link i
    along its frame's +x (length l_i, CoG at a_i), I_Gi about y and z (a rod's two equal moments), a thin
    tube's m r^2 / 2 about x; joint 1 at the planar joint offset (x_o, 0, z_o); the end-effector at the
    tip of the last link."""
    arm = params.arm
    joints = []
    for i in range(arm.n):
        xyz = (params.uav.joint_offset[0], 0.0, params.uav.joint_offset[1]) if i == 0 else (arm.lengths[i - 1], 0.0,
                                                                                              0.0)
        along = 0.5 * arm.masses[i] * ROD_RADIUS ** 2
        joints.append(ArmJoint(name=f'joint_{i + 1}', xyz=xyz, axis=PITCH_AXIS, mass=arm.masses[i],
                               cog=(arm.com_distances[i], 0.0, 0.0),
                               inertia=diagonal(along, arm.inertias[i], arm.inertias[i]), key=f'plant.arm.joints[{i}]'))
    return SpatialArm(tuple(joints), ee=(arm.lengths[-1], 0.0, 0.0))


@dataclasses.dataclass(frozen=True)
class SpatialParams:
    """The spatial plant: a rigid base with rotors carrying a serial arm, under gravity along world -z.
    The defaults are the paper's octocopter (docs/spatial_model.md, "Reference vehicle") with the
    paper's 2-link arm in the x-z plane."""

    mass: float = 4.2                                         # m_B [kg] (Table 2)
    inertia: Matrix3 = diagonal(0.4097, 0.4097, 0.8194)       # about the base CoG, base axes [kg m^2]
    rotors: tuple[RotorParams, ...] = dataclasses.field(default_factory=octocopter_rotors)
    arm: SpatialArm = dataclasses.field(default_factory=lambda: planar_arm(UamParams()))
    gravity: float = 9.81                                     # g [m/s^2], along world -z
    actuation: str = 'wrench'                                 # wrench: (thrust, tau_x, tau_y, tau_z); rotors: f_i

    def __post_init__(self) -> None:
        object.__setattr__(self, 'mass', positive('plant.mass', self.mass))
        object.__setattr__(self, 'inertia', inertia_tensor('plant.inertia', self.inertia))
        rotors = self.rotors
        if isinstance(rotors, (str, bytes)) or not isinstance(rotors, Sequence) or not rotors:
            raise ParameterError(f'plant.rotors: need at least one rotor, got {quoted(rotors)}')
        object.__setattr__(self, 'rotors', tuple(_entry(RotorParams, r, f'plant.rotors[{i}]')
                                                 for i, r in enumerate(rotors)))
        if not isinstance(self.arm, SpatialArm):
            raise ParameterError(f'plant.arm: expected a mapping, got {quoted(self.arm)}')
        object.__setattr__(self, 'gravity', check_number('plant.gravity', self.gravity, 0.0, 100.0))
        if self.actuation not in ACTUATIONS:
            raise ParameterError(f"plant.actuation: {quoted(self.actuation)} is not one of {', '.join(ACTUATIONS)}")

    @property
    def total_mass(self) -> float:
        return self.mass + sum(j.mass for j in self.arm.joints)

    @classmethod
    def from_planar(cls, params: UamParams, **changes: Any) -> SpatialParams:
        """The planar plant `params` as a spatial one: its base mass, its I_B about y (and about x; twice
        it about z), the octocopter's rotors, its arm in the x-z plane (planar_arm), its gravity."""
        inertia = params.uav.inertia
        return cls(**{'mass': params.uav.mass, 'inertia': diagonal(inertia, inertia, 2.0 * inertia),
                      'arm': planar_arm(params), 'gravity': params.gravity, **changes})
