"""The spatial plant and URDF: an arm read from a URDF file, and the whole vehicle written as one.

Reading (the URDF standard, http://wiki.ros.org/urdf/XML): the chain of joints from a `root` link to a
`tip` link; a joint's origin xyz/rpy (default zero), axis (default 1 0 0), type (revolute, continuous,
prismatic or fixed) and limit (lower, upper, effort, velocity); a link's inertial origin xyz/rpy, mass
and inertia. A fixed joint is folded into the next movable joint's origin, and the mass of the link it
carries into the link before it (one rigid body); the tip's fixed offset from the last movable link is
the end-effector. A link fixed to the root with mass, or a massive link off the root-tip chain, is
refused (the base's own mass and inertia are the vehicle's, and the arm a serial chain).

Writing: `base_link` (frame at the base CoG, the base's mass and inertia) with the rotors as massless
fixed frames `rotor_<i>`, a fixed `arm_mount` at the mount pose, the arm's links `link_<i>` and a fixed
`end_effector` at the tip: pinocchio and the viewers read it, with a free-flyer root joint for the base.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ElementTree
from typing import Any, NamedTuple

import numpy as np

from uam_sim.models.spatial.params import ArmJoint, Matrix3, SpatialParams, Triple
from uam_sim.models.spatial.rotations import matrix_rpy, rpy_matrix
from uam_sim.params import ParameterError, quoted, vector

UNBOUNDED = 1e9      # what a written limit says for none (the format has no infinity); read back as none
MOVABLE = {'revolute': 'revolute', 'continuous': 'revolute', 'prismatic': 'prismatic'}
BASE_LINK, MOUNT, END_EFFECTOR = 'base_link', 'arm_mount', 'end_effector'


class UrdfArm(NamedTuple):
    joints: tuple[ArmJoint, ...]
    ee: Triple


class _Body(NamedTuple):
    """A link's inertial in some frame: mass, CoG, inertia about the CoG."""

    mass: float
    cog: np.ndarray
    inertia: np.ndarray

    def moved(self, rotation: np.ndarray, position: np.ndarray) -> _Body:
        return _Body(self.mass, position + rotation @ self.cog, rotation @ self.inertia @ rotation.T)

    def merged(self, other: _Body) -> _Body:
        """The two as one rigid body (parallel axes to their common CoG)."""
        mass = self.mass + other.mass
        if mass == 0.0:
            return self
        cog = (self.mass * self.cog + other.mass * other.cog) / mass
        inertia = self.inertia + other.inertia
        for part in (self, other):
            r = part.cog - cog
            inertia = inertia + part.mass * (np.dot(r, r) * np.eye(3) - np.outer(r, r))
        return _Body(mass, cog, inertia)


NOTHING = _Body(0.0, np.zeros(3), np.zeros((3, 3)))


def _triple(element: ElementTree.Element | None, name: str, default: str, where: str) -> np.ndarray:
    text = default if element is None else element.get(name, default)
    try:
        values = [float(v) for v in text.split()]
    except ValueError:
        raise ParameterError(f'{where}: expected 3 numbers, got {quoted(text)}') from None
    return np.array(vector(where, values, 3))


def _origin(element: ElementTree.Element, where: str) -> tuple[np.ndarray, np.ndarray]:
    origin = element.find('origin')
    return rpy_matrix(tuple(_triple(origin, 'rpy', '0 0 0', f'{where}.origin.rpy'))), _triple(
        origin, 'xyz', '0 0 0', f'{where}.origin.xyz')


def _inertial(link: ElementTree.Element, where: str) -> _Body:
    inertial = link.find('inertial')
    if inertial is None:
        return NOTHING
    rotation, position = _origin(inertial, f'{where}.inertial')
    mass_element, tensor = inertial.find('mass'), inertial.find('inertia')
    try:
        mass = float(mass_element.get('value', '0')) if mass_element is not None else 0.0
        i = {k: float(tensor.get(k, '0')) if tensor is not None else 0.0
             for k in ('ixx', 'ixy', 'ixz', 'iyy', 'iyz', 'izz')}
    except ValueError:
        raise ParameterError(f'{where}.inertial: mass and inertia must be numbers') from None
    matrix = np.array([[i['ixx'], i['ixy'], i['ixz']], [i['ixy'], i['iyy'], i['iyz']], [i['ixz'], i['iyz'], i['izz']]])
    return _Body(mass, np.zeros(3), matrix).moved(rotation, position)


def _limit(joint: ElementTree.Element, name: str, none: float, where: str) -> float:
    limit = joint.find('limit')
    text = None if limit is None else limit.get(name)
    if text is None:
        return none
    try:
        value = float(text)
    except ValueError:
        raise ParameterError(f'{where}.limit.{name}: expected a number, got {quoted(text)}') from None
    return none if abs(value) >= UNBOUNDED else value


def _end(joint: ElementTree.Element, tag: str) -> str:
    """The link a joint's <parent> or <child> names."""
    element = joint.find(tag)
    link = None if element is None else element.get('link')
    if link is None:
        raise ParameterError(f"urdf joint {joint.get('name', '?')}: no <{tag} link=...>")
    return link


def _chain(links: dict[str, ElementTree.Element], by_child: dict[str, ElementTree.Element], root: str,
           tip: str) -> list[ElementTree.Element]:
    """The joints from `root` to `tip`; a ParameterError if `tip` does not descend from `root` or a link
    with mass hangs off that chain below the root."""
    for name in (root, tip):
        if name not in links:
            raise ParameterError(f'urdf: no link {quoted(name)}')
    path = []
    link = tip
    while link != root:
        if link not in by_child:
            raise ParameterError(f'urdf: link {quoted(tip)} does not descend from {quoted(root)}')
        path.append(by_child[link])
        link = _end(by_child[link], 'parent')
    path.reverse()
    on_path = {root, *(_end(j, 'child') for j in path)}
    below, found = [root], set()
    while below:        # the links that descend from the root: the arm and whatever hangs on it
        parent = below.pop()
        children = [child for child, j in by_child.items() if _end(j, 'parent') == parent]
        found.update(children)
        below.extend(children)
    for name in sorted(found - on_path):
        if name in links and _inertial(links[name], f'urdf link {name}').mass > 0.0:
            raise ParameterError(f'urdf: link {quoted(name)} carries mass off the chain {root} -> {tip} '
                                 '(a serial arm only)')
    return path


def _movable(element: ElementTree.Element, kind: str, rotation: np.ndarray, position: np.ndarray,
             where: str) -> dict[str, Any]:
    """The fields of an ArmJoint but its link's, for a movable joint at (rotation, position) in the last
    movable link's frame."""
    if kind not in MOVABLE:
        raise ParameterError(f'{where}: type {quoted(kind)} is not one of revolute, continuous, prismatic, fixed')
    axis = _triple(element.find('axis'), 'xyz', '1 0 0', f'{where}.axis')
    norm = float(np.linalg.norm(axis))
    if norm == 0.0:
        raise ParameterError(f'{where}.axis: must not be zero')
    bounded = kind != 'continuous'
    return {'name': element.get('name', ''), 'kind': MOVABLE[kind], 'xyz': _floats(position),
            'rpy': matrix_rpy(rotation), 'axis': _floats(axis / norm),
            'lower': _limit(element, 'lower', -math.inf, where) if bounded else -math.inf,
            'upper': _limit(element, 'upper', math.inf, where) if bounded else math.inf,
            'effort': _limit(element, 'effort', math.inf, where) or math.inf,
            'velocity': _limit(element, 'velocity', math.inf, where) or math.inf}


def arm_from_urdf(text: str, root: str, tip: str) -> UrdfArm:
    """The serial arm from link `root` (fixed to the base) to link `tip` of the URDF `text`."""
    try:
        robot = ElementTree.fromstring(text)
    except ElementTree.ParseError as error:
        raise ParameterError(f'urdf: not valid XML ({error})') from None
    links = {link.get('name', ''): link for link in robot.findall('link')}
    by_child = {_end(j, 'child'): j for j in robot.findall('joint')}
    path = _chain(links, by_child, root, tip)
    joints: list[dict[str, Any]] = []
    bodies: list[_Body] = []
    rotation, position = np.eye(3), np.zeros(3)     # the current frame in the last movable link's (or root's)
    for element in path:
        name, kind = element.get('name', ''), element.get('type', '')
        where = f'urdf joint {name}'
        child = _end(element, 'child')
        joint_rot, joint_pos = _origin(element, where)
        rotation, position = rotation @ joint_rot, position + rotation @ joint_pos
        if child not in links:
            raise ParameterError(f'{where}: no link {quoted(child)}')
        body = _inertial(links[child], f'urdf link {child}')
        if kind == 'fixed':
            if not joints:
                if body.mass > 0.0:
                    raise ParameterError(f'urdf: link {quoted(child)} is fixed to the root {quoted(root)} and has '
                                         'mass: add it to the base\'s mass and inertia')
                continue
            bodies[-1] = bodies[-1].merged(body.moved(rotation, position))
            continue
        joints.append(_movable(element, kind, rotation, position, where))
        bodies.append(body)
        rotation, position = np.eye(3), np.zeros(3)
    if not joints:
        raise ParameterError(f'urdf: no movable joint between {quoted(root)} and {quoted(tip)}')
    return UrdfArm(tuple(ArmJoint(**joint, mass=body.mass, cog=_floats(body.cog), inertia=_rows(body.inertia),
                                  key=f'urdf joint {joint["name"]}')
                         for joint, body in zip(joints, bodies, strict=True)), _floats(position))


def _floats(values: np.ndarray) -> Triple:
    return float(values[0]), float(values[1]), float(values[2])


def _rows(matrix: np.ndarray) -> Matrix3:
    return _floats(matrix[0]), _floats(matrix[1]), _floats(matrix[2])


def _fmt(*values: float) -> str:
    return ' '.join(repr(float(v)) for v in values)


def _link(robot: ElementTree.Element, name: str, body: _Body | None = None,
          visual: ElementTree.Element | None = None) -> None:
    link = ElementTree.SubElement(robot, 'link', name=name)
    if body is not None:
        inertial = ElementTree.SubElement(link, 'inertial')
        ElementTree.SubElement(inertial, 'origin', xyz=_fmt(*body.cog), rpy='0 0 0')
        ElementTree.SubElement(inertial, 'mass', value=_fmt(body.mass))
        i = body.inertia
        ElementTree.SubElement(inertial, 'inertia', ixx=_fmt(i[0, 0]), ixy=_fmt(i[0, 1]), ixz=_fmt(i[0, 2]),
                               iyy=_fmt(i[1, 1]), iyz=_fmt(i[1, 2]), izz=_fmt(i[2, 2]))
    if visual is not None:
        link.append(visual)


def _cylinder(radius: float, length: float, xyz: Triple = (0.0, 0.0, 0.0),
              rpy: Triple = (0.0, 0.0, 0.0)) -> ElementTree.Element:
    visual = ElementTree.Element('visual')
    ElementTree.SubElement(visual, 'origin', xyz=_fmt(*xyz), rpy=_fmt(*rpy))
    geometry = ElementTree.SubElement(visual, 'geometry')
    ElementTree.SubElement(geometry, 'cylinder', radius=_fmt(radius), length=_fmt(length))
    return visual


def _joint(robot: ElementTree.Element, name: str, kind: str, parent: str, child: str, xyz: Triple, rpy: Triple,
           joint: ArmJoint | None = None) -> None:
    element = ElementTree.SubElement(robot, 'joint', name=name, type=kind)
    ElementTree.SubElement(element, 'parent', link=parent)
    ElementTree.SubElement(element, 'child', link=child)
    ElementTree.SubElement(element, 'origin', xyz=_fmt(*xyz), rpy=_fmt(*rpy))
    if joint is not None:
        ElementTree.SubElement(element, 'axis', xyz=_fmt(*joint.axis))
        lower, upper, effort, velocity = (max(-UNBOUNDED, min(UNBOUNDED, v))
                                          for v in (joint.lower, joint.upper, joint.effort, joint.velocity))
        ElementTree.SubElement(element, 'limit', lower=_fmt(lower), upper=_fmt(upper), effort=_fmt(effort),
                               velocity=_fmt(velocity))


def axis_rpy(axis: Triple) -> Triple:
    """An rpy that turns +z onto `axis` (a rotor's drawn disc)."""
    x, y, z = axis
    return 0.0, math.atan2(math.hypot(x, y), z), math.atan2(y, x)


def urdf(params: SpatialParams, cylinder_radius: float = 0.454, cylinder_height: float = 0.175,
         rotor_radius: float = 0.12) -> str:
    """The URDF text of the vehicle (the module docstring); the base drawn as the cylinder the wind acts on."""
    robot = ElementTree.Element('robot', name='uam_spatial')
    _link(robot, BASE_LINK, _Body(params.mass, np.zeros(3), np.array(params.inertia)),
          _cylinder(cylinder_radius, cylinder_height))
    for i, rotor in enumerate(params.rotors):
        _link(robot, f'rotor_{i + 1}', visual=_cylinder(rotor_radius, 0.005))
        _joint(robot, f'rotor_{i + 1}_joint', 'fixed', BASE_LINK, f'rotor_{i + 1}', rotor.position,
               axis_rpy(rotor.axis))
    arm = params.arm
    _link(robot, MOUNT)
    _joint(robot, f'{MOUNT}_joint', 'fixed', BASE_LINK, MOUNT, arm.mount_xyz, arm.mount_rpy)
    parent = MOUNT
    for i, joint in enumerate(arm.joints):
        child = f'link_{i + 1}'
        _link(robot, child, _Body(joint.mass, np.array(joint.cog), np.array(joint.inertia)))
        _joint(robot, joint.name, joint.kind, parent, child, joint.xyz, joint.rpy, joint)
        parent = child
    _link(robot, END_EFFECTOR)
    _joint(robot, f'{END_EFFECTOR}_joint', 'fixed', parent, END_EFFECTOR, arm.ee, (0.0, 0.0, 0.0))
    ElementTree.indent(robot)
    return '<?xml version="1.0"?>\n' + ElementTree.tostring(robot, encoding='unicode') + '\n'
