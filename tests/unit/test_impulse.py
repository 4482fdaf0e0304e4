"""End-effector impulses: profiles, timing, direction and total impulse."""

from __future__ import annotations

import math

import numpy as np
import pytest

from uam_sim.disturbances.base import world_indices
from uam_sim.disturbances.impulse import Impulse, ee_force, in_world
from uam_sim.params import ParameterError


def test_papers_impulse():
    # Sec 5.1.2: triangular, 0.2 s, 12 N peak, toward -x.
    imp = Impulse(start=7.0)
    assert imp.magnitude(6.999) == 0.0 and imp.magnitude(7.2) == 0.0
    assert math.isclose(imp.magnitude(7.1), 12.0)
    assert math.isclose(imp.magnitude(7.05), 6.0)
    np.testing.assert_allclose(imp.force(7.1), [-12.0, 0.0], atol=1e-12)


@pytest.mark.parametrize('profile', ['triangular', 'rectangular', 'half_sine'])
def test_integral_matches_profile(profile):
    imp = Impulse(start=1.0, duration=0.2, peak=12.0, profile=profile)
    t = np.linspace(0.9, 1.3, 400_001)
    numeric = np.trapezoid([imp.magnitude(tk) for tk in t], t)
    assert math.isclose(numeric, imp.integral, rel_tol=1e-4)


def test_several_impulses_add():
    a = Impulse(start=1.0, duration=0.5, peak=2.0, direction=0.0, profile='rectangular')
    b = Impulse(start=1.2, duration=0.5, peak=1.0, direction=math.pi / 2, profile='rectangular')
    np.testing.assert_allclose(ee_force([a, b], 1.3), [2.0, 1.0], atol=1e-12)
    np.testing.assert_allclose(ee_force([a, b], 1.6), [0.0, 1.0], atol=1e-12)
    np.testing.assert_array_equal(ee_force([], 1.0), [0.0, 0.0])


def test_an_impulse_in_space_points_along_its_heading_and_the_plane_refuses_one_off_it():
    """d = (cos(direction) cos(heading), cos(direction) sin(heading), sin(direction)); at heading 0 the
    x-z components are the planar force's, bit for bit."""
    space, plane = world_indices(('x', 'y', 'z')), world_indices(('x', 'z'))
    flat = Impulse(start=0.0, duration=1.0, peak=2.0, direction=2.5, profile='rectangular')
    np.testing.assert_array_equal(flat.force(0.5, space)[[0, 2]], flat.force(0.5, plane))
    assert flat.force(0.5, space)[1] == 0.0
    turned = Impulse(start=0.0, duration=1.0, peak=2.0, direction=0.3, profile='rectangular', heading=math.pi / 2)
    np.testing.assert_allclose(turned.force(0.5, space), 2.0 * np.array([0.0, math.cos(0.3), math.sin(0.3)]),
                               atol=1e-15)
    np.testing.assert_allclose(np.linalg.norm(turned.force(0.5, space)), 2.0, rtol=1e-15)
    np.testing.assert_allclose(ee_force([flat, turned], 0.5, space), flat.force(0.5, space) + turned.force(0.5, space))
    assert in_world('impulses[0]', turned, space) is turned
    with pytest.raises(ParameterError, match=r"impulses\[1\].heading: 1.5708 rad leaves the model's x-z plane"):
        in_world('impulses[1]', turned, plane)
