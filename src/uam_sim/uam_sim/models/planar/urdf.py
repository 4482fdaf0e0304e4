"""The aerial manipulator as a URDF, generated from the plant parameters (any number of links).

The planar base is a virtual chain from `world`: prismatic x, prismatic z, revolute pitch,
then `base_link` and the arm's links `link_1` .. `link_n`, and a fixed `end_effector` frame
at the tip. A rotation about +y turns +x toward -z, the opposite of the project's angle
convention (docs/conventions.md), so every revolute axis is -y: the URDF's joint positions
are exactly the generalized coordinates xi = (x, z, pitch, q_1 .. q_n) with their signs.
The arm's joints carry plant.joint_limits (position, torque as effort,
velocity; 1e9 where none). The plane is the URDF's x-z plane (y = 0). Masses, CoG offsets and inertias about y are the
plant's (Table 2); the out-of-plane inertias never enter planar motion and are set equal to
the in-plane one (a valid inertia tensor). The base link is drawn as the paper's cylinder.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ElementTree

from uam_sim.models.base import WORLD
from uam_sim.params import UamParams, WindParams

AXIS = '0 -1 0'       # revolute axes: positive from +x toward +z
BASE_LINK = 'base_link'
END_EFFECTOR = 'end_effector'
BASE_JOINTS = ('base_x', 'base_z', 'base_pitch')
LINK_RADIUS = 0.01    # [m] of the drawn links
UNBOUNDED = 1e9       # what a URDF limit says for none (the format has no infinity)


def joint_names(n: int) -> tuple[str, ...]:
    """The URDF's movable joints in the order of xi = (x, z, pitch, q_1 .. q_n)."""
    return (*BASE_JOINTS, *(f'joint_{i + 1}' for i in range(n)))


def link_names(n: int) -> tuple[str, ...]:
    """The bodies: the base, then the arm's links."""
    return (BASE_LINK, *(f'link_{i + 1}' for i in range(n)))


def _fmt(*values: float) -> str:
    return ' '.join(repr(float(v)) for v in values)


def _link(robot: ElementTree.Element, name: str, mass: float = 0.0, inertia_y: float = 0.0,
          cog_x: float = 0.0, visual: ElementTree.Element | None = None) -> None:
    link = ElementTree.SubElement(robot, 'link', name=name)
    if mass > 0.0:
        inertial = ElementTree.SubElement(link, 'inertial')
        ElementTree.SubElement(inertial, 'origin', xyz=_fmt(cog_x, 0, 0), rpy='0 0 0')
        ElementTree.SubElement(inertial, 'mass', value=_fmt(mass))
        ElementTree.SubElement(inertial, 'inertia', ixx=_fmt(inertia_y), ixy='0', ixz='0', iyy=_fmt(inertia_y),
                               iyz='0', izz=_fmt(inertia_y))
    if visual is not None:
        link.append(visual)


def _visual(shape: str, origin: tuple[float, float, float], rpy: tuple[float, float, float],
            **size: float) -> ElementTree.Element:
    visual = ElementTree.Element('visual')
    ElementTree.SubElement(visual, 'origin', xyz=_fmt(*origin), rpy=_fmt(*rpy))
    geometry = ElementTree.SubElement(visual, 'geometry')
    ElementTree.SubElement(geometry, shape, {key: _fmt(value) for key, value in size.items()})
    return visual


def _joint(robot: ElementTree.Element, name: str, kind: str, parent: str, child: str,
           xyz: tuple[float, float, float] = (0.0, 0.0, 0.0), axis: str | None = None,
           limits: tuple[float, float, float, float] = (-UNBOUNDED, UNBOUNDED, UNBOUNDED, UNBOUNDED)) -> None:
    """A joint; `limits` = (lower, upper, effort, velocity), infinite ones written as UNBOUNDED."""
    joint = ElementTree.SubElement(robot, 'joint', name=name, type=kind)
    ElementTree.SubElement(joint, 'parent', link=parent)
    ElementTree.SubElement(joint, 'child', link=child)
    ElementTree.SubElement(joint, 'origin', xyz=_fmt(*xyz), rpy='0 0 0')
    if axis is not None:
        ElementTree.SubElement(joint, 'axis', xyz=axis)
    if kind != 'fixed':
        lower, upper, effort, velocity = (max(-UNBOUNDED, min(UNBOUNDED, v)) for v in limits)
        ElementTree.SubElement(joint, 'limit', lower=_fmt(lower), upper=_fmt(upper), effort=_fmt(effort),
                               velocity=_fmt(velocity))


def _arm_limits(params: UamParams, i: int) -> tuple[float, float, float, float]:
    """Joint i's (lower, upper, effort, velocity) from plant.joint_limits (inf where none)."""
    limits = params.joint_limits
    lower, upper = limits.position[i] if limits.position else (-math.inf, math.inf)
    return (lower, upper, limits.torque[i] if limits.torque else math.inf,
            limits.velocity[i] if limits.velocity else math.inf)


def urdf(params: UamParams, body: WindParams | None = None) -> str:
    """The URDF text of the plant `params`; `body` gives the cylinder the base is drawn as."""
    body = body or WindParams()
    robot = ElementTree.Element('robot', name='uam')
    _link(robot, WORLD)
    _link(robot, 'base_x_link')
    _link(robot, 'base_z_link')
    cylinder = _visual('cylinder', (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), radius=body.cylinder_radius,
                       length=body.cylinder_height)
    _link(robot, BASE_LINK, params.uav.mass, params.uav.inertia, visual=cylinder)
    _joint(robot, BASE_JOINTS[0], 'prismatic', WORLD, 'base_x_link', axis='1 0 0')
    _joint(robot, BASE_JOINTS[1], 'prismatic', 'base_x_link', 'base_z_link', axis='0 0 1')
    _joint(robot, BASE_JOINTS[2], 'revolute', 'base_z_link', BASE_LINK, axis=AXIS)
    arm = params.arm
    parent, origin = BASE_LINK, (params.uav.joint_offset[0], 0.0, params.uav.joint_offset[1])
    for i, (joint, link) in enumerate(zip(joint_names(arm.n)[3:], link_names(arm.n)[1:], strict=True)):
        length = arm.lengths[i]
        # A cylinder along the link's x axis: rotated from z onto x by +90 degrees about y.
        rod = _visual('cylinder', (length / 2, 0.0, 0.0), (0.0, 1.5707963267948966, 0.0), radius=LINK_RADIUS,
                      length=length)
        _link(robot, link, arm.masses[i], arm.inertias[i], arm.com_distances[i], visual=rod)
        _joint(robot, joint, 'revolute', parent, link, origin, AXIS, _arm_limits(params, i))
        parent, origin = link, (length, 0.0, 0.0)
    _link(robot, END_EFFECTOR)
    _joint(robot, f'{END_EFFECTOR}_joint', 'fixed', parent, END_EFFECTOR, origin)
    ElementTree.indent(robot)
    return '<?xml version="1.0"?>\n' + ElementTree.tostring(robot, encoding='unicode') + '\n'
