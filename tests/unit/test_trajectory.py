"""Trajectories: rest-to-rest abscissa profiles and analytic derivatives of the paths."""

from __future__ import annotations

import math

import numpy as np
import pytest

from uam_clik.trajectory import Abscissa, Trajectory, TrajectoryParams, helix, lemniscate
from uam_sim.models.start import InitialParams
from uam_sim.params import ParameterError

H = 1e-6

START = InitialParams().ee_start
PLANE = ('x', 'z')


@pytest.mark.parametrize('profile', ['quintic', 'trapezoidal', 'cycloidal'])
def test_abscissa_rest_to_rest(profile):
    s = Abscissa(7.0, profile)
    assert s(0.0) == (0.0, 0.0, 0.0) and s(7.0) == (1.0, 0.0, 0.0) and s(9.0) == (1.0, 0.0, 0.0)
    for t in np.linspace(0.05, 6.95, 40):
        pos, vel, acc = s(t)
        assert 0.0 < pos < 1.0 and vel > 0.0
        np.testing.assert_allclose(vel, (s(t + H)[0] - s(t - H)[0]) / (2 * H), rtol=1e-6, atol=1e-9)
        if profile != 'trapezoidal' or all(abs(t - c) > 1e-3 for c in (1.75, 5.25)):
            np.testing.assert_allclose(acc, (s(t + H)[1] - s(t - H)[1]) / (2 * H), rtol=1e-5, atol=1e-8)
    # Symmetric profiles cross half-way at half time.
    assert math.isclose(s(3.5)[0], 0.5, abs_tol=1e-12)


def test_quintic_is_smooth_at_the_ends():
    s = Abscissa(7.0)
    assert abs(s(1e-3)[2]) < 1e-3 and abs(s(7.0 - 1e-3)[2]) < 1e-3


@pytest.mark.parametrize('shape', ['circle', 'line'])
def test_paths_have_analytic_derivatives(shape):
    traj = Trajectory(TrajectoryParams(shape=shape), START, PLANE)
    for t in np.linspace(0.1, 6.9, 25):
        x, v, a = traj(t)
        np.testing.assert_allclose(v, (traj(t + H)[0] - traj(t - H)[0]) / (2 * H), atol=1e-8)
        np.testing.assert_allclose(a, (traj(t + H)[1] - traj(t - H)[1]) / (2 * H), atol=1e-7)


def test_circle_geometry():
    p = TrajectoryParams()
    traj = Trajectory(p, START, PLANE)
    start = np.asarray(START)
    center = start + np.array([0.0, 0.075])
    radii = [np.linalg.norm(traj(t)[0] - center) for t in np.linspace(0, 8, 50)]
    np.testing.assert_allclose(radii, 0.075, atol=1e-12)
    np.testing.assert_allclose(traj(0.0)[0], start, atol=1e-15)
    np.testing.assert_allclose(traj(7.0)[0], start, atol=1e-12)      # a full turn
    np.testing.assert_allclose(traj(7.5)[0], start, atol=1e-12)      # held during T_post
    # Counter-clockwise from the bottom: it first moves toward +x.
    assert traj(0.5)[0][0] > start[0]
    assert Trajectory(TrajectoryParams(clockwise=True), START, PLANE)(0.5)[0][0] < start[0]


def test_line_and_hold():
    line = Trajectory(TrajectoryParams(shape='line', length=0.1), START, PLANE)
    np.testing.assert_allclose(line(7.0)[0] - line(0.0)[0], [0.1, 0.0], atol=1e-15)
    hold = Trajectory(TrajectoryParams(shape='hold'), START, PLANE)
    np.testing.assert_array_equal(hold(3.0)[1], [0.0, 0.0])


def test_bad_trajectory_parameters():
    with pytest.raises(ParameterError, match="trajectory.shape: 'spiral' is not one of circle, line, hold"):
        TrajectoryParams(shape='spiral')
    with pytest.raises(ParameterError, match="trajectory.profile: 'cubic' is not one of"):
        TrajectoryParams(profile='cubic')
    with pytest.raises(ParameterError, match=r'trajectory.t_path: 0 is outside the allowed range \(0, inf\]'):
        TrajectoryParams(t_path=0.0)


def test_a_path_in_space_is_the_planar_one_at_y_0():
    planar, spatial = (Trajectory(TrajectoryParams(), START, axes) for axes in (PLANE, ('x', 'y', 'z')))
    for t in (0.0, 2.5, 7.5):
        for flat, embedded in zip(planar(t), spatial(t), strict=True):
            np.testing.assert_array_equal(embedded[[0, 2]], flat)
            assert embedded[1] == 0.0


@pytest.mark.parametrize('shape', ['circle', 'horizontal_circle'])
def test_a_start_off_the_x_z_plane_moves_the_path_with_it(shape):
    """initial.ee_start (x, y, z): the plane's paths in the vertical plane y = y0 through the start, the
    paths in space from the start; everything else as from (x, 0, z). A planar model refuses the y."""
    params = TrajectoryParams(shape=shape)
    moved = Trajectory(params, (START[0], 0.25, START[1]), ('x', 'y', 'z'))
    at_zero = Trajectory(params, START, ('x', 'y', 'z'))
    for t in (0.0, 2.5, 7.5):
        (position, *rates), (reference, *reference_rates) = moved(t), at_zero(t)
        np.testing.assert_allclose(position - [0.0, 0.25, 0.0], reference, rtol=0.0, atol=1e-15)
        for rate, reference_rate in zip(rates, reference_rates, strict=True):
            np.testing.assert_array_equal(rate, reference_rate)
    with pytest.raises(ParameterError, match=r'initial.ee_start: 3 values for a model of world axes x, z; '
                                             r'expected \(x, z\)$'):
        Trajectory(TrajectoryParams(), (START[0], 0.25, START[1]), PLANE)


def test_waypoints_are_visited_in_order_each_segment_rest_to_rest():
    """Three waypoints: each reached at its share of T_path (by length), at rest there; the velocity is
    the derivative of the position and the acceleration that of the velocity (finite differences)."""
    params = TrajectoryParams(shape='waypoints', waypoints=(0.1, 0.0, 0.1, 0.1, 0.0, 0.1), t_path=4.0, t_post=0.5)
    traj = Trajectory(params, START, PLANE)
    start = np.array(START)
    for t, corner in ((0.0, (0.0, 0.0)), (4.0 / 3, (0.1, 0.0)), (8.0 / 3, (0.1, 0.1)), (4.0, (0.0, 0.1)),
                      (4.4, (0.0, 0.1))):
        reference = traj(t)
        np.testing.assert_allclose(reference.position, start + corner, atol=1e-12)
        np.testing.assert_allclose(reference.velocity, 0.0, atol=1e-12)
    h = 1e-6
    for t in (0.3, 1.9, 3.1):
        np.testing.assert_allclose((traj(t + h).position - traj(t - h).position) / (2 * h), traj(t).velocity,
                                   atol=1e-8)
        np.testing.assert_allclose((traj(t + h).velocity - traj(t - h).velocity) / (2 * h), traj(t).acceleration,
                                   atol=1e-6)


@pytest.mark.parametrize('waypoints, message', [
    ((0.1,), r'trajectory.waypoints: expected pairs dx, dz \(2 to 2000 numbers\), got 1 numbers'),
    ((0.1, 0.0, 0.1, 0.0), 'waypoint 2 repeats the one before it'),
    ((20.0, 0.0), r'trajectory.waypoints\[0\]: 20 is outside the allowed range \[-10, 10\]'),
    ((), 'the shape waypoints needs at least one'),
])
def test_bad_waypoints_are_refused_by_name(waypoints, message):
    with pytest.raises(ParameterError, match=message):
        TrajectoryParams(shape='waypoints', waypoints=waypoints)


SPACE = ('x', 'y', 'z')
START_3D = np.array([START[0], 0.0, START[1]])
SPATIAL = {
    'horizontal_circle': TrajectoryParams(shape='horizontal_circle', diameter=0.2, center_angle=0.3),
    'helix': TrajectoryParams(shape='helix', diameter=0.2, center_angle=-1.0, clockwise=True, turns=2.0,
                              rise=0.1),
    'lemniscate': TrajectoryParams(shape='lemniscate', width=0.2, profile='cycloidal'),
}


@pytest.mark.parametrize('shape', sorted(SPATIAL))
def test_paths_in_space_start_and_end_at_rest_with_analytic_derivatives(shape):
    """At rest at (ee_start x, 0, ee_start z) at t = 0 and at the end; between, the velocity and the
    acceleration are the finite differences of the position and of the velocity, and the curve's own
    tangent and curvature (in s) those of its point."""
    params = SPATIAL[shape]
    traj = Trajectory(params, START, SPACE)
    first = traj(0.0)
    np.testing.assert_array_equal(first.position, START_3D)
    np.testing.assert_array_equal(first.velocity, 0.0)
    np.testing.assert_array_equal(first.acceleration, 0.0)
    last = traj(params.duration)
    np.testing.assert_allclose(last.velocity, 0.0, atol=1e-15)
    np.testing.assert_allclose(last.acceleration, 0.0, atol=1e-15)
    for t in np.linspace(0.1, 6.9, 25):
        _, v, a = traj(t)
        np.testing.assert_allclose(v, (traj(t + H).position - traj(t - H).position) / (2 * H), atol=1e-8)
        np.testing.assert_allclose(a, (traj(t + H).velocity - traj(t - H).velocity) / (2 * H), atol=1e-7)
        assert np.linalg.norm(v) > 1e-4          # it moves everywhere on the path, also in space
    sense = -1.0 if params.clockwise else 1.0
    turns, rise = (params.turns, params.rise) if shape == 'helix' else (1.0, 0.0)
    def curve_of(s):
        return (lemniscate(s, params.width) if shape == 'lemniscate' else
                helix(s, params.diameter / 2, params.center_angle, sense, turns, rise))
    for s in np.linspace(0.05, 0.95, 10):
        np.testing.assert_allclose(curve_of(s).tangent, (curve_of(s + H).point - curve_of(s - H).point) / (2 * H),
                                   atol=1e-7)
        np.testing.assert_allclose(curve_of(s).curvature,
                                   (curve_of(s + H).tangent - curve_of(s - H).tangent) / (2 * H), atol=1e-6)


def test_horizontal_circle_and_helix_geometry():
    """The horizontal circle: radius D/2 about its centre at center_angle from +x toward +y, at the start's
    height, the far point at half time; the helix: the same circle in plan, z risen by rise * s(t), counter-
    clockwise seen from above unless clockwise, back over the start after whole turns."""
    times = np.linspace(0.0, 8.0, 81)
    circle = Trajectory(SPATIAL['horizontal_circle'], START, SPACE)
    centre = START_3D + 0.1 * np.array([math.cos(0.3), math.sin(0.3), 0.0])
    points = np.array([circle(t).position for t in times])
    np.testing.assert_allclose(np.linalg.norm(points - centre, axis=1), 0.1, atol=1e-15)
    np.testing.assert_array_equal(points[:, 2], START_3D[2])
    np.testing.assert_allclose(circle(3.5).position, START_3D + 0.2 * np.array([math.cos(0.3), math.sin(0.3), 0.0]),
                               atol=1e-15)
    np.testing.assert_allclose(circle(7.0).position, START_3D, atol=1e-15)
    assert np.cross(circle(0.5).position - centre, circle(0.6).position - centre)[2] > 0   # counter-clockwise

    params = SPATIAL['helix']
    spiral = Trajectory(params, START, SPACE)
    axis = START_3D + 0.1 * np.array([math.cos(-1.0), math.sin(-1.0), 0.0])
    abscissa = Abscissa(params.t_path, params.profile)
    for t in times:
        position = spiral(t).position
        assert math.isclose(math.hypot(*(position - axis)[:2]), 0.1, abs_tol=1e-15)
        assert math.isclose(position[2], START_3D[2] + 0.1 * abscissa(t)[0], abs_tol=1e-15)
    np.testing.assert_allclose(spiral(3.5).position, START_3D + [0.0, 0.0, 0.05], atol=1e-15)   # one of two turns
    np.testing.assert_allclose(spiral(7.5).position, START_3D + [0.0, 0.0, 0.1], atol=1e-15)
    assert np.cross(spiral(0.5).position - axis, spiral(0.6).position - axis)[2] < 0             # clockwise


def test_lemniscate_is_gerono_s():
    """Every point on x^4 = a^2 (x^2 - y^2) (a = width / 2, relative to the start), flat in z, through the
    +x lobe's tip at a quarter of the way, the double point at half way, the -x lobe's tip at three quarters."""
    params = SPATIAL['lemniscate']
    traj = Trajectory(params, START, SPACE)
    a = params.width / 2
    for t in np.linspace(0.0, 8.0, 81):
        x, y, z = traj(t).position - START_3D
        assert abs(x ** 4 - a ** 2 * (x ** 2 - y ** 2)) < 1e-17 and z == 0.0
    for s, point in ((0.25, (a, 0.0, 0.0)), (0.5, (0.0, 0.0, 0.0)), (0.75, (-a, 0.0, 0.0))):
        np.testing.assert_allclose(lemniscate(s, params.width).point, point, atol=1e-16)
    np.testing.assert_allclose(traj(3.5).position, START_3D, atol=1e-16)      # s = 1/2 at half time
    assert traj(1.0).position[1] > 0.0             # the +x lobe on the +y side first


@pytest.mark.parametrize('shape', sorted(SPATIAL))
def test_paths_in_space_are_refused_by_a_planar_model(shape):
    with pytest.raises(ParameterError, match=f"trajectory.shape: '{shape}' leaves the x-z plane and this model's "
                                             'world axes are x, z: choose a path of circle'):
        Trajectory(SPATIAL[shape], START, PLANE)


def test_paths_in_space_follow_the_model_axes():
    """A model whose world axes are another order gets the same path in that order."""
    params = SPATIAL['helix']
    ordered, shuffled = Trajectory(params, START, SPACE), Trajectory(params, START, ('z', 'x', 'y'))
    for part, other in zip(ordered(2.0), shuffled(2.0), strict=True):
        np.testing.assert_array_equal(other, part[[2, 0, 1]])


@pytest.mark.parametrize('key, value, message', [
    ('turns', 0.0, r'trajectory.turns: 0 is outside the allowed range \(0, 20\]'),
    ('rise', 11.0, r'trajectory.rise: 11 is outside the allowed range \[-10, 10\]'),
    ('width', -0.1, r'trajectory.width: -0.1 is outside the allowed range \(0, 10\]'),
])
def test_bad_parameters_of_paths_in_space(key, value, message):
    with pytest.raises(ParameterError, match=message):
        TrajectoryParams(shape='helix', **{key: value})
