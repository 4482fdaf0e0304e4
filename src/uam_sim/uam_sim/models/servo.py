"""The joint servos: what the arm does with a commanded joint acceleration (docs/model.md,
"Joint limits"). Not in the paper, whose servo applies any command exactly; without limits
(the default) this module is not in the loop at all.

Each step the servo of joint i takes the commanded q_ddot_i, held over the step as the plant
holds every input, and limits it by these rules in turn, a later one overriding the earlier:

1. velocity: the rate at the end of the step within +-v_i;
2. acceleration: |q_ddot_i| <= a_i;
3. position, a mechanical end stop: a step that would carry q_i past a bound (further out
   than it is) stops the joint instead, its rate brought to zero over the step; a joint too
   close to stop before the bound lands on it;
4. torque (the plant's servo only): a joint that would need more than tau_i is driven by
   +-tau_i instead, its acceleration following from the coupled dynamics. With the base free,
   tau is affine in q_ddot (the first block row of Eq 5 gives the base acceleration, the
   inverse dynamics the torques), tau = A q_ddot + b; the torque-limited joints S solve
   A_SS q_ddot_S = tau_S - b_S - A_SF q_ddot_F, until no other joint exceeds its limit.

The rules are decided at the start of the step, from the state then (the servo is a
digital one, sampled with the controller). A controller that knows the limits applies rules
1-3 itself (`braking`) with one more: a joint approaching a bound is slowed so that its
acceleration limit can stop it there, |q_dot| <= sqrt(2 a d) with d the distance left; its
commands then never need the end stop, and the servo leaves them as they are.

Which rules acted is a set of bits per joint, as UamState.saturation and ClikStatus.saturation
report it.
"""

from __future__ import annotations

import dataclasses
import math

import numba
import numpy as np

from uam_sim.models.base import PlantInputs, PlantModel, PlantState
from uam_sim.params import JointLimits

jit = numba.njit(cache=True)

# The bits of the rules that acted (UamState.saturation, ClikStatus.saturation).
POSITION, VELOCITY, ACCELERATION, TORQUE = 1, 2, 4, 8
LIMIT_BITS = {'position': POSITION, 'velocity': VELOCITY, 'acceleration': ACCELERATION, 'torque': TORQUE}


def limits_array(limits: JointLimits, n: int) -> np.ndarray:
    """(n, 5): lower, upper [rad], velocity [rad/s], acceleration [rad/s^2], torque [N m]; inf for none."""
    table = np.empty((n, 5))
    table[:, 0], table[:, 1] = -math.inf, math.inf
    table[:, 2:] = math.inf
    if limits.position:
        table[:, :2] = limits.position
    for column, values in enumerate((limits.velocity, limits.acceleration, limits.torque), start=2):
        if values:
            table[:, column] = values
    return table


def kinematic(limits: np.ndarray, q: np.ndarray, dq: np.ndarray, ddq: np.ndarray, dt: float,
              braking: bool) -> tuple[np.ndarray, np.ndarray]:
    """Rules 1-3, with the braking envelope when `braking`: (q_ddot limited, bits per joint)."""
    return _kinematic(limits, q, dq, np.asarray(ddq, dtype=np.float64), dt, braking)


def torque_limited(a: np.ndarray, b: np.ndarray, ddq: np.ndarray,
                   limits: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rule 4: (q_ddot, bits) with every |tau_i| <= limits[i, 4], for the joint torques
    tau = A q_ddot + b [N m] of the coupled system in the step's state (PlantModel.torque_map)."""
    return _torque(a, b, np.asarray(ddq, dtype=np.float64), np.ascontiguousarray(limits[:, 4]))


def apply(plant: PlantModel, limits: np.ndarray, state: PlantState, inputs: PlantInputs,
          dt: float) -> tuple[PlantInputs, np.ndarray]:
    """The plant's servo, rules 1-4: the inputs with the joint accelerations it applies, and
    the bits of the rules that acted."""
    ddq, bits = kinematic(limits, state.q, state.dq, inputs.ddq, dt, False)
    if limits[:, 4].min() < math.inf:
        ddq, torque_bits = torque_limited(*plant.torque_map(state, inputs), ddq, limits)
        bits |= torque_bits
    return dataclasses.replace(inputs, ddq=ddq), bits


@jit
def held_motion(q, dq, ddq, dt):
    """(q, q_dot) at the end of a step of dt [s] with q_ddot held over it, integrated exactly:
    q + dt q_dot + dt^2 q_ddot / 2 [rad], q_dot + dt q_ddot [rad/s] (what a limited command moves the joints to)."""
    return q + dt * dq + 0.5 * dt ** 2 * ddq, dq + dt * ddq


def saturation_steps(bits: np.ndarray, limit: str) -> np.ndarray:
    """Per step, whether any joint had the rule of `limit` act (bits: steps x joints)."""
    if not len(bits):
        return np.zeros(0, bool)
    return np.asarray((np.asarray(bits, dtype=np.uint8) & LIMIT_BITS[limit]).any(axis=1))


@jit
def _kinematic(limits, q, dq, ddq, dt, braking):
    """The joint servo's rules 1-3 , with the braking envelope when `braking`:
    (q_ddot limited, bits per joint); `limits` rows (lower, upper, velocity, acceleration, torque)."""
    n = q.shape[0]
    out = ddq.copy()
    bits = np.zeros(n, np.uint8)
    for i in range(n):
        low, high, v, a = limits[i, 0], limits[i, 1], limits[i, 2], limits[i, 3]
        x = out[i]
        up, down, up_bit, down_bit = v, v, VELOCITY, VELOCITY
        if braking and a < math.inf:
            stop_up, stop_down = math.sqrt(2.0 * a * max(high - q[i], 0.0)), math.sqrt(2.0 * a * max(q[i] - low, 0.0))
            if stop_up < up:
                up, up_bit = stop_up, POSITION
            if stop_down < down:
                down, down_bit = stop_down, POSITION
        if x > (up - dq[i]) / dt:
            x, bits[i] = (up - dq[i]) / dt, bits[i] | up_bit
        elif x < (-down - dq[i]) / dt:
            x, bits[i] = (-down - dq[i]) / dt, bits[i] | down_bit
        if x > a:
            x, bits[i] = a, bits[i] | ACCELERATION
        elif x < -a:
            x, bits[i] = -a, bits[i] | ACCELERATION
        end = q[i] + dq[i] * dt + 0.5 * x * dt * dt
        if end > max(high, q[i]) or end < min(low, q[i]):
            bound = high if end > high else low
            x, bits[i] = -dq[i] / dt, bits[i] | POSITION
            if (q[i] + 0.5 * dq[i] * dt - bound) * (end - bound) > 0.0:
                x = 2.0 * (bound - q[i] - dq[i] * dt) / (dt * dt)
        out[i] = x
    return out, bits


@jit
def _torque(a, b, ddq, tau_max):
    """The joint servo's rule 4 for tau = A q_ddot + b: the joints over their limit take
    +-tau_max and their accelerations from A_SS q_ddot_S = tau_S - b_S - A_SF q_ddot_F, until no
    other joint is over. Returns (q_ddot, bits per joint)."""
    n = ddq.shape[0]
    out = ddq.copy()
    bits = np.zeros(n, np.uint8)
    target = np.zeros(n)
    tau = a @ out + b
    for _ in range(n):
        over = False
        for i in range(n):
            if bits[i] == 0 and abs(tau[i]) > tau_max[i]:
                bits[i], target[i], over = TORQUE, math.copysign(tau_max[i], tau[i]), True
        if not over:
            break
        held = np.nonzero(bits)[0]
        free = np.nonzero(bits == 0)[0]
        rhs = target[held] - b[held] - a[held][:, free] @ out[free]
        out[held] = np.linalg.solve(np.ascontiguousarray(a[held][:, held]), rhs)
        tau = a @ out + b
    return out, bits
