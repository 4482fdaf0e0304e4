"""Dryden gusts (Eqs 29-33) and the wind force (Eqs 34-36)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from uam_sim.disturbances import wind
from uam_sim.params import WindParams

PARAMS = WindParams()
PLANE, SPACE, DT = ('x', 'z'), ('x', 'y', 'z'), 1e-3


def test_turbulence_scales_from_eq33():
    # sigma_v = 0.1 w20 with w20 = 15 kt = 7.7167 m/s; L_v = z = 3 m (the paper's Sec 4.1).
    sigma_h, sigma_v = wind.intensities(PARAMS)
    lh, lv = wind.length_scales(PARAMS)
    assert math.isclose(sigma_v, 0.77167, rel_tol=1e-4)
    assert lv == 3.0
    base = 0.177 + 0.0027 * 3.0
    assert math.isclose(lh, 3.0 / base ** 1.2, rel_tol=1e-12)
    assert math.isclose(sigma_h, sigma_v / base ** 0.4, rel_tol=1e-12)


def test_amplitudes_follow_the_psd():
    # Eq 31 with Eq 32 written out independently here.
    gust = wind.SumOfSinesGust.realize(PARAMS, 1, PLANE, DT)
    omega = np.linspace(0.1, 1.5, 40)
    d_omega = 1.4 / 39
    lh, lv = wind.length_scales(PARAMS)
    sh, sv = wind.intensities(PARAMS)
    phi_h = sh ** 2 * 2 * lh / np.pi / (1 + (lh * omega) ** 2)
    phi_v = sv ** 2 * lv / np.pi * (1 + 3 * (lv * omega) ** 2) / (1 + (lv * omega) ** 2) ** 2
    np.testing.assert_allclose(gust.omega, omega, rtol=1e-15)
    np.testing.assert_allclose(gust.amplitudes[0], np.sqrt(d_omega * phi_h), rtol=1e-12)
    np.testing.assert_allclose(gust.amplitudes[1], np.sqrt(d_omega * phi_v), rtol=1e-12)


def test_long_record_variance_and_spectrum():
    # Time-averaged variance of a sum of sines with distinct frequencies is sum a_i^2 / 2;
    # cross terms average out as 1 / (T dOmega) ~ 3e-3 for T = 10^4 s, so 1 % is safe.
    gust = wind.SumOfSinesGust.realize(PARAMS, 3, PLANE, DT)
    t = np.arange(0.0, 10_000.0, 0.25)
    w = np.array([gust.velocity(tk) for tk in t[:8]])  # the public call, spot-checked
    phase = gust.omega[None, :, None] * t + gust.phases[:, :, None]
    record = np.sum(gust.amplitudes[:, :, None] * np.sin(phase), axis=1)
    np.testing.assert_allclose(record[:, :8].T, w, atol=1e-12)
    np.testing.assert_allclose(record.var(axis=1), np.sum(gust.amplitudes ** 2, axis=1) / 2, rtol=0.01)
    # Spectrum: projecting the record on sin/cos at Omega_i recovers a_i^2 = dOmega Phi(Omega_i).
    for i in (0, 10, 39):
        s = 2 * np.mean(record * np.sin(gust.omega[i] * t), axis=1)
        c = 2 * np.mean(record * np.cos(gust.omega[i] * t), axis=1)
        psd = (s ** 2 + c ** 2) / wind.frequency_step(PARAMS)
        expected = [wind.psd_horizontal(PARAMS, gust.omega[i]), wind.psd_vertical(PARAMS, gust.omega[i])]
        np.testing.assert_allclose(psd, expected, rtol=0.05)


def test_seeds():
    a = wind.SumOfSinesGust.realize(PARAMS, 11, PLANE, DT)
    b = wind.SumOfSinesGust.realize(PARAMS, 11, PLANE, DT)
    c = wind.SumOfSinesGust.realize(PARAMS, 12, PLANE, DT)
    t = 3.21
    np.testing.assert_array_equal(a.velocity(t), b.velocity(t))
    assert np.linalg.norm(a.velocity(t) - c.velocity(t)) > 1e-3
    assert not np.allclose(a.phases[0], a.phases[1]), 'horizontal and vertical phases are independent'


def test_static_wind_and_disabled():
    steady = dataclasses.replace(PARAMS, static_wind=(2.0, -0.5), n_sines=1, w20_knots=0.0)
    np.testing.assert_allclose(wind.SumOfSinesGust.realize(steady, 0, PLANE, DT).velocity(5.0), [2.0, -0.5], atol=1e-15)
    off = dataclasses.replace(PARAMS, enabled=False)
    np.testing.assert_array_equal(wind.SumOfSinesGust.realize(off, 0, PLANE, DT).velocity(1.0), [0.0, 0.0])


def test_force_model_eq35_as_printed():
    s_ex, s_ez = wind.effective_areas(PARAMS)
    lateral = 0.2736 * math.pi * 0.454 * 0.175     # alpha pi r h, theta = phi = 0
    assert math.isclose(s_ex, lateral) and math.isclose(s_ez, lateral)
    s_ex_pitched, _ = wind.effective_areas(PARAMS, theta=math.pi / 2)
    assert math.isclose(s_ex_pitched, 0.2768 * math.pi * 0.454 ** 2)   # beta pi r^2 as printed
    w = np.array([3.0, 4.0])
    f = wind.wind_force(PARAMS, w)
    np.testing.assert_allclose(f, [lateral * 0.61 * 25 * 0.6, lateral * 0.61 * 25 * 0.8], rtol=1e-12)
    np.testing.assert_allclose(wind.wind_force(PARAMS, -w), -f, rtol=1e-12)
    np.testing.assert_array_equal(wind.wind_force(PARAMS, np.zeros(2)), [0.0, 0.0])


@pytest.mark.parametrize('seed', [0, 1, 2])
def test_gust_force_is_of_the_papers_order(seed):
    # Fig 6 shows forces of a few tenths of a newton: check the order of magnitude only.
    gust = wind.SumOfSinesGust.realize(PARAMS, seed, PLANE, DT)
    forces = np.array([wind.wind_force(PARAMS, gust.velocity(t)) for t in np.arange(0, 8, 0.01)])
    assert 0.01 < np.abs(forces).max() < 5.0


def test_the_spatial_gust_holds_the_planar_one_in_its_x_z_plane():
    """In space x and z are the planar realization's, sample for sample; y is a horizontal gust of
    its own with the horizontal spectrum (the same amplitudes, other phases)."""
    planar, spatial = (wind.SumOfSinesGust.realize(PARAMS, 5, axes, DT) for axes in (PLANE, SPACE))
    for t in (0.0, 0.37, 4.2):
        np.testing.assert_array_equal(spatial.velocity(t)[[0, 2]], planar.velocity(t))
    np.testing.assert_array_equal(spatial.amplitudes[1], spatial.amplitudes[0])
    assert not np.allclose(spatial.phases[1], spatial.phases[0])
    times = np.arange(0.0, 400.0, 0.05)
    y = np.array([spatial.velocity(t)[1] for t in times])
    x = np.array([spatial.velocity(t)[0] for t in times])
    # the same spectrum, so the same variance sum a_i^2 / 2 over a long window, another realization
    expected = np.sqrt(np.sum(spatial.amplitudes[1] ** 2) / 2)
    assert abs(np.std(y) / expected - 1.0) < 0.1 and abs(np.std(x) / expected - 1.0) < 0.1
    assert np.max(np.abs(x - y)) > 0.1 * expected


def test_the_spatial_force_is_eq_35_in_the_plane_and_symmetric_about_z():
    s_ex, s_ez = wind.effective_areas(PARAMS)
    w = np.array([1.3, 0.0, -0.4])
    np.testing.assert_allclose(wind.wind_force(PARAMS, w)[[0, 2]], wind.wind_force(PARAMS, w[[0, 2]]), rtol=1e-14)
    assert wind.wind_force(PARAMS, w)[1] == 0.0
    turned = np.array([0.0, 1.3, -0.4])                 # the same wind from 90 degrees about z
    np.testing.assert_allclose(wind.wind_force(PARAMS, turned)[[1, 0, 2]], wind.wind_force(PARAMS, w), atol=1e-15)
    speed = np.linalg.norm(w)
    np.testing.assert_allclose(wind.wind_force(PARAMS, w), PARAMS.air_factor * speed * np.array([s_ex, s_ex, s_ez]) * w)
    np.testing.assert_array_equal(wind.wind_force(PARAMS, np.zeros(3)), np.zeros(3))
