"""A geometric controller on SE(3) for the spatial base (Lee, Leok, McClamroch, "Geometric tracking
control of a quadrotor UAV on SE(3)", CDC 2010), holding the start pose: the base controller
`pid.controller: se3` (docs/spatial_model.md, "Base control").

World z up, gravity -g e3; R the base's attitude (base axes to world), Omega its body rates. With the
errors e_x = x - x_0, e_v = v (the start at rest),

    F_d   = -k_x e_x - k_v e_v + M g e3                      the force the base should produce [N]
    U1    = F_d . R e3                                       thrust along base z [N]
    b3_d  = F_d / |F_d|,  b2_d = b3_d x b1_c / |b3_d x b1_c|,  b1_d = b2_d x b3_d,  R_d = [b1_d b2_d b3_d]
            (b1_c the start's heading, (cos yaw_0, sin yaw_0, 0))
    e_R   = vee(R_d^T R - R^T R_d) / 2,  e_Omega = Omega     (a hover: Omega_d = 0)
    tau   = tau_0 - k_R e_R - k_Omega e_Omega + Omega x J Omega,

M the whole system's mass, J the base's inertia, tau_0 the start's hover torque (the arm's weight about
the base CoG, which the paper's feed-forward also carries). Unlike the Euler-angle PID it has no
singular attitude and its errors are those of SO(3) itself. The start is an equilibrium: there
F_d = M g e3, R_d = R, and the command is the hover wrench.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from uam_sim.control.base import BaseCommand
from uam_sim.control.pid_hover import PidGains
from uam_sim.control.spatial_pid import WRENCH
from uam_sim.models.base import PlantModel
from uam_sim.models.spatial import kernels
from uam_sim.models.spatial.model import SpatialModel
from uam_sim.models.spatial.rotations import attitude_rpy
from uam_sim.models.start import InitialCondition
from uam_sim.params import ParameterError
from uam_sim.vectors import Vector

AXIS_WEIGHTS = (1.0, 1.0, 2.0)   # yaw's gains twice roll's and pitch's, as the PID's (I_zz = 2 I_xx)


def rotation(quaternion: np.ndarray) -> np.ndarray:
    """R of the unit quaternion (w, x, y, z): the spatial model's own (kernels.quaternion_matrix)."""
    out = np.empty((3, 3))
    kernels.quaternion_matrix(np.asarray(quaternion, dtype=np.float64), out)
    return out


def vee(skew: np.ndarray) -> np.ndarray:
    """The vector of a skew-symmetric matrix."""
    return np.array([skew[2, 1], skew[0, 2], skew[1, 0]])


class GeometricHover:
    """Stateful in name only (a HoverController, uam_sim.control.base): the command is a function of
    the step's pose and twist."""

    def __init__(self, gains: PidGains, mass: float, gravity: float, inertia: np.ndarray, start: Vector,
                 hover_torque: Vector) -> None:
        self.gains, self.mass, self.gravity = gains, mass, gravity
        self.inertia_rows = np.asarray(inertia, dtype=float).tolist()    # J [kg m^2]
        pose = np.asarray(start, dtype=float)
        self.position = pose[:3].copy()
        yaw = attitude_rpy(pose[3:7])[2]
        self.heading = (math.cos(yaw), math.sin(yaw), 0.0)
        self.hover_torque = np.asarray(hover_torque, dtype=float).tolist()   # tau_0 [N m]

    @classmethod
    def holding(cls, model: PlantModel, gains: PidGains, initial: InitialCondition) -> GeometricHover:
        """The controller that holds the start `initial` of a spatial `model` (its actuation the body wrench)."""
        if model.dimensions.actuation != WRENCH:
            raise ParameterError(f'pid.controller: se3 commands the body wrench {WRENCH}; this plant takes '
                                 f'{model.dimensions.actuation}')
        if not isinstance(model, SpatialModel):
            raise ParameterError(f'pid.controller: se3 holds a spatial base; plant.model {model.name} has none')
        vehicle = model.vehicle
        return cls(gains, vehicle.total_mass, vehicle.gravity, np.array(vehicle.inertia), initial.base_pose,
                   np.asarray(initial.actuation)[1:4])

    def update(self, base_pose: Vector, base_twist: Vector, dt: float) -> BaseCommand:
        """(U1 [N], tau_x, tau_y, tau_z [N m]) for the pose (x, y, z, qw, qx, qy, qz) and twist (v world,
        Omega body). In scalar arithmetic on 3-tuples: numpy's machinery for 3-vectors (np.cross above
        all) cost this controller more per step than the plant's dynamics."""
        g = self.gains
        pose, twist = np.asarray(base_pose, dtype=float), np.asarray(base_twist, dtype=float).tolist()
        columns = rotation(pose[3:7]).T.tolist()                 # R's columns: the base axes in the world
        error = (pose[:3] - self.position).tolist()
        force = tuple(-g.se3_position * e - g.se3_velocity * v for e, v in zip(error, twist[:3], strict=True))
        force = (force[0], force[1], force[2] + self.mass * self.gravity)
        thrust = _dot(force, columns[2])
        b3 = _unit(force)
        b2 = _unit(_cross(b3, self.heading))
        desired = (_cross(b2, b3), b2, b3)                        # R_d's columns

        def m(i: int, j: int) -> float:                           # (R_d^T R)_ij
            return _dot(desired[i], columns[j])

        e_r = (0.5 * (m(2, 1) - m(1, 2)), 0.5 * (m(0, 2) - m(2, 0)), 0.5 * (m(1, 0) - m(0, 1)))
        omega = twist[3:6]
        gyroscopic = _cross(omega, tuple(_dot(row, omega) for row in self.inertia_rows))
        torque = [tau - g.se3_attitude * e * w - g.se3_rate * o * w + c
                  for tau, e, o, w, c in zip(self.hover_torque, e_r, omega, AXIS_WEIGHTS, gyroscopic, strict=True)]
        return BaseCommand(np.array([thrust, *torque]))


def _dot(a: Sequence[float], b: Sequence[float]) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _cross(a: Sequence[float], b: Sequence[float]) -> tuple[float, float, float]:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _unit(a: Sequence[float]) -> tuple[float, float, float]:
    norm = math.sqrt(_dot(a, a))
    return (a[0] / norm, a[1] / norm, a[2] / norm)
