"""The rotors: their effectiveness matrix and the allocation of a body wrench to rotor thrusts within
[0, f_max] (docs/spatial_model.md, "Rotors and allocation").

Rotor i at r_i (base frame, from the base CoG) pushes f_i along its unit axis d_i and, turning about
spin_i d_i, drags the base with -spin_i (k_m / k_f) f_i d_i, so its column of the 6 x r effectiveness
matrix is (d_i, r_i x d_i - spin_i (k_m / k_f) d_i): force and moment about the base CoG in base axes
per newton of thrust. The wrench a base controller commands is (thrust along base z, tau_x, tau_y,
tau_z): the rows 2..5 of that matrix, B (4 x r). A layout whose B has rank < 4 cannot produce some
axis independently of the others and is refused when the model is built.

The allocation is the redistributed pseudo-inverse (Bodson 2002, "Evaluation of optimization methods
for control allocation", JGCD 25(4)): f = B^+ w; every rotor outside [0, f_max] is clipped to its
limit and fixed, the rest are solved again by the pseudo-inverse of their columns for what the fixed
ones leave, until none is outside. Within the limits it is B^+ w exactly (B f = w to rounding); when a
rotor saturates, the report names the rotors at a limit and the wrench they give.
"""

from __future__ import annotations

from typing import NamedTuple

import numba
import numpy as np

from uam_sim.models.spatial.params import RotorParams
from uam_sim.params import ParameterError

AXES = ('thrust', 'roll torque', 'pitch torque', 'yaw torque')
RANK_TOLERANCE = 1e-9   # relative to the largest singular value of B


class Rotors(NamedTuple):
    """A rotor layout as the allocation takes it."""

    effectiveness: np.ndarray   # (6, r): force, moment about the base CoG per newton (base axes)
    controlled: np.ndarray      # (4, r): B, the rows (force z, tau_x, tau_y, tau_z)
    inverse: np.ndarray         # (r, 4): B^+
    f_max: np.ndarray           # (r,) [N]


class Allocation(NamedTuple):
    """Rotor thrusts for a requested wrench, and what they give."""

    thrusts: np.ndarray         # (r,) [N], each in [0, f_max]
    saturated: np.ndarray       # (r,) bool: at a limit the request would have passed
    wrench: np.ndarray          # (4,) B f: (thrust [N], tau_x, tau_y, tau_z [N m]); the request if none saturated


def effectiveness(layout: tuple[RotorParams, ...]) -> np.ndarray:
    """The 6 x r effectiveness matrix of the module docstring."""
    columns = []
    for rotor in layout:
        axis = np.array(rotor.axis)
        columns.append(np.concatenate([axis, np.cross(rotor.position, axis) - rotor.spin * rotor.torque_per_thrust
                                       * axis]))
    return np.array(columns).T.copy()


def rank(matrix: np.ndarray) -> int:
    singular = np.linalg.svd(matrix, compute_uv=False)
    return int(np.sum(singular > RANK_TOLERANCE * singular[0])) if singular.size and singular[0] > 0 else 0


def rotors(layout: tuple[RotorParams, ...]) -> Rotors:
    """The layout's matrices; a ParameterError naming the axes it cannot produce if B has rank < 4."""
    full = effectiveness(layout)
    controlled = full[2:6].copy()
    found = rank(controlled)
    if found < 4:
        dependent = [name for k, name in enumerate(AXES) if rank(np.delete(controlled, k, axis=0)) == found]
        raise ParameterError(f"plant.rotors: the layout of {len(layout)} rotors cannot produce "
                             f"{' and '.join(dependent)} independently (its effectiveness matrix of thrust, roll, "
                             f"pitch and yaw torque has rank {found} < 4)")
    return Rotors(full, controlled, np.linalg.pinv(controlled), np.array([r.f_max for r in layout]))


@numba.njit(cache=True)
def redistributed(controlled: np.ndarray, inverse: np.ndarray, f_max: np.ndarray,
                  wrench: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(thrusts, saturated) by the redistributed pseudo-inverse (the module docstring)."""
    r = f_max.shape[0]
    thrusts = inverse @ wrench
    saturated = np.zeros(r, dtype=np.bool_)
    for _ in range(r + 1):
        clipped = False
        for i in range(r):
            if not saturated[i] and (thrusts[i] < 0.0 or thrusts[i] > f_max[i]):
                thrusts[i] = min(max(thrusts[i], 0.0), f_max[i])
                saturated[i] = True
                clipped = True
        free = np.flatnonzero(~saturated)
        if not clipped or free.size == 0:
            break
        rest = wrench.copy()
        for i in range(r):
            if saturated[i]:
                rest -= controlled[:, i] * thrusts[i]
        solved = np.linalg.pinv(np.ascontiguousarray(controlled[:, free])) @ rest
        for k in range(free.size):
            thrusts[free[k]] = solved[k]
    return thrusts, saturated


@numba.njit(cache=True)
def applied_wrench(effectiveness: np.ndarray, controlled: np.ndarray, inverse: np.ndarray, f_max: np.ndarray,
                   actuation: np.ndarray, allocating: bool) -> np.ndarray:
    """The rotors' force and moment about the base CoG (6, base axes) for the actuation: a wrench
    allocated (`allocating`) or thrusts held to [0, f_max]; one compiled call for the plant's step.
    An allocated wrench that saturates no rotor is given as requested (B B^+ w = w: the rounding of
    the round trip, ~1e-15 of the thrust, stays out of the dynamics), with the lateral force B_xy f of
    the thrusts (zero for rotors along base z)."""
    if allocating:
        thrusts, saturated = redistributed(controlled, inverse, f_max, actuation)
        out = effectiveness @ thrusts
        if not saturated.any():
            out[2:6] = actuation
        return out
    return effectiveness @ np.minimum(np.maximum(actuation, 0.0), f_max)


def allocate(layout: Rotors, wrench: np.ndarray) -> Allocation:
    """The thrusts for the requested (thrust, tau_x, tau_y, tau_z) within the limits."""
    thrusts, saturated = redistributed(layout.controlled, layout.inverse, layout.f_max,
                                       np.asarray(wrench, dtype=np.float64))
    return Allocation(thrusts, saturated, layout.controlled @ thrusts)


def clipped(layout: Rotors, thrusts: np.ndarray) -> Allocation:
    """Commanded rotor thrusts held to [0, f_max] (the actuation `rotors`)."""
    requested = np.asarray(thrusts, dtype=np.float64)
    held = np.clip(requested, 0.0, layout.f_max)
    return Allocation(held, held != requested, layout.controlled @ held)
