"""The plant's step: the arm moves as commanded, the base obeys Eq 5 (paper Sec 3, 4).

The joint acceleration given to `step` is applied exactly (the paper's servo; with
joint limits, the servo of servo.py decides it first). The base then follows the first block row of Eq 5,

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
from typing import Any

import numpy as np

from uam_sim.model import kernels
from uam_sim.model.newton_euler import chain
from uam_sim.params import UamParams
from uam_sim.vectors import Vector


@dataclasses.dataclass(slots=True)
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


@dataclasses.dataclass(slots=True)
class PlantInputs:
    """What acts on the plant during one step, held constant over it."""

    u1: float                                                 # thrust [N]
    u2: float                                                 # base torque [N m]
    ddq: np.ndarray                                           # joint accelerations [rad/s^2]
    wind_force: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(2))  # on the base CoG [N]
    ee_force: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(2))    # on the end-effector [N]


class Plant:
    """The plant's equations for one parameter set (the arithmetic: model/kernels.py)."""

    def __init__(self, params: UamParams) -> None:
        self.params = params
        self.n = params.arm.n
        self._chain = chain(params)

    def _arguments(self, state: PlantState, inputs: PlantInputs) -> tuple[Any, ...]:
        wind, ee = inputs.wind_force, inputs.ee_force
        return (self._chain.base, self._chain.links, state.base_pose, state.q, state.base_twist, state.dq,
                float(inputs.u1), float(inputs.u2), np.asarray(inputs.ddq, dtype=np.float64), float(wind[0]),
                float(wind[1]), float(ee[0]), float(ee[1]))

    def base_acceleration(self, state: PlantState, inputs: PlantInputs) -> np.ndarray:
        """x_b_ddot (3,) from the first block row of Eq 5 (see the module docstring)."""
        return np.array(kernels.base_acceleration(*self._arguments(state, inputs)))

    def step(self, state: PlantState, inputs: PlantInputs, dt: float) -> PlantState:
        """Advance the plant by dt [s]: RK4 with the inputs held over the step."""
        n = self.n
        end = kernels.rk4_step(*self._arguments(state, inputs), dt)
        return PlantState(end[:3], end[3 + n:6 + n], end[3:3 + n], end[6 + n:])

    def torque_map(self, state: PlantState, inputs: PlantInputs) -> tuple[np.ndarray, np.ndarray]:
        """(A (n, n), b (n,)): the joint torques tau = A q_ddot + b [N m] in `state` under the
        inputs' thrust and forces, for any joint acceleration q_ddot held over the step."""
        a, b = kernels.torque_map(*self._arguments(state, inputs))
        return a, b

    def observe(self, state: PlantState, inputs: PlantInputs) -> Observation:
        """Everything the plant publishes about `state` while `inputs` act on it."""
        return Observation(*kernels.observe(*self._arguments(state, inputs)))


@dataclasses.dataclass(slots=True)
class Observation:
    """Ground truth derived from a state and the inputs acting on it (UamState fields)."""

    base_acceleration: np.ndarray   # (3,)
    tau: np.ndarray                 # joint torques of the prescribed motion [N m]
    ee_position: np.ndarray         # (2,)
    ee_velocity: np.ndarray         # (2,)
    cog_position: np.ndarray        # (2,)
    momentum: np.ndarray            # (p_x, p_z, K about the base CoG)
