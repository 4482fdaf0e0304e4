"""PID hover controller of the base on z and pitch (paper Eq 2, Table 1).

    U1 = U1_ff - k_Pz (z - z_ref) - k_Dz z_dot - k_Iz int (z - z_ref) dt
    U2 = U2_ff - k_Pphi (pitch - pitch_ref) - k_Dphi pitch_rate - k_Iphi int (pitch - pitch_ref) dt

In the paper x is not controlled (the base is under-actuated). The feed-forward U1_ff (the
total weight) and U2_ff (the gravity moment of the initial configuration) make t = 0 an
equilibrium (docs/conventions.md); the references are the initial z and pitch. The integrals
accumulate by the rectangle rule, the current error included.

Base position control (`control_x`, not in the paper): x is driven through the pitch
reference. From Eq 1, m x_ddot = -U1 sin(pitch), so with U1 near the weight a tilt
pitch - pitch_0 gives x_ddot ~ -g (pitch - pitch_0); the outer loop

    pitch_ref = pitch_0 + clip(k_Px (x - x_ref) + k_Dx x_dot, -max_tilt, +max_tilt)

makes x_ddot ~ -g (k_Px e_x + k_Dx e_x_dot): natural frequency sqrt(g k_Px), damping ratio
g k_Dx / (2 sqrt(g k_Px)), about 1.4 rad/s and 1.0 with the defaults, well below the pitch
loop's bandwidth, so the two loops do not fight (docs/controllers.md).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from uam_sim.control.base import BaseCommand
from uam_sim.models.base import PlantModel
from uam_sim.models.start import InitialCondition
from uam_sim.params import ParameterError, check_number
from uam_sim.vectors import Vector


@dataclasses.dataclass(frozen=True)
class PidGains:
    """Table 1; roll and yaw for the spatial base (uam_sim.control.spatial_pid): roll the pitch's
    (the paper's octocopter has I_xx = I_yy), yaw the pitch's times I_zz / I_yy = 2 (the same
    closed-loop poles on an axis twice as heavy; docs/spatial_model.md)."""

    kp_z: float = 37.0
    kd_z: float = 18.0
    ki_z: float = 8.0
    kp_pitch: float = 40.0
    kd_pitch: float = 3.0
    ki_pitch: float = 35.0
    kp_roll: float = 40.0
    kd_roll: float = 3.0
    ki_roll: float = 35.0
    kp_yaw: float = 80.0
    kd_yaw: float = 6.0
    ki_yaw: float = 70.0
    controller: str = ''      # the base controller (uam_sim.control.registry); empty: the model's own
    se3_position: float = 10.0  # k_x of the geometric controller [N/m] (uam_sim.control.geometric)
    se3_velocity: float = 14.0  # k_v [N s/m]: with k_x about 1.5 rad/s and critical damping for the 4.8 kg octocopter
    se3_attitude: float = 40.0  # k_R [N m/rad] on roll and pitch, twice on yaw (the PID's k_P on pitch)
    se3_rate: float = 3.0       # k_Omega [N m s/rad] likewise (the PID's k_D on pitch)
    control_x: bool = False   # the base position loop (not in the paper)
    kp_x: float = 0.2         # [rad/m]
    kd_x: float = 0.3         # [rad/(m/s)]
    max_tilt: float = 0.3     # [rad] largest pitch offset the loop asks for

    def __post_init__(self) -> None:
        if not isinstance(self.control_x, bool):
            raise ParameterError(f'pid.control_x: expected true or false, got {self.control_x!r}')
        if not isinstance(self.controller, str):   # which names exist, the registry checks (make_hover)
            raise ParameterError(f'pid.controller: expected a name, got {self.controller!r}')
        for field in dataclasses.fields(self):
            if field.name not in ('control_x', 'controller'):
                check_number(f'pid.{field.name}', getattr(self, field.name), 0.0,
                             MAX_TILT if field.name == 'max_tilt' else 1e6)


MAX_TILT = 1.0   # [rad] the outer loop may ask for at most this much tilt


class PidHover:
    """Stateful PID: one `update` per step, with the state of that step (a HoverController,
    uam_sim.control.base)."""

    def __init__(self, gains: PidGains, u1_feedforward: float, u2_feedforward: float,
                 z_ref: float = 0.0, pitch_ref: float = 0.0, x_ref: float = 0.0) -> None:
        self.gains = gains
        self.u1_feedforward = u1_feedforward
        self.u2_feedforward = u2_feedforward
        self.z_ref = z_ref
        self.pitch_ref = pitch_ref
        self.x_ref = x_ref
        self.integral_z = 0.0
        self.integral_pitch = 0.0

    @classmethod
    def holding(cls, model: PlantModel, gains: PidGains, initial: InitialCondition) -> PidHover:
        """The PID that holds the start `initial`: its hover command the feed-forward, its pose
        the references (docs/conventions.md)."""
        u1, u2 = (float(value) for value in initial.actuation)
        x, z, pitch = (float(value) for value in initial.base_pose)
        return cls(gains, u1, u2, z_ref=z, pitch_ref=pitch, x_ref=x)

    def update(self, base_pose: Vector, base_twist: Vector, dt: float) -> BaseCommand:
        """(U1 [N], U2 [N m]) for the base pose (x, z, pitch) and twist (vx, vz, pitch_rate)."""
        g = self.gains
        ez = float(base_pose[1]) - self.z_ref
        ep = float(base_pose[2]) - self.pitch_ref
        if g.control_x:
            tilt = g.kp_x * (float(base_pose[0]) - self.x_ref) + g.kd_x * float(base_twist[0])
            ep -= min(max(tilt, -g.max_tilt), g.max_tilt)
        self.integral_z += ez * dt
        self.integral_pitch += ep * dt
        vz, pitch_rate = float(base_twist[1]), float(base_twist[2])
        u1 = self.u1_feedforward - g.kp_z * ez - g.kd_z * vz - g.ki_z * self.integral_z
        u2 = self.u2_feedforward - g.kp_pitch * ep - g.kd_pitch * pitch_rate - g.ki_pitch * self.integral_pitch
        return BaseCommand(np.array([u1, u2]))
