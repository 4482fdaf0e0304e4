"""The spatial plant's compiled data: SpatialParams as flat arrays, built once (the type the compiled
model interface dispatches on, as PlanarChain is the planar model's)."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from uam_sim.models.spatial.params import PRISMATIC_KIND, SpatialParams
from uam_sim.models.spatial.rotations import rpy_matrix
from uam_sim.models.spatial.rotors import Rotors, rotors


class SpatialChain(NamedTuple):
    """What the kernels (kernels.py) read; n joints, r rotors."""

    base: np.ndarray            # (m_B, g, M = m_B + sum m_i)
    base_inertia: np.ndarray    # (3, 3) about the base CoG, base axes [kg m^2]
    kinds: np.ndarray           # (n,) int64: 0 revolute, 1 prismatic (kernels.PRISMATIC)
    placement_rot: np.ndarray   # (n, 3, 3) joint i's frame in link i-1's (joint 1: in the base's, mount included)
    placement_pos: np.ndarray   # (n, 3) [m]
    axes: np.ndarray            # (n, 3) in the joint frame
    masses: np.ndarray          # (n,) [kg]
    cogs: np.ndarray            # (n, 3) in the link frame [m]
    inertias: np.ndarray        # (n, 3, 3) about the link CoG, link axes [kg m^2]
    ee: np.ndarray              # (3,) the end-effector in the last link's frame [m]
    effectiveness: np.ndarray   # (6, r) the rotors' force and moment about the base CoG per newton (base axes)
    actuation_map: np.ndarray   # (6, a) that wrench per unit of the actuation, unsaturated: the effectiveness
                                # (actuation rotors) or the selection of (thrust, tau) (wrench)


def build(params: SpatialParams) -> tuple[SpatialChain, Rotors]:
    """The chain of `params` and its rotors (rotors.py), every array read-only."""
    arm = params.arm
    mount_rot, mount_pos = rpy_matrix(arm.mount_rpy), np.array(arm.mount_xyz)
    placement_rot, placement_pos = [], []
    for i, joint in enumerate(arm.joints):
        rotation, position = rpy_matrix(joint.rpy), np.array(joint.xyz)
        if i == 0:
            rotation, position = mount_rot @ rotation, mount_pos + mount_rot @ position
        placement_rot.append(rotation)
        placement_pos.append(position)
    layout = rotors(params.rotors)
    chain = SpatialChain(
        base=np.array([params.mass, params.gravity, params.total_mass]),
        base_inertia=np.array(params.inertia, dtype=np.float64),
        kinds=np.array([1 if j.kind == PRISMATIC_KIND else 0 for j in arm.joints], dtype=np.int64),
        placement_rot=np.array(placement_rot), placement_pos=np.array(placement_pos),
        axes=np.array([j.axis for j in arm.joints]), masses=np.array([j.mass for j in arm.joints]),
        cogs=np.array([j.cog for j in arm.joints]), inertias=np.array([j.inertia for j in arm.joints]),
        ee=np.array(arm.ee, dtype=np.float64), effectiveness=layout.effectiveness,
        actuation_map=layout.effectiveness.copy() if params.actuation == 'rotors' else np.eye(6)[:, 2:].copy())
    for array in chain:
        array.setflags(write=False)
    return chain, layout
