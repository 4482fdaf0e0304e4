"""The initial configuration of a run (paper Sec 4): end-effector at the path's start,
base CoG and whole-system CoG vertically aligned within a tolerance, arm non-singular,
hover equilibrium.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from scipy.optimize import least_squares

from uam_sim.model.dynamics import gravity_forces
from uam_sim.model.kinematics import configuration, ee_jacobians, system_cog
from uam_sim.params import UamParams

ALIGNMENT_TOLERANCE = 0.005     # [m], the paper's +-5 mm
SINGULAR_MANIPULABILITY = 1e-3  # sqrt(det(J J^T)) [m^2] below which a start counts as singular


class InitialConditionError(ValueError):
    """No admissible initial configuration exists for the requested start point."""


@dataclasses.dataclass(frozen=True)
class InitialCondition:
    base_pose: np.ndarray     # (x, z, pitch)
    q: np.ndarray             # joint angles [rad]
    u1: float                 # hover thrust [N]
    u2: float                 # hover torque [N m]
    cog_offset: float         # x_G - x_B [m]
    manipulability: float     # sqrt(det(J J^T)) of the arm Jacobian


def _residual(params: UamParams, base_pose: np.ndarray, start: np.ndarray, q: np.ndarray) -> np.ndarray:
    config = configuration(params, base_pose, q)
    cog = system_cog(params, config)
    # The alignment residual is scaled so that 5 mm weighs like 1e-6 m of end-effector error:
    # the end-effector must be exact, the alignment only within tolerance.
    return np.concatenate([config.ee - start, [(cog[0] - base_pose[0]) * 2e-4]])


def _manipulability(params: UamParams, base_pose, q) -> float:
    _, jm = ee_jacobians(params, base_pose, q)
    return float(np.sqrt(max(np.linalg.det(jm @ jm.T), 0.0)))


def solve_initial_condition(params: UamParams, start, base_pose=(0.0, 0.0, 0.0),
                            tolerance: float = ALIGNMENT_TOLERANCE) -> InitialCondition:
    """Joint angles that put the end-effector at `start` with the CoGs aligned.

    Searches from several hanging postures (least squares on the end-effector
    position and the CoG offset), keeps the admissible solutions (end-effector
    within 1e-9 m, CoG offset within `tolerance`, manipulability above
    SINGULAR_MANIPULABILITY) and returns the best aligned, then the best
    conditioned. Raises InitialConditionError saying why when none is admissible.
    """
    start = np.asarray(start, float)
    base_pose = np.asarray(base_pose, float)
    n = params.arm.n
    reach = float(np.sum(params.arm.lengths))
    first_joint = configuration(params, base_pose, np.zeros(n)).joints[0]
    distance = float(np.linalg.norm(start - first_joint))
    if distance > reach:
        raise InitialConditionError(
            f'start point {start.tolist()} is out of reach: {distance:.3f} m from joint 1, arm reach {reach:.3f} m')
    guesses = [np.array([-np.pi / 2 + a] + [b] * (n - 1)) for a in np.linspace(-1.2, 1.2, 7)
               for b in (-1.2, -0.6, 0.6, 1.2)]
    candidates = []
    for guess in guesses:
        fit = least_squares(lambda q: _residual(params, base_pose, start, q), guess, method='lm',
                            xtol=1e-15, ftol=1e-15, gtol=1e-15)
        q = np.mod(fit.x + np.pi, 2 * np.pi) - np.pi
        config = configuration(params, base_pose, q)
        offset = float(system_cog(params, config)[0] - base_pose[0])
        ee_error = float(np.linalg.norm(config.ee - start))
        candidates.append((abs(offset) > tolerance, ee_error > 1e-9, -_manipulability(params, base_pose, q),
                           abs(offset), ee_error, q, offset))
    admissible = [c for c in candidates if not c[0] and not c[1] and -c[2] > SINGULAR_MANIPULABILITY]
    if not admissible:
        reachable = [c for c in candidates if not c[1]]
        best = min(reachable, key=lambda c: c[3]) if reachable else min(candidates, key=lambda c: c[4])
        raise InitialConditionError(
            f'no joint configuration puts the end-effector at {start.tolist()} with the system CoG within '
            f'{tolerance * 1e3:.1f} mm of the base CoG vertical and a non-singular arm '
            f'(best: CoG offset {best[3] * 1e3:.1f} mm, manipulability {-best[2]:.2e}, '
            f'end-effector error {best[4]:.1e} m)')
    _, _, neg_manip, _, _, q, offset = min(admissible, key=lambda c: (round(c[3], 6), c[2]))
    u1 = params.total_mass * params.gravity
    u2 = float(gravity_forces(params, base_pose, q)[2])
    return InitialCondition(base_pose, q, u1, u2, offset, -neg_manip)
