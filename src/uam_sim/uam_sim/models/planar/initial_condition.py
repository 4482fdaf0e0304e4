"""The initial configuration of a run (paper Sec 4): end-effector at the path's start,
base CoG and whole-system CoG vertically aligned within a tolerance, arm non-singular,
hover equilibrium.
"""

from __future__ import annotations

import math

import numpy as np

from uam_sim.models.planar.newton_euler import inverse_dynamics, positions, system_cog
from uam_sim.models.planar.snapshot import snapshot
from uam_sim.models.start import InitialCondition, InitialParams
from uam_sim.params import ParameterError, UamParams
from uam_sim.vectors import Vector

ALIGNMENT_TOLERANCE = 0.005     # [m], the paper's +-5 mm
SINGULAR_MANIPULABILITY = 1e-3  # sqrt(det(J J^T)) [m^2] below which a start counts as singular


class InitialConditionError(ParameterError):
    """No admissible initial configuration exists for the requested start point."""


def _residual(params: UamParams, base_pose: np.ndarray, start: np.ndarray, q: np.ndarray) -> np.ndarray:
    chain = positions(params, base_pose, q)
    cog_x = system_cog(params, chain)[0]
    # The alignment residual is scaled so that 5 mm weighs like 1e-6 m of end-effector error:
    # the end-effector must be exact, the alignment only within tolerance.
    return np.array([chain.ee[0] - start[0], chain.ee[1] - start[1], (cog_x - base_pose[0]) * 2e-4])


def _manipulability(params: UamParams, base_pose: np.ndarray, q: np.ndarray) -> float:
    jm = snapshot(params, base_pose, q).jm
    return float(np.sqrt(max(np.linalg.det(jm @ jm.T), 0.0)))


def at_posture(params: UamParams, base_pose: Vector, q: Vector) -> InitialCondition:
    """The hover equilibrium of the posture (base_pose, q), at rest: thrust the total weight,
    torque the gravity moment about the base CoG."""
    base_pose, q = np.asarray(base_pose, float), np.asarray(q, float)
    chain = positions(params, base_pose, q)
    u2 = float(inverse_dynamics(params, chain)[2])
    return InitialCondition(base_pose, q, np.array([params.total_mass * params.gravity, u2]))


def initial_condition(params: UamParams, initial: InitialParams) -> InitialCondition:
    """The run's start: at the given posture initial.q, or solved for initial.ee_start."""
    if not initial.q:
        return solve_initial_condition(params, initial.ee_start, initial.base_pose)
    if len(initial.q) != params.arm.n:
        raise ParameterError(f'initial.q: expected {params.arm.n} joint angles (one per link), got {len(initial.q)}')
    start = at_posture(params, initial.base_pose, initial.q)
    ee = positions(params, initial.base_pose, initial.q).ee
    if math.dist(ee.tolist(), initial.ee_start) > 1e-6:
        raise ParameterError(f'initial.q: puts the end-effector at ({ee[0]:.6f}, {ee[1]:.6f}), not at '
                             f'initial.ee_start {list(initial.ee_start)}')
    return start


def solve_initial_condition(params: UamParams, start: Vector,
                            base_pose: Vector = InitialParams.base_pose,
                            tolerance: float = ALIGNMENT_TOLERANCE) -> InitialCondition:
    """Joint angles that put the end-effector at `start` with the CoGs aligned.

    Searches from several hanging postures (least squares on the end-effector
    position and the CoG offset), keeps the admissible solutions (end-effector
    within 1e-9 m, CoG offset within `tolerance`, manipulability above
    SINGULAR_MANIPULABILITY) and returns the best aligned, then the best
    conditioned. Raises InitialConditionError saying why when none is admissible.
    """
    # Imported here: every node imports this module, and one handed its posture by the launcher
    # never solves, so it need not pay for importing scipy.optimize at start-up.
    from scipy.optimize import least_squares

    start = np.asarray(start, float)
    pose = np.asarray(base_pose, float)
    n = params.arm.n
    reach = float(np.sum(params.arm.lengths))
    distance = float(np.linalg.norm(start - np.array(positions(params, pose, np.zeros(n)).joints[0])))
    if distance > reach:
        raise InitialConditionError(
            f'start point {start.tolist()} is out of reach: {distance:.3f} m from joint 1, arm reach {reach:.3f} m')
    guesses = [np.array([-np.pi / 2 + a] + [b] * (n - 1)) for a in np.linspace(-1.2, 1.2, 7)
               for b in (-1.2, -0.6, 0.6, 1.2)]
    candidates = []
    for guess in guesses:
        # Levenberg-Marquardt needs as many residuals (3) as unknowns; longer arms take a trust region.
        fit = least_squares(lambda q: _residual(params, pose, start, q), guess, method='lm' if n <= 3 else 'trf',
                            xtol=1e-15, ftol=1e-15, gtol=1e-15)
        q = np.mod(fit.x + np.pi, 2 * np.pi) - np.pi
        chain = positions(params, pose, q)
        offset = float(system_cog(params, chain)[0] - pose[0])
        ee_error = float(np.linalg.norm(np.array(chain.ee) - start))
        candidates.append((abs(offset) > tolerance, ee_error > 1e-9, -_manipulability(params, pose, q),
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
    q = min(admissible, key=lambda c: (round(c[3], 6), c[2]))[5]
    return at_posture(params, pose, q)
