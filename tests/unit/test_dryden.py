"""MIL-F-8785C Dryden turbulence from exactly discretized shaping filters (wind.model: mil_f_8785c,
uam_sim/disturbances/dryden.py, docs/wind.md). Statistics from vectorized ensembles: many
independent paths at once, since one path would need tens of correlation times of L_u / V."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import scipy.integrate
import scipy.signal

from uam_sim.disturbances import dryden, wind
from uam_sim.disturbances.dryden import PLANAR, SPATIAL, DrydenGust
from uam_sim.params import KNOTS_TO_MPS, ParameterError, WindParams

PARAMS = WindParams(model='mil_f_8785c')
STEPS = (1e-4, 1e-3, 2e-2)


def test_scales_from_the_specification():
    # Written out here in ft from MIL-F-8785C's low-altitude formulas: h = 3 m = 9.8425 ft; 15 kt.
    h = 3.0 / 0.3048
    base = 0.177 + 0.000823 * h
    sigma_w = 0.1 * 15.0 * KNOTS_TO_MPS
    lu, lv, lw = dryden.length_scales(PARAMS)
    su, sv, sw = dryden.intensities(PARAMS)
    assert math.isclose(lw, 3.0, rel_tol=1e-12)
    assert math.isclose(lu, h / base ** 1.2 * 0.3048, rel_tol=1e-12) and lv == lu
    assert math.isclose(sw, sigma_w, rel_tol=1e-12)
    assert math.isclose(su, sigma_w / base ** 0.4, rel_tol=1e-12) and sv == su
    assert round(su, 2) == 1.52 and round(sw, 2) == 0.77        # the specification's values at 3 m, 15 kt
    # The paper's Eq 33 is the same formula with z in m (0.0027 = 0.000823 / 0.3048, rounded).
    assert math.isclose(lu, wind.length_scales(PARAMS)[0], rel_tol=1e-3)


@pytest.mark.parametrize('component', ['u', 'v', 'w'])
def test_psd_integrates_to_sigma_squared_and_is_the_filters(component):
    params = dataclasses.replace(PARAMS, airspeed_min=7.0)
    sigma = dryden.intensities(params)[dryden.COMPONENTS.index(component)]
    total, _ = scipy.integrate.quad(lambda w: float(dryden.psd(params, component, w)), 0.0, np.inf, limit=200)
    assert math.isclose(total, sigma ** 2, rel_tol=1e-8)
    # |H(i omega)|^2 / pi of the shaping filter is the one-sided PSD; R(0) = C P C^T = sigma^2.
    f = dryden.shaping_filters(params, SPATIAL)[component]
    omega = np.logspace(-3, 3, 13)
    h = np.array([(f.c @ np.linalg.solve(1j * w * np.eye(len(f.a)) - f.a, f.b))[0, 0] for w in omega])
    np.testing.assert_allclose(np.abs(h) ** 2 / np.pi, dryden.psd(params, component, omega), rtol=1e-12)
    assert math.isclose((f.c @ f.stationary_covariance() @ f.c.T)[0, 0], sigma ** 2, rel_tol=1e-12)
    # Frozen turbulence: Phi(omega) = Phi(Omega = omega / V) / V.
    assert math.isclose(float(dryden.psd(params, component, 0.0)) * 7.0,
                        sigma ** 2 * (2.0 if component == 'u' else 1.0) * dryden.length_scales(params)[0 if
                        component != 'w' else 2] / np.pi, rel_tol=1e-12)


@pytest.mark.parametrize('dt', STEPS)
@pytest.mark.parametrize('speed', [1.0, 25.0])
def test_discretization_is_exact(dt, speed):
    params = dataclasses.replace(PARAMS, airspeed_min=speed)
    gust = DrydenGust.realize(params, 0, SPATIAL, dt)
    p = gust.p
    # The stationary covariance of the continuous filter is the discrete one's: P = Phi P Phi^T + Q_d.
    np.testing.assert_allclose(gust.phi @ p @ gust.phi.T + gust.q, p, rtol=0, atol=1e-13 * np.abs(p).max())
    np.testing.assert_allclose(gust.q_factor @ gust.q_factor.T, gust.q, rtol=0, atol=1e-15 * np.abs(p).max())
    np.testing.assert_allclose(gust.p_factor @ gust.p_factor.T, p, rtol=0, atol=1e-15 * np.abs(p).max())
    # Phi = expm(A dt) blockwise, against the closed forms.
    a_u = speed / dryden.length_scales(params)[0]
    assert math.isclose(gust.phi[0, 0], math.exp(-a_u * dt), rel_tol=1e-13)
    # Autocovariance at lag k: C Phi^k P C^T = R(k dt), out to several correlation times of each.
    for row, component in enumerate(dryden.COMPONENTS):
        c = gust.components[row]
        rate = speed / dryden.length_scales(params)[row]
        lags = np.unique(np.round(np.array([0, 1, 2, 7, 0.3, 1.0, 3.0, 6.0]) * np.r_[np.ones(4), np.full(4, 1 /
                                  (rate * dt))]).astype(int))
        got = [c @ np.linalg.matrix_power(gust.phi, int(k)) @ p @ c for k in lags]
        expected = dryden.autocovariance(params, component, lags * dt, SPATIAL)
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-9 * expected[0])


@pytest.mark.parametrize('speed', [1e3, 1e6])
def test_discretization_decorrelated_within_a_step(speed):
    # a_w dt = 6.7 (Van Loan) and 6.7e3 (where its expm(-A dt) would overflow: Q_d = P - Phi P Phi^T).
    params = dataclasses.replace(PARAMS, airspeed_min=speed)
    gust = DrydenGust.realize(params, 0, SPATIAL, 2e-2)
    p = gust.p
    assert np.isfinite(gust.q).all()
    np.testing.assert_allclose(gust.phi @ p @ gust.phi.T + gust.q, p, rtol=0, atol=1e-12 * np.abs(p).max())
    for row, component in enumerate(dryden.COMPONENTS):
        c = gust.components[row]
        np.testing.assert_allclose(c @ gust.phi @ p @ c, dryden.autocovariance(params, component, 2e-2, SPATIAL),
                                   rtol=0, atol=1e-12 * c @ p @ c)


def euler_transition(gust: DrydenGust) -> tuple[np.ndarray, np.ndarray]:
    """Euler's Phi = I + A dt, Q = B B^T dt: what the exactness test must tell apart."""
    filters = dryden.shaping_filters(gust.params, gust.axes).values()
    a = np.zeros_like(gust.phi)
    bb = np.zeros_like(gust.phi)
    i = 0
    for f in filters:
        n = len(f.a)
        a[i:i + n, i:i + n], bb[i:i + n, i:i + n] = f.a, f.b @ f.b.T
        i += n
    return np.eye(len(a)) + a * gust.dt, bb * gust.dt


def test_euler_would_fail_the_exactness_check():
    gust = DrydenGust.realize(PARAMS, 0, SPATIAL, 1e-4)
    phi, q = euler_transition(gust)
    residual = np.abs(phi @ gust.p @ phi.T + q - gust.p).max()
    assert residual > 1e3 * 1e-13 * np.abs(gust.p).max()   # 1000 times the tolerance above (3700 seen)


def scaled(dt: float) -> WindParams:
    """The defaults with the airspeed making a_u dt = 0.025 (a_w dt = 0.19 at 3 m): the corners a
    decade of Welch bins up from the lowest and a decade below the Nyquist frequency, at any dt."""
    return dataclasses.replace(PARAMS, airspeed_min=0.025 * dryden.length_scales(PARAMS)[0] / dt)


@pytest.mark.parametrize('dt', STEPS)
def test_realized_sigma_and_psd(dt):
    params = scaled(dt)
    # The same a dt at every dt: with one seed the three would draw the same discrete sequence.
    gust = DrydenGust.realize(params, 11 + STEPS.index(dt), SPATIAL, dt)
    record = gust.ensemble(n_steps=16384, n_paths=112)         # (k, axis, path); u, v, w = x, y, z
    # 112 paths: the worst bin within 0.5 dB, sigma within 0.2 % (64 paths: 0.7 dB).
    sigmas = dryden.intensities(params)
    for axis, component in enumerate(dryden.COMPONENTS):
        series = record[:, axis, :]
        assert abs(series.std() / sigmas[axis] - 1.0) < 0.03, component
        f, s = scipy.signal.welch(series, fs=1.0 / dt, nperseg=4096, axis=0)
        omega, estimate = 2 * np.pi * f, s.mean(axis=1) / (2 * np.pi)      # per Hz -> per rad/s
        corner = gust.params.airspeed_min / dryden.length_scales(params)[axis]
        band = (omega >= 0.3 * corner) & (omega <= 3.0 * corner)          # a decade around the corner
        assert band.sum() > 20
        error_db = 10 * np.log10(estimate[band] / dryden.psd(params, component, omega[band], SPATIAL))
        assert np.abs(error_db).max() < 1.0, (component, error_db)


@pytest.mark.parametrize('dt', STEPS)
def test_stationary_from_the_first_sample(dt):
    # At the defaults (V = 1 m/s, L_u / V = 23 s): sigma at k = 0 and k = 3 over 20000 paths.
    gust = DrydenGust.realize(PARAMS, 5, PLANAR, dt)
    record = gust.ensemble(n_steps=4, n_paths=20000)
    su, _, sw = dryden.intensities(PARAMS)
    for k in (0, 3):
        np.testing.assert_allclose(record[k].std(axis=1), [su, sw], rtol=0.03)


def test_velocity_is_a_pure_function_of_t():
    dt = 1e-3
    gust = DrydenGust.realize(PARAMS, 7, SPATIAL, dt)
    reference = gust.ensemble(n_steps=600, n_paths=1)[:, :, 0]        # the same stream, in order
    in_order = np.array([gust.velocity(k * dt) for k in range(600)])
    np.testing.assert_array_equal(in_order, reference)
    np.testing.assert_array_equal(gust.velocity(599 * dt), reference[599])        # repeated
    np.testing.assert_array_equal(gust.velocity(20 * dt), reference[20])          # back: restarts
    np.testing.assert_array_equal(gust.velocity(500 * dt), reference[500])        # jump ahead
    fresh = DrydenGust.realize(PARAMS, 7, SPATIAL, dt)
    np.testing.assert_array_equal(fresh.velocity(300 * dt), reference[300])
    other = DrydenGust.realize(PARAMS, 8, SPATIAL, dt)
    assert not np.array_equal(other.velocity(300 * dt), reference[300])
    # t accumulated by addition (rounding of order 1e-13 s) is still step k.
    t = 0.0
    for _ in range(400):
        t += dt
    np.testing.assert_array_equal(gust.velocity(t), reference[400])
    for bad in (0.5 * dt, 100.3 * dt, -dt, math.nan, math.inf):
        with pytest.raises(ValueError):
            gust.velocity(bad)


def test_disabled_gives_zeros_and_mean_wind_and_axes():
    off = dataclasses.replace(PARAMS, enabled=False, static_wind=(3.0, 1.0))
    for axes in (PLANAR, SPATIAL):
        np.testing.assert_array_equal(DrydenGust.realize(off, 1, axes, 1e-3).velocity(0.2), np.zeros(len(axes)))
    calm = dataclasses.replace(PARAMS, w20_knots=0.0, static_wind=(-3.0, 1.0))
    np.testing.assert_allclose(DrydenGust.realize(calm, 1, PLANAR, 1e-3).velocity(0.2), [-3.0, 1.0])
    spatial = DrydenGust.realize(calm, 1, SPATIAL, 1e-3)
    np.testing.assert_allclose(spatial.velocity(0.2), [-3.0, 0.0, 1.0])
    # u along the mean wind's horizontal direction (-x here), v to its left (-y), w up.
    np.testing.assert_array_equal(spatial.rotation, [[-1, 0, 0], [0, -1, 0], [0, 0, 1]])
    np.testing.assert_array_equal(DrydenGust.realize(PARAMS, 1, SPATIAL, 1e-3).rotation, np.eye(3))
    # V = max(|w_0|, V_min): the mean wind's full speed.
    assert math.isclose(dryden.airspeed(calm), math.hypot(3.0, 1.0))
    assert dryden.airspeed(PARAMS) == PARAMS.airspeed_min == 1.0


def test_planar_components_and_force():
    gust = DrydenGust.realize(PARAMS, 2, PLANAR, 2e-2)
    assert gust.components.shape == (2, 3)                      # u (1 state), w (2 states)
    v = gust.velocity(0.4)
    assert v.shape == (2,)
    np.testing.assert_array_equal(gust.force(v), wind.wind_force(PARAMS, v))


@pytest.mark.parametrize('value', [0.0, -1.0, math.nan, 'fast'])
def test_airspeed_min_checked(value):
    with pytest.raises(ParameterError, match=r'wind\.airspeed_min'):
        WindParams(airspeed_min=value)


def test_bad_parameters_refused():
    with pytest.raises(ParameterError, match=r'wind\.airspeed_min: 0 is outside the allowed range \(0, inf\]'):
        WindParams(airspeed_min=0.0)
    with pytest.raises(ParameterError, match=r'wind\.altitude: 400 .*\(0, 304\.8\)'):
        DrydenGust.realize(dataclasses.replace(PARAMS, altitude=400.0), 1, PLANAR, 1e-3)
    with pytest.raises(ParameterError, match=r'^dt: '):
        DrydenGust.realize(PARAMS, 1, PLANAR, 0.0)
    with pytest.raises(ValueError, match='axes'):
        DrydenGust.realize(PARAMS, 1, ('x', 'y'), 1e-3)
