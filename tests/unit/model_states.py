"""Random plant states for the model tests (seeded, reproducible)."""

from __future__ import annotations

import numpy as np

from uam_sim.params import ArmParams, UamParams


def params_for(n: int) -> UamParams:
    """The paper's plant with an n-link arm; link 3+ slightly different so that
    identical links cannot hide an indexing error."""
    arm = ArmParams.uniform(n)
    if n > 2:
        arm = ArmParams(arm.masses[:2] + tuple(0.2 + 0.05 * i for i in range(n - 2)),
                        arm.inertias[:2] + tuple(0.001 + 0.0002 * i for i in range(n - 2)),
                        arm.lengths[:2] + tuple(0.2 + 0.03 * i for i in range(n - 2)),
                        arm.com_distances[:2] + tuple(0.08 + 0.01 * i for i in range(n - 2)))
    return UamParams(arm=arm)


def random_state(rng: np.random.Generator, n: int):
    """(base_pose, q, base_twist, dq) with angles over the full circle."""
    base_pose = np.array([rng.normal(), rng.normal(), rng.uniform(-np.pi, np.pi)])
    q = rng.uniform(-np.pi, np.pi, n)
    return base_pose, q, rng.normal(size=3), rng.normal(size=n)


def along(f, x: np.ndarray, direction: np.ndarray, h: float = 1e-6):
    """Central difference d/ds f(x + s direction) at s = 0 (truncation error ~h^2 |f'''|)."""
    return (f(x + h * direction) - f(x - h * direction)) / (2 * h)


def gradient(f, x: np.ndarray, h: float = 1e-6) -> np.ndarray:
    """Central differences along every coordinate, stacked on the first axis."""
    return np.array([along(f, x, e, h) for e in np.eye(len(x))])
