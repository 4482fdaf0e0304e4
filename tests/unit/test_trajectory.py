"""Trajectories: rest-to-rest abscissa profiles and analytic derivatives of the paths."""

from __future__ import annotations

import math

import numpy as np
import pytest

from uam_clik.trajectory import Abscissa, Trajectory, TrajectoryParams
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
