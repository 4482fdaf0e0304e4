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

import numba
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
        self._constants: np.ndarray | None = None   # read on the first update: gains and references are set by then

    @classmethod
    def holding(cls, model: PlantModel, gains: PidGains, initial: InitialCondition) -> PidHover:
        """The PID that holds the start `initial`: its hover command the feed-forward, its pose
        the references (docs/conventions.md)."""
        u1, u2 = (float(value) for value in initial.actuation)
        x, z, pitch = (float(value) for value in initial.base_pose)
        return cls(gains, u1, u2, z_ref=z, pitch_ref=pitch, x_ref=x)

    def update(self, base_pose: Vector, base_twist: Vector, dt: float) -> BaseCommand:
        """(U1 [N], U2 [N m]) for the base pose (x, z, pitch) and twist (vx, vz, pitch_rate)."""
        if self._constants is None:
            self._constants = self.constants()
        u1, u2, self.integral_z, self.integral_pitch = pid_command(
            self._constants, self.integral_z, self.integral_pitch, float(base_pose[0]), float(base_pose[1]),
            float(base_pose[2]), float(base_twist[0]), float(base_twist[1]), float(base_twist[2]), dt)
        return BaseCommand(np.array([u1, u2]))

    def constants(self) -> np.ndarray:
        """What `pid_command` takes of this controller, in PID_CONSTANTS' order (an array: numba types it in C,
        where a tuple of 15 floats costs it about 15 µs a call)."""
        g = self.gains
        return np.array([g.kp_z, g.kd_z, g.ki_z, g.kp_pitch, g.kd_pitch, g.ki_pitch, g.control_x, g.kp_x, g.kd_x,
                         g.max_tilt, self.u1_feedforward, self.u2_feedforward, self.z_ref, self.pitch_ref, self.x_ref],
                        dtype=np.float64)


# The constants of `pid_command`, by name (PidHover.constants gives them in this order).
PID_CONSTANTS = ('kp_z', 'kd_z', 'ki_z', 'kp_pitch', 'kd_pitch', 'ki_pitch', 'control_x', 'kp_x', 'kd_x', 'max_tilt',
                 'u1_feedforward', 'u2_feedforward', 'z_ref', 'pitch_ref', 'x_ref')


@numba.njit(cache=True)
def pid_command(constants: np.ndarray, integral_z: float, integral_pitch: float, x: float, z: float,
                pitch: float, vx: float, vz: float, pitch_rate: float, dt: float) -> tuple[float, float, float, float]:
    """Eq 2 (and the base position loop when control_x): (U1 [N], U2 [N m], the z integral [m s], the pitch
    integral [rad s]) after one step of dt [s] from the integrals before it, for the true base pose (x, z, pitch)
    and its rates; `constants` (15,) in PID_CONSTANTS' order. Compiled, so that the per-node PID and the batched
    engine (uam_bringup.batch) run the same arithmetic; clipping as Python's min(max(tilt, -m), m) does."""
    kp_z, kd_z, ki_z, kp_pitch, kd_pitch, ki_pitch = (constants[0], constants[1], constants[2], constants[3],
                                                      constants[4], constants[5])
    control_x, kp_x, kd_x, max_tilt = constants[6], constants[7], constants[8], constants[9]
    u1_feedforward, u2_feedforward, z_ref, pitch_ref, x_ref = (constants[10], constants[11], constants[12],
                                                               constants[13], constants[14])
    ez = z - z_ref
    ep = pitch - pitch_ref
    if control_x != 0.0:
        tilt = kp_x * (x - x_ref) + kd_x * vx
        low = -max_tilt
        clipped = low if low > tilt else tilt        # max(tilt, -max_tilt), NaN kept as Python keeps it
        ep -= max_tilt if max_tilt < clipped else clipped   # min(clipped, max_tilt)
    integral_z += ez * dt
    integral_pitch += ep * dt
    u1 = u1_feedforward - kp_z * ez - kd_z * vz - ki_z * integral_z
    u2 = u2_feedforward - kp_pitch * ep - kd_pitch * pitch_rate - ki_pitch * integral_pitch
    return u1, u2, integral_z, integral_pitch
