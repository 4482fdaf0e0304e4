"""Sensor noise (Table 4) and the controller's perturbed model (Table 5)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from uam_sim.model_error import inertial_factors
from uam_sim.models.planar.model import PlanarModel
from uam_sim.models.registry import believed_model
from uam_sim.models.spatial.model import SpatialModel
from uam_sim.params import ArmParams, ModelErrorParams, NoiseParams, ParameterError, UamParams
from uam_sim.sensors.noise import BLOCK, BaseSensor

N = 100_000
PLANAR = PlanarModel(UamParams())   # x, z, pitch; vx, vz, pitch_rate


def _record(sensor, n=N):
    truth_pose, truth_twist = np.array([1.0, 2.0, 0.1]), np.array([0.3, -0.2, 0.05])
    out = np.array([np.concatenate(sensor.measure(truth_pose, truth_twist)) for _ in range(n)])
    return out - np.concatenate([truth_pose, truth_twist])


def test_noise_matches_table4():
    # The sample std of N Gaussian draws has a relative standard error 1/sqrt(2N) = 0.22 %:
    # 1.5 % is ~7 standard errors; a wrong sigma (e.g. position for angle) is off by 400 %.
    errors = _record(BaseSensor(NoiseParams(), seed=5, model=PLANAR, dt=1e-3))
    np.testing.assert_allclose(errors.std(axis=0), [0.005, 0.005, 0.001, 0.005, 0.005, 0.005], rtol=0.015)
    np.testing.assert_allclose(errors.mean(axis=0), 0.0, atol=5 * 0.005 / np.sqrt(N))
    # Independent streams: correlations ~ 1/sqrt(N) = 0.003.
    corr = np.corrcoef(errors.T)
    assert np.max(np.abs(corr - np.eye(6))) < 0.02


def test_noise_seeded_and_disabled():
    a, b, c = (_record(BaseSensor(NoiseParams(), s, model=PLANAR, dt=1e-3), 10) for s in (1, 1, 2))
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, c)
    np.testing.assert_array_equal(_record(BaseSensor(NoiseParams(enabled=False), 1, model=PLANAR, dt=1e-3), 10), 0.0)


def test_streams_do_not_shift_when_one_sigma_changes():
    base = _record(BaseSensor(NoiseParams(), 3, model=PLANAR, dt=1e-3), 50)
    other = _record(BaseSensor(dataclasses.replace(NoiseParams(), angle=0.01), 3, model=PLANAR, dt=1e-3), 50)
    np.testing.assert_allclose(other[:, 2], 10 * base[:, 2], rtol=1e-12)
    np.testing.assert_array_equal(other[:, [0, 1, 3, 4, 5]], base[:, [0, 1, 3, 4, 5]])


def controller_model(true, error, seed=None):
    """The believed plant parameters (PlanarModel.params) of model_error."""
    return believed_model(true, error, seed).params


def test_maximum_positive_variation():
    true = UamParams(arm=ArmParams.uniform(3))
    model = controller_model(true, ModelErrorParams())
    assert np.isclose(model.uav.mass, 4.2 * 1.15) and np.isclose(model.uav.inertia, 0.4097 * 1.15)
    np.testing.assert_allclose(model.arm.masses, [0.3 * 1.02] * 3)
    np.testing.assert_allclose(model.arm.inertias, [0.0016 * 1.05] * 3)
    assert model.arm.lengths == true.arm.lengths and model.uav.joint_offset == true.uav.joint_offset
    assert controller_model(true, ModelErrorParams(mode='none')) == true


def test_sampled_variation_is_seeded_and_bounded():
    true = UamParams()
    error = ModelErrorParams(mode='sampled')
    draws = [controller_model(true, error, seed) for seed in range(200)]
    ratios = np.array([d.uav.mass / true.uav.mass - 1 for d in draws])
    assert ratios.min() >= -0.15 and ratios.max() <= 0.15 and ratios.std() > 0.05
    assert controller_model(true, error, 7) == controller_model(true, error, 7)
    with pytest.raises(ValueError, match='needs a seed'):
        controller_model(true, error)


def test_the_spatial_model_believes_in_the_same_factors_on_its_tensors():
    # The same draw as the planar model's, applied to the base's mass and inertia tensor and to each link's.
    true = UamParams(model='spatial', arm=ArmParams.uniform(3))
    error = ModelErrorParams(mode='sampled')
    planar = controller_model(dataclasses.replace(true, model='planar'), error, 5)
    spatial = believed_model(true, error, 5)
    exact = SpatialModel(true).vehicle
    assert isinstance(spatial, SpatialModel)
    assert spatial.vehicle.mass == pytest.approx(planar.uav.mass, rel=1e-15)
    np.testing.assert_allclose(spatial.vehicle.inertia, np.array(exact.inertia) * planar.uav.inertia / true.uav.inertia,
                               rtol=1e-14)
    for joint, believed, mass, inertia, link in zip(exact.arm.joints, spatial.vehicle.arm.joints, planar.arm.masses,
                                                    planar.arm.inertias, range(3), strict=True):
        assert believed.mass == pytest.approx(mass, rel=1e-15)
        np.testing.assert_allclose(believed.inertia, np.array(joint.inertia) * inertia / true.arm.inertias[link],
                                   rtol=1e-14)
        assert (believed.xyz, believed.axis, believed.cog) == (joint.xyz, joint.axis, joint.cog)
    assert spatial.vehicle.rotors == exact.rotors and spatial.reach == SpatialModel(true).reach


def test_a_turned_base_inertia_is_a_full_3x3_error_and_leaves_the_paper_draws_alone():
    true = UamParams(model='spatial', arm=ArmParams.uniform(3))
    plain, turned = ModelErrorParams(mode='sampled'), ModelErrorParams(mode='sampled', inertia_axes=0.3)
    without, with_axes = inertial_factors(plain, 3, 11), inertial_factors(turned, 3, 11)
    assert not without.uav_axes.any() and 0.0 < np.linalg.norm(with_axes.uav_axes) <= 0.3
    for name in ('uav_mass', 'uav_inertia', 'link_mass', 'link_inertia'):   # the same draws, the turn drawn last
        np.testing.assert_array_equal(getattr(with_axes, name), getattr(without, name))
    exact = np.array(SpatialModel(true).vehicle.inertia) * (1 + with_axes.uav_inertia)
    believed = np.array(believed_model(true, turned, 11).vehicle.inertia)
    rotation = Rotation.from_rotvec(with_axes.uav_axes).as_matrix()
    np.testing.assert_allclose(believed, rotation @ exact @ rotation.T, atol=1e-15)
    np.testing.assert_allclose(np.linalg.eigvalsh(believed), np.linalg.eigvalsh(exact), rtol=1e-13)
    assert np.abs(believed - np.diag(np.diag(believed))).max() > 1e-3 * np.abs(exact).max()   # off-diagonal terms
    # 'max': the whole angle about (1, 1, 1)/sqrt(3); the planar model has no axes to turn.
    np.testing.assert_allclose(inertial_factors(ModelErrorParams(inertia_axes=0.3), 3).uav_axes,
                               np.full(3, 0.3 / np.sqrt(3.0)), rtol=1e-15)
    with pytest.raises(ParameterError, match='model_error.inertia_axes: the planar base inertia is one moment'):
        believed_model(UamParams(), ModelErrorParams(inertia_axes=0.3))
    with pytest.raises(ParameterError, match=r'model_error.inertia_axes: 2 is outside the allowed range'):
        ModelErrorParams(inertia_axes=2.0)


def test_noise_drawn_in_blocks_is_one_draw_per_stream_and_step():
    # The sensor draws BLOCK values per stream at once; the sequence must be the one a draw
    # per step gives, across block boundaries, so no seed's numbers depend on the block size.
    seed, steps = 11, 2 * BLOCK + 17
    streams = [np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(6)]
    expected = np.array([[stream.standard_normal() for stream in streams] for _ in range(steps)])
    params = NoiseParams()
    sigma = np.array([params.position, params.position, params.angle, params.velocity, params.velocity,
                      params.angular_rate])
    pose, twist = np.array([1.0, 2.0, 0.1]), np.array([0.3, -0.2, 0.05])
    sensor = BaseSensor(params, seed, model=PLANAR, dt=1e-3)
    measured = np.array([np.concatenate(sensor.measure(pose, twist)) for _ in range(steps)])
    noise = expected * sigma
    np.testing.assert_array_equal(measured, np.column_stack([pose + noise[:, :3], twist + noise[:, 3:]]))


def test_the_bias_walks_grow_as_their_random_walks_and_leave_the_white_noise_alone():
    """A gyro bias random walk sigma_g: the angular rate's error less its white noise has variance
    sigma_g^2 t at t; the velocity integrates an acceleration bias, variance sigma_a^2 t^3 / 3. The
    white noise's own streams are those without biases, sample for sample."""
    dt, steps, runs = 1e-2, 400, 300
    walks = NoiseParams(gyro_bias_walk=0.02, accel_bias_walk=0.05)
    biased = np.array([_record(BaseSensor(walks, seed, model=PLANAR, dt=dt), steps) for seed in range(runs)])
    white = np.array([_record(BaseSensor(NoiseParams(), seed, model=PLANAR, dt=dt), steps) for seed in range(runs)])
    np.testing.assert_array_equal(biased[:, :, :3], white[:, :, :3])   # x, z, pitch: no bias on the pose
    drift = biased - white                                            # (runs, steps, 6)
    t = np.arange(steps) * dt
    gyro = drift[:, :, 5]                                             # pitch_rate
    np.testing.assert_allclose(np.var(gyro[:, -1]), 0.02 ** 2 * t[-1], rtol=0.2)
    velocity = drift[:, :, 4]                                         # vz (vx likewise)
    np.testing.assert_allclose(np.var(velocity[:, -1]), 0.05 ** 2 * t[-1] ** 3 / 3, rtol=0.25)
    assert np.all(drift[:, 0] == 0.0)                                 # no bias at the start
