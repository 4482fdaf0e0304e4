"""The planar model's implementation of the compiled model interface (uam_sim.models.compiled),
for its data type PlanarChain: what the CLIK kernels call on a planar model they believe in."""

from __future__ import annotations

import math

import numpy as np
from numba import types
from numba.extending import overload

from uam_sim.models import compiled
from uam_sim.models.compiled import ModelTerms
from uam_sim.models.planar import kernels
from uam_sim.models.planar.newton_euler import PlanarChain


def _planar(model: types.Type) -> bool:
    return isinstance(model, types.BaseNamedTuple) and model.instance_class is PlanarChain


@overload(compiled.terms)
def _terms(model, pose, q):
    if _planar(model):
        def terms(model, pose, q):
            ee, jb, jm, hb, hbm, cogs = kernels.snapshot(model.base, model.links, pose, q)
            return ModelTerms(ee, jb, jm, hb, hbm, cogs)
        return terms
    return None


@overload(compiled.zero_acceleration_terms)
def _zero_acceleration_terms(model, pose, twist, q, dq):
    if _planar(model):
        return lambda model, pose, twist, q, dq: kernels.zero_acceleration_terms(model.base, model.links, pose,
                                                                                 twist, q, dq)
    return None


@overload(compiled.known_wrench)
def _known_wrench(model, pose, cogs, actuation):
    """(f_ext, m_ext) of Eqs 15-16 with these masses: f_ext = (-U1 sin pitch, U1 cos pitch - M g),
    m_ext = U2 - g sum m_i (c_i - r_B)_x (about the base CoG); `actuation` (U1, U2)."""
    if _planar(model):
        def known_wrench(model, pose, cogs, actuation):
            u1, u2 = actuation[0], actuation[1]
            base, links = model.base, model.links
            pitch, g = pose[2], base[4]
            first_moment_x = np.dot(np.ascontiguousarray(links[:, 0]), cogs[:, 0] - pose[0])
            return np.array([-u1 * math.sin(pitch), u1 * math.cos(pitch) - base[5] * g, u2 - first_moment_x * g])
        return known_wrench
    return None


@overload(compiled.momentum_rate)
def _momentum_rate(model, wrench, twist, p):
    """h_dot = (f_ext, m_ext - v_B x p): K is about the moving base CoG."""
    if _planar(model):
        return lambda model, wrench, twist, p: np.array([wrench[0], wrench[1],
                                                         wrench[2] - (twist[0] * p[1] - twist[1] * p[0])])
    return None


@overload(compiled.arm_offset_cost)
def _arm_offset_cost(model, pose, cogs):
    """1/2 d^2, d [m] the horizontal distance of the arm's CoG from the base CoG."""
    if _planar(model):
        def arm_offset_cost(model, pose, cogs):
            masses = np.ascontiguousarray(model.links[:, 0])
            d = np.dot(masses, cogs[:, 0] - pose[0]) / masses.sum()
            return 0.5 * d * d
        return arm_offset_cost
    return None


@overload(compiled.displaced)
def _displaced(model, pose, delta):
    """pose + delta: (x, z, pitch) is a vector space (PlanarModel.displaced)."""
    if _planar(model):
        return lambda model, pose, delta: pose + delta
    return None
