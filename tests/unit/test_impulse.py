"""End-effector impulses: profiles, timing, direction and total impulse."""

from __future__ import annotations

import math

import numpy as np
import pytest

from uam_sim.disturbances.impulse import Impulse, ee_force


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
