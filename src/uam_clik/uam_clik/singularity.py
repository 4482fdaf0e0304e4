"""Solving the CLIK's linear systems robustly near singularities (Sec 3, Sec 5).

The paper inverts (or pseudo-inverts, for a redundant arm) J_gen or the stacked
matrix of Eq 23. For a full-row-rank A (m x k, m <= k) the minimum-norm solution is
A^T (A A^T)^-1 b, which for a square A is A^-1 b. Its manipulability
w = sqrt(det(A A^T)) measures how far A is from losing rank. Below a threshold
the solve switches to damped least squares, A^T (A A^T + lambda^2 I)^-1 b, which
stays finite at the singularity itself, and the step is flagged singular.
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
    return robust_solve(a, np.zeros(len(a)), 0.0, 1.0).manipulability


def robust_solve(a: np.ndarray, b: np.ndarray, threshold: float, damping: float) -> Solution:
    """Minimum-norm solution of A x = b; damped least squares when w(A) < threshold (kernels.robust_solve)."""
    x, w, singular = kernels.robust_solve(np.ascontiguousarray(a, dtype=np.float64),
                                          np.asarray(b, dtype=np.float64), float(threshold), float(damping))
    return Solution(x, float(w), bool(singular))
