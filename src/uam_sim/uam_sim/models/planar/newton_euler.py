"""The chain recursion of the free-base planar arm (paper Sec 3.2, ref [22]): the one
pass over the links that the plant, its observation and the controllers' model terms
are all computed from.

The forward recursion carries positions, velocities and accelerations from the base
out to the end-effector; the backward recursion carries forces and moments from the
tip back to the base. An independent formulation (Jacobians of every body, H as a sum
over bodies) lives in the tests as their oracle.

The inverse dynamics returns the generalized forces Q = (F_x, F_z, M_pitch about
the base CoG, tau_1..tau_n) that produce a given motion, the right-hand side of
Eq 5 with the end-effector force moved to the left:

    H(xi) xi_ddot + c(xi, xi_dot) + g(xi) - [J_b J]^T F_e = Q.

The recursion is written once, in scalar form, and compiled with numba (`kernels`:
cached on disk, so a process compiles it only the first time); the functions of this
module are its typed entry points. The parameters travel as two arrays (`Chain`):
the base row (m_B, I_B, x_o, z_o, g, M) and one row per link (m_i, I_i, l_i, a_i).

Conventions (docs/conventions.md): the x-z plane, z up; an angle a is the direction
(cos a, sin a); joint angles are relative, link i points along pitch + q_1 + ... + q_i;
joint 1 sits at r_B + R(pitch) (x_o, z_o). Units: SI; angular quantities are scalars
positive from +x toward +z.
"""

from __future__ import annotations

import dataclasses
import functools
from typing import NamedTuple

import numpy as np

from uam_sim.models.planar import kernels
from uam_sim.params import UamParams
from uam_sim.vectors import Vector

ZERO3 = (0.0, 0.0, 0.0)


class PlanarChain(NamedTuple):
    """A parameter set as the kernels take it: the planar model's compiled data, whose type the
    compiled model interface dispatches on (uam_sim.models.compiled, planar/compiled.py)."""

    base: np.ndarray     # (m_B, I_B, x_o, z_o, g, M = m_B + sum m_i)
    links: np.ndarray    # (n, 4): m_i, I_i, l_i, a_i


@functools.lru_cache(maxsize=64)
def chain(params: UamParams) -> PlanarChain:
    arm, uav = params.arm, params.uav
    base = np.array([uav.mass, uav.inertia, *uav.joint_offset, params.gravity, params.total_mass])
    links = np.array([arm.masses, arm.inertias, arm.lengths, arm.com_distances]).T.copy()
    base.setflags(write=False)
    links.setflags(write=False)
    return PlanarChain(base, links)


def _floats(values: Vector) -> np.ndarray:
    return np.asarray(values, dtype=np.float64)


@dataclasses.dataclass(slots=True)
class ChainMotion:
    """Positions, velocities and accelerations of every body of one state."""

    base: np.ndarray                 # r_B (2,) [m]
    base_twist: np.ndarray           # (3,)
    base_acceleration: np.ndarray    # (3,)
    angles: np.ndarray               # absolute link angles theta_i (n,) [rad]
    rates: np.ndarray                # absolute angular rates omega_i (n,) [rad/s]
    accelerations: np.ndarray        # absolute angular accelerations (n,) [rad/s^2]
    joints: np.ndarray               # joint 1..n, then the end-effector (n+1, 2) [m]
    joint_velocities: np.ndarray     # (n+1, 2)
    joint_accelerations: np.ndarray  # (n+1, 2)
    cogs: np.ndarray                 # link CoGs (n, 2) [m]
    cog_velocities: np.ndarray       # (n, 2)
    cog_accelerations: np.ndarray    # (n, 2)

    @property
    def ee(self) -> np.ndarray:
        return self.joints[-1]


def cross(a: Vector, b: Vector) -> float:
    """Planar cross product a_x b_z - a_z b_x (positive from +x toward +z)."""
    return float(a[0]) * float(b[1]) - float(a[1]) * float(b[0])


def forward_recursion(params: UamParams, base_pose: Vector, base_twist: Vector, base_acceleration: Vector,
                      q: Vector, dq: Vector, ddq: Vector) -> ChainMotion:
    """Outward recursion from the base CoG (kernels.forward)."""
    c = chain(params)
    pose, twist, acc = _floats(base_pose), _floats(base_twist), _floats(base_acceleration)
    arrays = kernels.forward(c.base, c.links, pose, twist, acc, _floats(q), _floats(dq), _floats(ddq))
    return ChainMotion(pose[:2].copy(), twist, acc, *arrays)


def positions(params: UamParams, base_pose: Vector, q: Vector) -> ChainMotion:
    """The chain at rest in the configuration (base_pose, q): its positions (Fig 3)."""
    n = params.arm.n
    return forward_recursion(params, base_pose, ZERO3, ZERO3, q, np.zeros(n), np.zeros(n))


def inverse_dynamics(params: UamParams, motion: ChainMotion, ee_force: Vector | None = None,
                     gravity: bool = True) -> np.ndarray:
    """Q (3+n) that produces `motion`, by the inward recursion (kernels.generalized_forces);
    `ee_force` F_e (2,) [N] is external, applied at the end-effector."""
    c = chain(params)
    force = np.zeros(2) if ee_force is None else _floats(ee_force)
    return kernels.generalized_forces(c.base, c.links, motion.base, motion.base_acceleration, motion.joints,
                                      motion.cogs, motion.cog_accelerations, motion.accelerations, force[0],
                                      force[1], c.base[4] if gravity else 0.0)


def composite_base(params: UamParams, motion: ChainMotion) -> tuple[float, float, float]:
    """(k_x, k_z, I) of H_b, the whole system as one rigid body about the base CoG (Eq 5)."""
    c = chain(params)
    return kernels.composite_base(c.base, c.links, motion.base, motion.cogs)


def system_cog(params: UamParams, motion: ChainMotion) -> tuple[float, float]:
    """Whole-system CoG r_G [m]."""
    c = chain(params)
    return kernels.system_cog(c.base, c.links, motion.base, motion.cogs)


def momentum_of(params: UamParams, motion: ChainMotion) -> np.ndarray:
    """(p_x, p_z, K about the base CoG) summed over the bodies (the definition behind Eq 6)."""
    c = chain(params)
    return kernels.momentum(c.base, c.links, motion.base, motion.base_twist, motion.cogs, motion.cog_velocities,
                            motion.rates)


def zero_acceleration_terms(params: UamParams, base_pose: Vector, base_twist: Vector, q: Vector,
                            dq: Vector) -> tuple[np.ndarray, np.ndarray]:
    """(x_e_ddot_0, h_dot_0) of Eqs 27 and 28 (kernels.zero_acceleration_terms)."""
    c = chain(params)
    return kernels.zero_acceleration_terms(c.base, c.links, _floats(base_pose), _floats(base_twist), _floats(q),
                                           _floats(dq))
