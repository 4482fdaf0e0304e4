"""Desired end-effector trajectories (paper Sec 4): circle, horizontal line, hold, and (not in
the paper) waypoints and three paths in space: a horizontal circle, a helix and a lemniscate.

A path is traversed by a rest-to-rest curvilinear abscissa s(t) in [0, 1] over
T_path, then held at its end for T_post. Waypoints (`trajectory.waypoints`, offsets from the start
[m] in the x-z plane, flat: dx_1, dz_1, dx_2, dz_2, ...) are visited in order, each segment of the
polyline rest to rest by the same abscissa over a share of T_path proportional to its length, so
the motion stops at every waypoint with zero velocity and acceleration (C2 in time for the
quintic). The paper's s(t) (its Fig 4) is not given; the default is the quintic polynomial with
zero speed and acceleration at both ends; trapezoidal (constant acceleration, cruise, constant deceleration) and
cycloidal profiles are options. Every quantity is analytic. Units: m, s.

The paper's paths (SHAPES_IN_PLANE) lie in the world's x-z plane, through the end-effector's start; a
model with a y axis (the spatial one) follows them at y = 0, the start's (uam_sim.disturbances.base,
"World axes"). The paths in space (SHAPES_IN_SPACE) leave that plane, so a model without a y axis
refuses them. Each is a curve c(s) of the same abscissa s(t), so it starts and ends at rest as the
circle does: position c(s), velocity c'(s) s_dot, acceleration c''(s) s_dot^2 + c'(s) s_ddot.

- `horizontal_circle`: one turn of diameter D in the horizontal plane through the start, its centre
  at `center_angle` from +x toward +y.
- `helix`: that circle turned `turns` times while z rises by `rise` (uniformly in s).
- `lemniscate`: Gerono's lemniscate x = (w/2) sin phi, y = (w/4) sin 2 phi (phi = 2 pi s), its double
  point at the start, its lobes along +x and -x, `width` w from lobe to lobe, flat in z.
"""

from __future__ import annotations

import dataclasses
import math
from typing import NamedTuple

import numpy as np

from uam_sim.disturbances.base import world_indices
from uam_sim.params import ParameterError, check_number, vector
from uam_sim.vectors import Vector

PROFILES = ('quintic', 'trapezoidal', 'cycloidal')
SHAPES_IN_PLANE = ('circle', 'line', 'hold', 'waypoints')
SHAPES_IN_SPACE = ('horizontal_circle', 'helix', 'lemniscate')
SHAPES = SHAPES_IN_PLANE + SHAPES_IN_SPACE
MAX_WAYPOINTS = 1000


@dataclasses.dataclass(frozen=True)
class Abscissa:
    """s(t), s_dot(t), s_ddot(t) of a rest-to-rest motion from 0 to 1 over `duration`."""

    duration: float
    profile: str = 'quintic'
    accel_fraction: float = 0.25     # trapezoidal: share of the duration spent accelerating

    def __post_init__(self) -> None:
        check_number('trajectory.t_path', self.duration, 0.0, None, low_open=True)
        if self.profile not in PROFILES:
            raise ParameterError(f"trajectory.profile: {self.profile!r} is not one of {', '.join(PROFILES)}")
        check_number('trajectory.accel_fraction', self.accel_fraction, 0.0, 0.5, low_open=True)

    def __call__(self, t: float) -> tuple[float, float, float]:
        T = self.duration
        if t <= 0.0:
            return 0.0, 0.0, 0.0
        if t >= T:
            return 1.0, 0.0, 0.0
        tau = t / T
        if self.profile == 'quintic':
            s = tau ** 3 * (10 - 15 * tau + 6 * tau ** 2)
            ds = 30 * tau ** 2 * (1 - tau) ** 2 / T
            dds = 60 * tau * (1 - tau) * (1 - 2 * tau) / T ** 2
        elif self.profile == 'cycloidal':
            s = tau - math.sin(2 * math.pi * tau) / (2 * math.pi)
            ds = (1 - math.cos(2 * math.pi * tau)) / T
            dds = 2 * math.pi * math.sin(2 * math.pi * tau) / T ** 2
        else:
            f = self.accel_fraction
            peak = 1.0 / (1.0 - f)                  # cruise speed in units of 1 / T
            acc = peak / f                          # in units of 1 / T^2
            if tau < f:
                s, ds, dds = 0.5 * acc * tau ** 2, acc * tau, acc
            elif tau <= 1 - f:
                s, ds, dds = 0.5 * acc * f ** 2 + peak * (tau - f), peak, 0.0
            else:
                r = 1 - tau
                s, ds, dds = 1 - 0.5 * acc * r ** 2, acc * r, -acc
            ds, dds = ds / T, dds / T ** 2
        return s, ds, dds


@dataclasses.dataclass(frozen=True)
class TrajectoryParams:
    """The scenario's `trajectory` section."""

    shape: str = 'circle'
    t_path: float = 7.0                               # [s]
    t_post: float = 1.0                               # [s]
    profile: str = 'quintic'
    diameter: float = 0.15                            # circle [m]
    center_angle: float = math.pi / 2                 # circle: direction from start to centre [rad]
    clockwise: bool = False                           # circle: sense of travel
    turns: float = 2.0                                # helix: turns about its vertical axis [1]
    rise: float = 0.1                                 # helix: the z it climbs over the path [m]
    width: float = 0.2                                # lemniscate: from lobe to lobe, along x [m]
    length: float = 0.1                               # line [m]
    line_angle: float = 0.0                           # line: direction of travel [rad] (0: +x)
    waypoints: tuple[float, ...] = ()                 # waypoints: (dx, dz) from the start, flat [m]

    def __post_init__(self) -> None:
        if self.shape not in SHAPES:
            raise ParameterError(f"trajectory.shape: {self.shape!r} is not one of {', '.join(SHAPES)}")
        check_number('trajectory.t_path', self.t_path, 0.0, None, low_open=True)
        check_number('trajectory.t_post', self.t_post, 0.0, None)
        check_number('trajectory.diameter', self.diameter, 0.0, 10.0, low_open=True)
        check_number('trajectory.length', self.length, 0.0, 10.0)
        check_number('trajectory.center_angle', self.center_angle, -2 * math.pi, 2 * math.pi)
        check_number('trajectory.line_angle', self.line_angle, -2 * math.pi, 2 * math.pi)
        check_number('trajectory.turns', self.turns, 0.0, 20.0, low_open=True)
        check_number('trajectory.rise', self.rise, -10.0, 10.0)
        check_number('trajectory.width', self.width, 0.0, 10.0, low_open=True)
        if not isinstance(self.clockwise, bool):
            raise ParameterError(f'trajectory.clockwise: expected true or false, got {self.clockwise!r}')
        Abscissa(self.t_path, self.profile)
        object.__setattr__(self, 'waypoints', vector('trajectory.waypoints', self.waypoints))
        self._check_waypoints()

    def _check_waypoints(self) -> None:
        points = self.waypoints
        if len(points) % 2 or len(points) > 2 * MAX_WAYPOINTS:
            raise ParameterError(f'trajectory.waypoints: expected pairs dx, dz (2 to {2 * MAX_WAYPOINTS} numbers), '
                                 f'got {len(points)} numbers')
        if self.shape == 'waypoints' and not points:
            raise ParameterError('trajectory.waypoints: the shape waypoints needs at least one (dx, dz)')
        for i, value in enumerate(points):
            check_number(f'trajectory.waypoints[{i}]', value, -10.0, 10.0)
        corners = np.vstack([np.zeros(2), np.reshape(points, (-1, 2))])
        for i, length in enumerate(np.linalg.norm(np.diff(corners, axis=0), axis=1)):
            if length == 0.0:
                raise ParameterError(f'trajectory.waypoints: waypoint {i + 1} repeats the one before it '
                                     '(a segment of length 0)')

    @property
    def duration(self) -> float:
        return self.t_path + self.t_post


class Reference(NamedTuple):
    """The desired end-effector motion at one instant (the fields of uam_sim.topics.EE_REFERENCE)."""

    position: np.ndarray        # x_e,des in the world axes [m]
    velocity: np.ndarray        # [m/s]
    acceleration: np.ndarray    # [m/s^2]


class Curve(NamedTuple):
    """A path in space at abscissa s and its first two derivatives in s, (3,) each in (x, y, z)."""

    point: np.ndarray           # c(s) [m]
    tangent: np.ndarray         # dc/ds [m]
    curvature: np.ndarray       # d^2c/ds^2 [m]


def helix(s: float, radius: float, center_angle: float, sense: float, turns: float, rise: float) -> Curve:
    """The helix about the vertical axis through (radius cos(center_angle), radius sin(center_angle), 0),
    through the origin at s = 0, the angle phi = center_angle + pi + 2 pi turns sense s, z = rise s:
    one turn with rise 0 is the horizontal circle. Relative to the start [m]."""
    k = 2 * math.pi * turns * sense                    # d phi / ds [rad]
    phi0 = center_angle + math.pi                      # the start seen from the axis
    phi = phi0 + k * s
    c, n = math.cos(phi), math.sin(phi)
    # From the start rather than the axis, so that s = 0 is the start exactly (no rounding of cos + pi).
    return Curve(np.array([radius * (c - math.cos(phi0)), radius * (n - math.sin(phi0)), rise * s]),
                 np.array([-radius * k * n, radius * k * c, rise]),
                 np.array([-radius * k ** 2 * c, -radius * k ** 2 * n, 0.0]))


def lemniscate(s: float, width: float) -> Curve:
    """Gerono's lemniscate x = (w/2) sin phi, y = (w/4) sin 2 phi, phi = 2 pi s, from its double point
    (the origin at s = 0 and 1) over the +x lobe and then the -x one. Relative to the start [m]."""
    k = 2 * math.pi
    phi = k * s
    a = width / 2
    return Curve(np.array([a * math.sin(phi), a / 2 * math.sin(2 * phi), 0.0]),
                 np.array([a * k * math.cos(phi), a * k * math.cos(2 * phi), 0.0]),
                 np.array([-a * k ** 2 * math.sin(phi), -2 * a * k ** 2 * math.sin(2 * phi), 0.0]))


class Trajectory:
    """x_e,des(t), its velocity and acceleration in the world `axes` (the model's Dimensions.task), from
    `start` (the end-effector at t = 0, initial.ee_start: (x, z) in the x-z plane, y = 0 in space; or
    (x, y, z) in space, the plane's paths then in the vertical plane through the start)."""

    def __init__(self, params: TrajectoryParams, start: Vector, axes: tuple[str, ...]) -> None:
        if params.shape in SHAPES_IN_SPACE and 'y' not in axes:
            raise ParameterError(f"trajectory.shape: {params.shape!r} leaves the x-z plane and this model's "
                                 f"world axes are {', '.join(axes)}: choose a path of {', '.join(SHAPES_IN_PLANE)} "
                                 'or a model with a y axis (plant.model: spatial)')
        given = np.array(start, dtype=float)
        if len(given) not in (2, 3) or (len(given) == 3 and 'y' not in axes):
            raise ParameterError(f"initial.ee_start: {len(given)} values for a model of world axes "
                                 f"{', '.join(axes)}; expected (x, z){' or (x, y, z)' if 'y' in axes else ''}")
        self.params = params
        self.abscissa = Abscissa(params.t_path, params.profile)
        self._start = given[[0, -1]]                    # (x, z): the plane's paths are computed there
        self._y = float(given[1]) if len(given) == 3 else 0.0
        self._corners = self._start + np.vstack([np.zeros(2), np.reshape(params.waypoints, (-1, 2))])
        lengths = np.linalg.norm(np.diff(self._corners, axis=0), axis=1)
        self._ends = params.t_path * np.cumsum(lengths) / lengths.sum() if len(lengths) else np.zeros(0)
        self._segments = [Abscissa(float(end - begin), params.profile)
                          for begin, end in zip(np.concatenate([[0.0], self._ends])[:-1], self._ends, strict=True)]
        self._plane = [world_indices(axes).index(i) for i in world_indices(('x', 'z'))]   # where x, z go
        self._axes = world_indices(axes)
        self._size = len(axes)

    def __call__(self, t: float) -> Reference:
        """The reference at time t [s]."""
        if self.params.shape in SHAPES_IN_SPACE:
            return self._in_space(t)
        planar = self._in_plane(t)
        if self._size == 2:
            return planar
        embedded = []
        for flat in planar:
            out = np.zeros(self._size)
            out[self._plane] = flat
            embedded.append(out)
        embedded[0][self._axes.index(1)] = self._y          # the plane through the start: y there
        return Reference(*embedded)

    def _in_plane(self, t: float) -> Reference:
        p = self.params
        s, ds, dds = self.abscissa(t)
        x0, z0 = self._start
        if p.shape == 'hold':
            return Reference(np.array([x0, z0]), np.zeros(2), np.zeros(2))
        if p.shape == 'waypoints':
            return self._along_waypoints(t)
        if p.shape == 'line':
            ux, uz = math.cos(p.line_angle), math.sin(p.line_angle)
            return Reference(np.array([x0 + p.length * s * ux, z0 + p.length * s * uz]),
                             np.array([p.length * ds * ux, p.length * ds * uz]),
                             np.array([p.length * dds * ux, p.length * dds * uz]))
        radius = p.diameter / 2
        cx, cz = x0 + radius * math.cos(p.center_angle), z0 + radius * math.sin(p.center_angle)
        sense = -1.0 if p.clockwise else 1.0
        phi0 = p.center_angle + math.pi                 # angle of the start seen from the centre
        phi, dphi, ddphi = phi0 + sense * 2 * math.pi * s, sense * 2 * math.pi * ds, sense * 2 * math.pi * dds
        rx, rz = math.cos(phi), math.sin(phi)           # radial unit vector; the tangent is (-rz, rx)
        return Reference(np.array([cx + radius * rx, cz + radius * rz]),
                         np.array([radius * dphi * -rz, radius * dphi * rx]),
                         np.array([radius * (ddphi * -rz - dphi ** 2 * rx), radius * (ddphi * rx - dphi ** 2 * rz)]))

    def _in_space(self, t: float) -> Reference:
        """The path in space from the start at t by the chain rule through s(t), in the model's axes."""
        p = self.params
        s, ds, dds = self.abscissa(t)
        if p.shape == 'lemniscate':
            curve = lemniscate(s, p.width)
        else:
            turns, rise = (p.turns, p.rise) if p.shape == 'helix' else (1.0, 0.0)
            curve = helix(s, p.diameter / 2, p.center_angle, -1.0 if p.clockwise else 1.0, turns, rise)
        start = np.array([self._start[0], self._y, self._start[1]])
        axes = list(self._axes)
        return Reference((start + curve.point)[axes], (curve.tangent * ds)[axes],
                         (curve.curvature * ds ** 2 + curve.tangent * dds)[axes])

    def _along_waypoints(self, t: float) -> Reference:
        """On the segment that holds t, rest to rest by the profile over its share of T_path."""
        k = min(int(np.searchsorted(self._ends, t, side='right')), len(self._ends) - 1)
        s, ds, dds = self._segments[k](t - (self._ends[k - 1] if k else 0.0))
        a, b = self._corners[k], self._corners[k + 1]
        return Reference(a + (b - a) * s, (b - a) * ds, (b - a) * dds)
