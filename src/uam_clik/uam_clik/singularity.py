"""Solving the CLIK's linear systems robustly near singularities (Sec 3, Sec 5).

The paper inverts (or pseudo-inverts, for a redundant arm) J_gen or the stacked
matrix of Eq 23. For a full-row-rank A (m x k, m <= k) the minimum-norm solution is
A^T (A A^T)^-1 b, which for a square A is A^-1 b. Its manipulability
w = sqrt(det(A A^T)) measures how far A is from losing rank. Every algorithm judges the
arm by one measure, the manipulability of the arm's own Jacobian J: below the threshold
(controller.arm_threshold) the step is flagged singular and the solve switches to damped
least squares, A^T (A A^T + lambda^2 I)^-1 b, which stays finite at the singularity itself.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from uam_clik import kernels


@dataclasses.dataclass(frozen=True)
class Solution:
    x: np.ndarray
    manipulability: float
    singular: bool


def manipulability(a: np.ndarray) -> float:
    """sqrt(det(A A^T)), zero for a rank-deficient A."""
    return robust_solve(a, np.zeros(len(a)), False, 1.0).manipulability


def robust_solve(a: np.ndarray, b: np.ndarray, damped: bool, damping: float) -> Solution:
    """Minimum-norm solution of A x = b, damped least squares when `damped` (kernels.robust_solve)."""
    x, w = kernels.robust_solve(np.ascontiguousarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64),
                                bool(damped), float(damping))
    return Solution(x, float(w), bool(damped))
