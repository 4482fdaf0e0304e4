"""The plant's step: the arm moves as commanded, the base obeys Eq 5 (paper Sec 3, 4).

The joint servo is not modelled: the commanded joint acceleration is applied
exactly. The base then follows the first block row of Eq 5,

    H_b x_b_ddot = F_b + J_b^T F_e - c_b - g_b - H_bm q_ddot,

with F_b the thrust U1 along the body z axis, the torque U2 and the wind force
on the base CoG; gravity acts on every body (g_b) and F_e on the end-effector.

Integration: classical 4th-order Runge-Kutta on (x_b, q, x_b_dot, q_dot) with
every input held over the step (zero-order hold, as a digital controller
applies it). The joint part is then integrated exactly (constant q_ddot), the
base part with a local error O(dt^5), global O(dt^4).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from uam_sim.model.newton_euler import (
    ZERO3,
    composite_base,
    forward_recursion,
    generalized_forces,
    inverse_dynamics,
    momentum_of,
    system_cog,
)
from uam_sim.params import UamParams
from uam_sim.vectors import Vector


@dataclasses.dataclass(frozen=True)
class PlantState:
    """State of the plant at one instant (SI units, angles in rad)."""

    base_pose: np.ndarray    # (x, z, pitch)
    base_twist: np.ndarray   # (vx, vz, pitch_rate)
    q: np.ndarray            # (n,)
    dq: np.ndarray           # (n,)

    @classmethod
    def at_rest(cls, base_pose: Vector, q: Vector) -> PlantState:
        angles = np.asarray(q, float)
        return cls(np.asarray(base_pose, float), np.zeros(3), angles, np.zeros_like(angles))


@dataclasses.dataclass(frozen=True)
class PlantInputs:
    """What acts on the plant during one step, held constant over it."""

    u1: float                                                 # thrust [N]
    u2: float                                                 # base torque [N m]
    ddq: np.ndarray                                           # joint accelerations [rad/s^2]
    wind_force: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(2))  # on the base CoG [N]
    ee_force: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(2))    # on the end-effector [N]


def joint_acceleration_from_velocity(dq_command: np.ndarray, dq: np.ndarray, dt: float) -> np.ndarray:
    """q_ddot that reaches a commanded joint rate at the end of the step (finite difference)."""
    return (np.asarray(dq_command, float) - dq) / dt


class Plant:
    """The plant's equations for one parameter set, constants unpacked once.

    The base row runs 4 times per RK4 step, so it stays over plain floats: on arrays
    of 2 or 3 elements each numpy call costs more than the arithmetic (docs/model.md,
    bench/plant_step.py).
    """

    def __init__(self, params: UamParams) -> None:
        self.params = params
        self.n = params.arm.n
        self._total_mass = params.total_mass

    def base_acceleration(self, state: PlantState, inputs: PlantInputs) -> np.ndarray:
        """x_b_ddot (3,) from the first block row of Eq 5 (see the module docstring)."""
        y = [*state.base_pose, *state.q, *state.base_twist, *state.dq]
        return np.array(self._base_acceleration(y, _InputFloats.of(inputs)))

    def _base_acceleration(self, y: list[float], u: _InputFloats) -> tuple[float, float, float]:
        """Base row of Eq 5 over floats.

        The inverse dynamics of the links moved with the commanded q_ddot while the base
        is held (x_b_ddot = 0) is H_bm q_ddot + c_b + g_b - J_b^T F_e on the base rows. H_b
        is the composite body (mass M, first moment, inertia about r_B); it is solved in
        closed form, the rotation first from the moment about the system CoG.
        """
        n, params = self.n, self.params
        pitch = y[2]
        motion = forward_recursion(params, y[:3], y[3 + n:6 + n], ZERO3, y[3:3 + n], y[6 + n:], u.ddq)
        held_x, held_z, held_m = generalized_forces(params, motion, (u.ee_x, u.ee_z))[:3]
        kx, kz, inertia = composite_base(params, motion)
        rhs_x = -u.u1 * math.sin(pitch) + u.wind_x - held_x
        rhs_z = u.u1 * math.cos(pitch) + u.wind_z - held_z
        rhs_m = u.u2 - held_m
        total = self._total_mass
        angular = (rhs_m - (kx * rhs_x + kz * rhs_z) / total) / (inertia - (kx * kx + kz * kz) / total)
        return (rhs_x - kx * angular) / total, (rhs_z - kz * angular) / total, angular

    def _derivative(self, y: list[float], u: _InputFloats) -> list[float]:
        n = self.n
        return [*y[3 + n:], *self._base_acceleration(y, u), *u.ddq]

    def step(self, state: PlantState, inputs: PlantInputs, dt: float) -> PlantState:
        """Advance the plant by dt [s]: RK4 with the inputs held over the step."""
        n = self.n
        u = _InputFloats.of(inputs)
        y = [*state.base_pose, *state.q, *state.base_twist, *state.dq]
        k1 = self._derivative(y, u)
        k2 = self._derivative([a + 0.5 * dt * b for a, b in zip(y, k1)], u)
        k3 = self._derivative([a + 0.5 * dt * b for a, b in zip(y, k2)], u)
        k4 = self._derivative([a + dt * b for a, b in zip(y, k3)], u)
        sixth = dt / 6.0
        end = np.array([a + sixth * (b1 + 2.0 * b2 + 2.0 * b3 + b4)
                        for a, b1, b2, b3, b4 in zip(y, k1, k2, k3, k4)])
        return PlantState(end[:3], end[3 + n:6 + n], end[3:3 + n], end[6 + n:])

    def observe(self, state: PlantState, inputs: PlantInputs) -> Observation:
        """Everything the plant publishes about `state` while `inputs` act on it."""
        params = self.params
        acc = self.base_acceleration(state, inputs)
        motion = forward_recursion(params, state.base_pose, state.base_twist, acc, state.q, state.dq, inputs.ddq)
        tau = inverse_dynamics(params, motion, inputs.ee_force)[3:]
        return Observation(acc, tau, np.array(motion.ee), np.array(motion.joint_velocities[-1]),
                           np.array(system_cog(params, motion)), momentum_of(params, motion))


@dataclasses.dataclass(frozen=True)
class _InputFloats:
    """PlantInputs as plain floats for the hot loop."""

    u1: float
    u2: float
    ddq: tuple[float, ...]
    wind_x: float
    wind_z: float
    ee_x: float
    ee_z: float

    @classmethod
    def of(cls, inputs: PlantInputs) -> _InputFloats:
        wx, wz = inputs.wind_force
        ex, ez = inputs.ee_force
        return cls(float(inputs.u1), float(inputs.u2), tuple(map(float, inputs.ddq)),
                   float(wx), float(wz), float(ex), float(ez))


@dataclasses.dataclass(frozen=True)
class Observation:
    """Ground truth derived from a state and the inputs acting on it (UamState fields)."""

    base_acceleration: np.ndarray   # (3,)
    tau: np.ndarray                 # joint torques of the prescribed motion [N m]
    ee_position: np.ndarray         # (2,)
    ee_velocity: np.ndarray         # (2,)
    cog_position: np.ndarray        # (2,)
    momentum: np.ndarray            # (p_x, p_z, K about the base CoG)
