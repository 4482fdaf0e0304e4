"""The scores a run in space adds: the base's peak tilt and the time the rotor allocation saturated."""

from __future__ import annotations

import math

import numpy as np
import pytest

from uam_bringup.analysis.metrics import peak_tilt
from uam_bringup.analysis.score import rotor_counts
from uam_sim.models.planar.model import PlanarModel
from uam_sim.models.spatial.model import SpatialModel
from uam_sim.models.spatial.rotations import rpy_matrix
from uam_sim.params import UamParams


def test_peak_tilt_is_the_angle_between_the_base_z_axis_and_the_world_s():
    """Against the rotation matrix's own z column for random Z-Y-X angles (the yaw among them, which does
    not tilt), and exact for a roll or a pitch alone, also for a tilt of 1e-9 rad."""
    rng = np.random.default_rng(7)
    for roll, pitch, yaw in rng.uniform(-1.2, 1.2, (50, 3)):
        z_axis = rpy_matrix((roll, pitch, yaw))[:, 2]
        expected = math.atan2(math.hypot(z_axis[0], z_axis[1]), z_axis[2])
        assert math.isclose(peak_tilt(np.array([roll]), np.array([pitch])), expected, rel_tol=1e-12, abs_tol=1e-15)
    assert peak_tilt(np.array([0.0, -0.3, 0.1]), np.zeros(3)) == pytest.approx(0.3, rel=1e-15)
    assert peak_tilt(np.zeros(2), np.array([1e-9, 2e-9])) == pytest.approx(2e-9, rel=1e-12)


def test_rotor_saturation_is_counted_where_the_allocation_clips_a_rotor():
    """The octocopter's hover wrench leaves every rotor inside [0, 15 N]; 130 N of thrust (8 x 15 N is
    120 N) or a yaw torque beyond what the drag moments give clips some: the steps, their time and the
    first are those of the clipped commands. A planar model has no rotors: nothing is counted."""
    model = SpatialModel(UamParams())
    weight = model.vehicle.total_mass * model.vehicle.gravity
    commands = np.array([[weight, 0.0, 0.0, 0.0], [130.0, 0.0, 0.0, 0.0], [weight, 0.0, 0.0, 0.0],
                         [weight, 0.0, 0.0, 5.0], [weight, 0.0, 0.0, 5.0]])
    t = 0.001 * np.arange(len(commands))
    assert rotor_counts(t, commands, model, 0.001) == {'saturation': {'steps': 3, 'time': 0.003, 'first': 0.001}}
    assert rotor_counts(t[:1], commands[:1], model, 0.001) == {'saturation': {'steps': 0, 'time': 0.0, 'first': None}}
    assert rotor_counts(t, commands[:, :2], PlanarModel(UamParams()), 0.001) == {}
