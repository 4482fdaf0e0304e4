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

AXIS_WEIGHTS = np.array([1.0, 1.0, 2.0])   # yaw's gains twice roll's and pitch's, as the PID's (I_zz = 2 I_xx)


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
        self.inertia = np.asarray(inertia, dtype=float)
        pose = np.asarray(start, dtype=float)
        self.position = pose[:3].copy()
        yaw = attitude_rpy(pose[3:7])[2]
        self.heading = np.array([math.cos(yaw), math.sin(yaw), 0.0])
        self.hover_torque = np.asarray(hover_torque, dtype=float)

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
        Omega body)."""
        g = self.gains
        pose, twist = np.asarray(base_pose, dtype=float), np.asarray(base_twist, dtype=float)
        attitude = rotation(pose[3:7])
        force = -g.se3_position * (pose[:3] - self.position) - g.se3_velocity * twist[:3]
        force[2] += self.mass * self.gravity
        thrust = float(force @ attitude[:, 2])
        b3 = force / np.linalg.norm(force)
        b2 = np.cross(b3, self.heading)
        b2 /= np.linalg.norm(b2)
        desired = np.column_stack([np.cross(b2, b3), b2, b3])
        e_r = 0.5 * vee(desired.T @ attitude - attitude.T @ desired)
        omega = twist[3:6]
        torque = (self.hover_torque - g.se3_attitude * e_r * AXIS_WEIGHTS - g.se3_rate * omega * AXIS_WEIGHTS
                  + np.cross(omega, self.inertia @ omega))
        return BaseCommand(np.array([thrust, *torque]))

