"""Issue 25's scenarios in space, judged by their claims where a run is cheap: the horizontal circle
(its claim fails as predicted before it was run, and for the predicted reason: the planar arm tracks x
and z, never y) and the x-z circle in light MIL-F-8785C turbulence (its claim holds)."""

from __future__ import annotations

import numpy as np

from uam_bringup.analysis.judgement import judge
from uam_bringup.analysis.metrics import ee_error_components
from uam_bringup.analysis.score import score_recording
from uam_bringup.configuration.paths import scenario_dir
from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.running.runner import run_scenario


def test_the_planar_arm_cannot_follow_a_horizontal_circle_across_its_plane():
    """The claim (Fig 12's 4 mm) fails by the circle's y extent: the y error peaks within 2 % of D
    = 0.15 m (the far side of the circle, where the base, held at y = 0, is D away), while x and z stay
    under 1 mm, as on the paper's circle; the reference is the horizontal circle's, flat in z."""
    scenario = load_scenario(scenario_dir() / 'spatial_horizontal_circle_acc.yaml')
    record = run_scenario(scenario)
    verdict, evidence = judge(scenario.claim, score_recording(record.recording()))
    assert verdict == 'not reproduced', evidence
    _, error = ee_error_components(record.topics)
    x, y, z = np.abs(error).max(axis=0)
    assert abs(y - scenario.trajectory.diameter) < 0.02 * scenario.trajectory.diameter
    assert x < 1e-3 and z < 1e-3
    reference = record.topics['uam/ee_reference']['position']
    assert np.ptp(reference[:, 2]) == 0.0 and np.ptp(reference[:, 1]) > 0.99 * scenario.trajectory.diameter


def test_the_x_z_circle_in_light_turbulence_meets_its_claim():
    scenario = load_scenario(scenario_dir() / 'spatial_wind_light_acc.yaml')
    verdict, evidence = judge(scenario.claim, score_recording(run_scenario(scenario).recording()))
    assert verdict == 'reproduced', evidence
