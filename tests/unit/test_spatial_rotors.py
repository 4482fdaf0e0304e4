"""Rotors and allocation: wrench -> rotor thrusts -> wrench within the limits, the saturation report,
and a layout that cannot produce roll or yaw refused."""

from __future__ import annotations

import numpy as np
import pytest

from uam_sim.models.spatial.params import RotorParams, octocopter_rotors
from uam_sim.models.spatial.rotors import allocate, rotors
from uam_sim.params import ParameterError


def test_round_trip_within_the_limits():
    layout = rotors(octocopter_rotors())
    rng = np.random.default_rng(3)
    worst = 0.0
    for _ in range(500):
        wrench = np.array([rng.uniform(40.0, 70.0), *rng.uniform(-1.5, 1.5, 2), rng.uniform(-0.15, 0.15)])
        result = allocate(layout, wrench)
        assert not result.saturated.any()
        assert (result.thrusts >= 0.0).all() and (result.thrusts <= layout.f_max).all()
        worst = max(worst, float(np.abs(layout.controlled @ result.thrusts - wrench).max()))
    assert worst <= 1e-12, worst


def test_saturation_is_reported_and_bounded():
    layout = rotors(octocopter_rotors())
    over = allocate(layout, np.array([200.0, 0.0, 0.0, 0.0]))           # more than 8 x 15 N
    assert over.saturated.all() and np.allclose(over.thrusts, 15.0) and over.wrench[0] == pytest.approx(120.0)
    rolled = allocate(layout, np.array([40.0, 15.0, 0.0, 0.0]))         # more roll than 40 N can give
    assert rolled.saturated.any()
    assert (rolled.thrusts >= 0.0).all() and (rolled.thrusts <= layout.f_max).all()
    assert 0.0 < rolled.wrench[1] < 15.0


def test_degenerate_layouts_are_refused():
    same_spin = tuple(RotorParams(position=r.position, spin=1) for r in octocopter_rotors()[:4])
    with pytest.raises(ParameterError, match='cannot produce thrust and yaw torque independently'):
        rotors(same_spin)
    on_a_line = tuple(RotorParams(position=(x, 0.0, 0.0), spin=s) for x, s in ((0.3, 1), (-0.3, -1), (0.6, -1),
                                                                               (-0.6, 1)))
    with pytest.raises(ParameterError, match=r'cannot produce roll torque independently .* rank 3 < 4'):
        rotors(on_a_line)
