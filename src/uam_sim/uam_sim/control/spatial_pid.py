"""The paper's hover PID (Eq 2, Table 1) for the spatial base: thrust on z, a PID on each of roll,
pitch and yaw giving the body torques (docs/spatial_model.md, "Base control").

    U1    = U1_ff - k_Pz e_z - k_Dz z_dot - k_Iz int e_z dt                  thrust along base z [N]
    tau_x = tau_x_ff - k_Proll e_roll - k_Droll w_x - k_Iroll int e_roll dt   [N m]
    tau_y = -(U2_ff - k_Ppitch e_pitch - k_Dpitch pitch_rate - k_Ipitch int e_pitch dt)
    tau_z = tau_z_ff - k_Pyaw e_yaw - k_Dyaw w_z - k_Iyaw int e_yaw dt

Angles. The attitude quaternion's roll, pitch and yaw about the base's x, y, z (Z-Y-X, R =
Rz(yaw) Ry(theta) Rx(roll)); the planar model's pitch is a rotation about -y, so its angle is
-theta and its rate -w_y, and the pitch channel is the planar PID's, sign for sign: in the x-z plane
this controller commands what uam_sim.control.pid_hover.PidHover does (U2 = -tau_y). Rates are the
body rates (w_x, w_y, w_z), the Euler rates at hover. The yaw error is wrapped to [-pi, pi).

Base position loop (`pid.control_x`): x through the pitch reference as the planar loop, and y
through the roll reference with the same gains: a roll phi tilts the thrust toward -y
(y_ddot ~ -g phi) as a pitch does toward -x, so the loop's form and signs are the same.
"""

from __future__ import annotations

import math

import numpy as np

from uam_sim.control.base import BaseCommand
from uam_sim.control.pid_hover import PidGains
from uam_sim.models.base import PlantModel
from uam_sim.models.spatial.rotations import attitude_rpy
from uam_sim.models.start import InitialCondition
from uam_sim.params import ParameterError
from uam_sim.vectors import Vector

WRENCH = ('thrust', 'tau_x', 'tau_y', 'tau_z')   # what it commands: the spatial model's plant.actuation wrench


def _wrapped(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


class SpatialPid:
    """Stateful PID: one `update` per step, with the state of that step (a HoverController,
    uam_sim.control.base); references the start's pose, feed-forward its hover wrench."""

    def __init__(self, gains: PidGains, feedforward: Vector, reference: Vector) -> None:
        self.gains = gains
        self.feedforward = np.array(feedforward, dtype=float)   # (U1, tau_x, tau_y, tau_z) at the start
        pose = np.asarray(reference, dtype=float)
        self.position = pose[:3].copy()                          # x, y, z references [m]
        roll, theta, yaw = attitude_rpy(pose[3:7])
        self.angles = np.array([roll, -theta, yaw])              # roll, planar pitch, yaw references [rad]
        self.integral = np.zeros(4)                              # of e_z, e_roll, e_pitch, e_yaw [m s, rad s]

    @classmethod
    def holding(cls, model: PlantModel, gains: PidGains, initial: InitialCondition) -> SpatialPid:
        """The PID that holds the start `initial` of `model`, whose actuation must be the body wrench."""
        if model.dimensions.actuation != WRENCH:
            raise ParameterError(f'plant.actuation: the spatial PID commands the body wrench {WRENCH}; '
                                 f'this plant takes {model.dimensions.actuation} (set plant.actuation: wrench)')
        return cls(gains, initial.actuation, initial.base_pose)

    def update(self, base_pose: Vector, base_twist: Vector, dt: float) -> BaseCommand:
        """(U1 [N], tau_x, tau_y, tau_z [N m]) for the base pose (x, y, z, qw, qx, qy, qz) and twist
        (vx, vy, vz [m/s] world, wx, wy, wz [rad/s] body)."""
        g = self.gains
        roll, theta, yaw = attitude_rpy(base_pose[3:7])
        e_z = float(base_pose[2]) - self.position[2]
        e_roll = roll - self.angles[0]
        e_pitch = -theta - self.angles[1]
        e_yaw = _wrapped(yaw - self.angles[2])
        if g.control_x:
            along_x = g.kp_x * (float(base_pose[0]) - self.position[0]) + g.kd_x * float(base_twist[0])
            along_y = g.kp_x * (float(base_pose[1]) - self.position[1]) + g.kd_x * float(base_twist[1])
            e_pitch -= min(max(along_x, -g.max_tilt), g.max_tilt)
            e_roll -= min(max(along_y, -g.max_tilt), g.max_tilt)
        self.integral += np.array([e_z, e_roll, e_pitch, e_yaw]) * dt
        i_z, i_roll, i_pitch, i_yaw = self.integral
        wx, wy, wz = float(base_twist[3]), float(base_twist[4]), float(base_twist[5])
        ff = self.feedforward
        u1 = ff[0] - g.kp_z * e_z - g.kd_z * float(base_twist[2]) - g.ki_z * i_z
        tau_x = ff[1] - g.kp_roll * e_roll - g.kd_roll * wx - g.ki_roll * i_roll
        u2 = -ff[2] - g.kp_pitch * e_pitch - g.kd_pitch * -wy - g.ki_pitch * i_pitch
        tau_z = ff[3] - g.kp_yaw * e_yaw - g.kd_yaw * wz - g.ki_yaw * i_yaw
        return BaseCommand(np.array([u1, tau_x, -u2, tau_z]))
