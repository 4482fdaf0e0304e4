"""The spatial model's implementation of the compiled model interface (uam_sim.models.compiled), for
its data type SpatialChain: what the CLIK kernels call on a spatial model they believe in. Momentum
h = (P, L about the base CoG) in world axes, as SpatialModel.terms."""

from __future__ import annotations

import numpy as np
from numba import types
from numba.extending import overload

from uam_sim.models import compiled
from uam_sim.models.compiled import ModelTerms
from uam_sim.models.spatial import kernels
from uam_sim.models.spatial.chain import SpatialChain


def _spatial(model: types.Type) -> bool:
    """Whether numba's type `model` is a SpatialChain."""
    return getattr(model, 'instance_class', None) is SpatialChain


@overload(compiled.terms)
def _terms(model, pose, q):
    """(ee, J_b, J, H_b, H_bm, link CoGs) by the composite-rigid-body pass (kernels.crba)."""
    if _spatial(model):
        return lambda model, pose, q: ModelTerms(*kernels.crba(model, pose, q)[:6])
    return None


@overload(compiled.zero_acceleration_terms)
def _zero_acceleration_terms(model, pose, twist, q, dq):
    if _spatial(model):
        return lambda model, pose, twist, q, dq: kernels.zero_acceleration_terms(model, pose, twist, q, dq)
    return None


@overload(compiled.known_wrench)
def _known_wrench(model, pose, cogs, actuation):
    """(f, m) about the base CoG, world axes: the commanded wrench (unsaturated, chain.actuation_map) turned
    into the world, the weight -M g z and its moment sum m_i (c_i - p_B) x (-g z)."""
    if _spatial(model):
        def known_wrench(model, pose, cogs, actuation):
            body = np.zeros(6)
            for k in range(actuation.shape[0]):
                body += model.actuation_map[:, k] * actuation[k]
            rotation = np.empty((3, 3))
            kernels.quaternion_matrix(pose[3:7], rotation)
            out = np.empty(6)
            kernels.matvec(rotation, body[0:3], out[0:3])
            kernels.matvec(rotation, body[3:6], out[3:6])
            g = model.base[1]
            out[2] -= model.base[2] * g
            for i in range(cogs.shape[0]):
                m = model.masses[i]
                out[3] -= m * g * (cogs[i, 1] - pose[1])    # (r x (0, 0, -m g))_x = -m g r_y
                out[4] += m * g * (cogs[i, 0] - pose[0])    # (r x (0, 0, -m g))_y = m g r_x
            return out
        return known_wrench
    return None


@overload(compiled.momentum_rate)
def _momentum_rate(model, wrench, twist, p):
    """h_dot = (f, m - v_B x P): L is about the moving base CoG."""
    if _spatial(model):
        def momentum_rate(model, wrench, twist, p):
            out = wrench.copy()
            t = np.empty(3)
            kernels.cross(twist[0:3], p, t)
            out[3:6] -= t
            return out
        return momentum_rate
    return None


@overload(compiled.arm_offset_cost)
def _arm_offset_cost(model, pose, cogs):
    """1/2 |d|^2, d [m] the horizontal (x, y) offset of the arm's CoG from the base CoG."""
    if _spatial(model):
        def arm_offset_cost(model, pose, cogs):
            total = dx = dy = 0.0
            for i in range(cogs.shape[0]):
                m = model.masses[i]
                total += m
                dx += m * (cogs[i, 0] - pose[0])
                dy += m * (cogs[i, 1] - pose[1])
            return 0.5 * (dx * dx + dy * dy) / (total * total)
        return arm_offset_cost
    return None
