"""MIL-F-8785C Dryden turbulence from exactly discretized shaping filters (wind.model: mil_f_8785c;
docs/wind.md).

Spectra (MIL-F-8785C, 3.7.3; spatial frequency Omega [rad/m], one-sided: each integrates to
sigma^2 over Omega in [0, inf)):
    Phi_u(Omega)   = sigma_u^2 (2 L_u / pi) / (1 + (L_u Omega)^2)
    Phi_v,w(Omega) = sigma^2 (L / pi) (1 + 3 (L Omega)^2) / (1 + (L Omega)^2)^2
Low altitude (h in ft, h < 1000 ft; the specification's formulas, applied to h = altitude / 0.3048):
    L_w = h,  L_u = L_v = h / (0.177 + 0.000823 h)^1.2,
    sigma_w = 0.1 W20,  sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4
(W20 the wind speed at 20 ft, `wind.w20_knots`; lengths converted to m, speeds to m/s).

Frozen turbulence (Taylor): the field is carried past the vehicle at the airspeed V, temporal
frequency omega = Omega V and Phi(omega) = Phi(Omega = omega / V) / V. The vehicle hovers, so V is
the mean wind's speed V = max(|w_0|, V_min) with w_0 = `wind.static_wind` and V_min =
`wind.airspeed_min`; V, like w_0, is constant over a run. With a = V / L the autocovariances are
    R_u(tau) = sigma_u^2 exp(-a_u |tau|),  R_v,w(tau) = sigma^2 exp(-a |tau|) (1 - a |tau| / 2).

Shaping filters (x' = A x + B eta, y = C x, eta unit white noise: E eta(t) eta(s) = delta(t - s)):
    u: A = -a, B = 1, C = sigma sqrt(2 a), i.e. H(s) = sigma sqrt(2 a) / (s + a);
    v, w: A = a [[0, 1], [-1, -2]], B = [0, 1]^T, C = sigma sqrt(a) [1, sqrt 3],
          i.e. H(s) = sigma sqrt(a) (a + sqrt(3) s) / (s + a)^2,
so |H(i omega)|^2 / pi is the one-sided Phi(omega) above; the stationary state covariances are
1 / (2 a) and I / (4 a) (the second-order states are scaled by a to keep them well conditioned).

Exact discretization (Van Loan, "Computing integrals involving the matrix exponential", IEEE TAC
23(3), 1978): expm([[-A, B B^T], [0, A^T]] dt) = [[., Phi^-1 Q_d], [0, Phi^T]], so Phi = expm(A dt)
and Q_d = int_0^dt expm(A s) B B^T expm(A^T s) ds. x_{k+1} = Phi x_k + chol(Q_d) e_k with e_k
standard normal is then the continuous process sampled at t = k dt exactly: its autocovariance at
lag k is the continuous one at k dt, for any dt (no Euler or Tustin error; past a dt = 20, where
Van Loan's expm(-A dt) would grow as exp(a dt), Q_d = P - Phi P Phi^T: ShapingFilter.discretize).
The state starts from the stationary distribution, x_0 = chol(P) e_init with
A P + P A^T + B B^T = 0, so sigma holds from t = 0 on.

Axes: u along the mean wind's horizontal direction (+x when it has none), v horizontal to its left,
w vertical up, so (u, v, w) is right-handed. MIL-F-8785C's w is positive down (body z down) and its
v positive to the right; the spectra are even and the processes zero-mean and Gaussian, so taking
w up and v left changes no statistic and spares a sign flip into the model's z-up world axes.

Seeding: one stream, numpy.random.default_rng(seed): first the initial state (all states in the
order u, v, w, one standard normal each), then for every step the noise of all states in the same
order. The numbers depend on (params, seed, axes, dt) only (rounding aside, the same on every
machine with the same numpy/scipy build; planar realizations have no v states, so they differ from
spatial ones).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import scipy.linalg

from uam_sim.disturbances.wind import wind_force
from uam_sim.params import KNOTS_TO_MPS, ParameterError, WindParams, check_number

FT = 0.3048                                  # [m]
LOW_ALTITUDE_LIMIT = 1000.0 * FT             # [m] the specification's low-altitude formulas hold below
PLANAR, SPATIAL = ('x', 'z'), ('x', 'y', 'z')
COMPONENTS = ('u', 'v', 'w')
T_TOLERANCE = 1e-9                           # relative: t must be k dt within it
VAN_LOAN_LIMIT = 20.0                        # a dt beyond which Q_d = P - Phi P Phi^T (discretize)
NOISE_BLOCK = 256                            # steps of noise drawn at once by velocity()


def _altitude_ft(params: WindParams) -> float:
    if params.altitude >= LOW_ALTITUDE_LIMIT:
        raise ParameterError(f'wind.altitude: {params.altitude:g} is outside the allowed range '
                             f'(0, {LOW_ALTITUDE_LIMIT:g}) [m] of wind.model mil_f_8785c '
                             f'(its low-altitude formulas, h < 1000 ft)')
    return params.altitude / FT


def length_scales(params: WindParams) -> tuple[float, float, float]:
    """(L_u, L_v, L_w) [m]: MIL-F-8785C low altitude, evaluated in ft and converted."""
    h = _altitude_ft(params)
    lu = h / (0.177 + 0.000823 * h) ** 1.2
    return lu * FT, lu * FT, h * FT


def intensities(params: WindParams) -> tuple[float, float, float]:
    """(sigma_u, sigma_v, sigma_w) [m/s]: sigma_w = 0.1 W20, the others by MIL-F-8785C's ratio."""
    h = _altitude_ft(params)
    sigma_w = 0.1 * params.w20_knots * KNOTS_TO_MPS
    sigma_u = sigma_w / (0.177 + 0.000823 * h) ** 0.4
    return sigma_u, sigma_u, sigma_w


def mean_wind(params: WindParams, axes: tuple[str, ...]) -> np.ndarray:
    """w_0 in the world `axes` [m/s]: `wind.static_wind` as (horizontal, vertical) with the
    horizontal along +x, or already one value per axis."""
    w0 = np.asarray(params.static_wind, dtype=float)
    if len(w0) == len(axes):
        return w0.copy()
    if len(w0) == 2 and len(axes) == 3:
        return np.array([w0[0], 0.0, w0[1]])
    raise ParameterError(f'wind.static_wind: expected 2 or {len(axes)} values for axes {axes}, got {len(w0)}')


def airspeed(params: WindParams, axes: tuple[str, ...] = PLANAR) -> float:
    """V = max(|w_0|, V_min) [m/s], the frozen-turbulence speed of the hovering vehicle."""
    return max(float(np.linalg.norm(mean_wind(params, axes))), params.airspeed_min)


def psd(params: WindParams, component: str, omega: np.ndarray, axes: tuple[str, ...] = PLANAR) -> np.ndarray:
    """The one-sided temporal PSD Phi(omega) = Phi(Omega = omega / V) / V of `component` (u, v or w)
    at omega [rad/s], in [(m/s)^2 / (rad/s)]; it integrates to sigma^2 over [0, inf)."""
    i = COMPONENTS.index(component)
    sigma, length, speed = intensities(params)[i], length_scales(params)[i], airspeed(params, axes)
    x = (length * np.asarray(omega, dtype=float) / speed) ** 2
    if component == 'u':
        return sigma ** 2 * 2.0 * length / (np.pi * speed) / (1.0 + x)
    return sigma ** 2 * length / (np.pi * speed) * (1.0 + 3.0 * x) / (1.0 + x) ** 2


def autocovariance(params: WindParams, component: str, tau: np.ndarray, axes: tuple[str, ...] = PLANAR) -> np.ndarray:
    """R(tau) [(m/s)^2] of `component`, the Fourier pair of `psd` (module docstring)."""
    i = COMPONENTS.index(component)
    sigma, length = intensities(params)[i], length_scales(params)[i]
    at = airspeed(params, axes) / length * np.abs(np.asarray(tau, dtype=float))
    if component == 'u':
        return sigma ** 2 * np.exp(-at)
    return sigma ** 2 * np.exp(-at) * (1.0 - at / 2.0)


@dataclasses.dataclass(frozen=True)
class ShapingFilter:
    """One component's continuous filter x' = A x + B eta, y = C x (module docstring)."""

    a: np.ndarray                     # (n, n) [1/s]
    b: np.ndarray                     # (n, 1)
    c: np.ndarray                     # (1, n)

    @classmethod
    def first_order(cls, sigma: float, rate: float) -> ShapingFilter:
        return cls(np.array([[-rate]]), np.ones((1, 1)), np.array([[sigma * math.sqrt(2.0 * rate)]]))

    @classmethod
    def second_order(cls, sigma: float, rate: float) -> ShapingFilter:
        a = rate * np.array([[0.0, 1.0], [-1.0, -2.0]])
        c = sigma * math.sqrt(rate) * np.array([[1.0, math.sqrt(3.0)]])
        return cls(a, np.array([[0.0], [1.0]]), c)

    def stationary_covariance(self) -> np.ndarray:
        """P with A P + P A^T + B B^T = 0."""
        p = scipy.linalg.solve_continuous_lyapunov(self.a, -self.b @ self.b.T)
        return np.asarray(0.5 * (p + p.T))

    def discretize(self, dt: float) -> tuple[np.ndarray, np.ndarray]:
        """(Phi, Q_d) for the step dt [s] by Van Loan's method (module docstring). Its block
        expm(-A dt) grows as exp(a dt); past a dt = VAN_LOAN_LIMIT (the field decorrelated within a
        step; V of thousands of m/s) Q_d is taken as P - Phi P Phi^T instead, the same integral for a
        stationary filter and exact to rounding once Phi is below exp(-VAN_LOAN_LIMIT)."""
        n = self.a.shape[0]
        if float(np.abs(np.linalg.eigvals(self.a)).max()) * dt > VAN_LOAN_LIMIT:
            phi = scipy.linalg.expm(self.a * dt)
            p = self.stationary_covariance()
            q = p - phi @ p @ phi.T
            return phi, 0.5 * (q + q.T)
        m = np.zeros((2 * n, 2 * n))
        m[:n, :n], m[:n, n:], m[n:, n:] = -self.a, self.b @ self.b.T, self.a.T
        f = scipy.linalg.expm(m * dt)
        phi = f[n:, n:].T
        q = phi @ f[:n, n:]
        return phi, 0.5 * (q + q.T)


def shaping_filters(params: WindParams, axes: tuple[str, ...]) -> dict[str, ShapingFilter]:
    """The filters of the components the `axes` need: u, w (planar) or u, v, w (spatial)."""
    speed = airspeed(params, axes)
    sigmas, lengths = intensities(params), length_scales(params)
    names = ('u', 'w') if len(axes) == 2 else COMPONENTS
    filters = {}
    for name in names:
        i = COMPONENTS.index(name)
        make = ShapingFilter.first_order if name == 'u' else ShapingFilter.second_order
        filters[name] = make(sigmas[i], speed / lengths[i])
    return filters


def gust_axes(params: WindParams, axes: tuple[str, ...]) -> np.ndarray:
    """The (len(axes), n_components) map from (u, w) or (u, v, w) to the world axes."""
    w0 = mean_wind(params, axes)
    horizontal = w0[:-1]
    norm = float(np.linalg.norm(horizontal))
    d = horizontal / norm if norm > 0.0 else np.eye(len(horizontal))[0]
    if len(axes) == 2:
        return np.array([[d[0], 0.0], [0.0, 1.0]])
    return np.array([[d[0], -d[1], 0.0], [d[1], d[0], 0.0], [0.0, 0.0, 1.0]])


def _check_axes(axes: tuple[str, ...]) -> tuple[str, ...]:
    axes = tuple(axes)
    if axes not in (PLANAR, SPATIAL):
        raise ValueError(f"axes: expected ('x', 'z') or ('x', 'y', 'z'), got {axes!r}")
    return axes


class _Cursor:
    """The filter's mutable state: the stream, the step index k and x_k. The noise is drawn NOISE_BLOCK
    steps at a time into a reused buffer (the same numbers as one step at a time: the Generator's
    normals come in order whatever the shape asked for); nothing grows with the run."""

    def __init__(self, n: int) -> None:
        self.rng = np.random.default_rng(0)       # replaced by the seed's stream at k = 0
        self.k = -1                               # no state yet
        self.x = np.zeros(n)
        self.noise = np.zeros((NOISE_BLOCK, n))
        self.row = NOISE_BLOCK                    # the next unused row of `noise`
        self.stacked = np.zeros(2 * n)            # (x_k, e_k)


@dataclasses.dataclass(frozen=True)
class DrydenGust:
    """One realization of MIL-F-8785C turbulence (wind.model: mil_f_8785c) plus the mean wind w_0,
    in the world `axes`; a Wind (uam_sim.disturbances.base). The block-diagonal filter of all
    components: x_{k+1} = phi x_k + q_factor e_k, velocity(k dt) = mean + output x_k."""

    params: WindParams
    seed: int
    axes: tuple[str, ...]
    dt: float                         # [s]
    phi: np.ndarray                   # (n, n)
    q: np.ndarray                     # (n, n) Q_d
    q_factor: np.ndarray              # (n, n) lower Cholesky factor of Q_d
    p: np.ndarray                     # (n, n) the stationary covariance
    p_factor: np.ndarray              # (n, n) lower Cholesky factor of P
    components: np.ndarray            # (n_components, n): C, block-diagonal, rows u, (v,) w
    rotation: np.ndarray              # (len(axes), n_components): gust_axes
    output: np.ndarray                # (len(axes), n): rotation @ components
    mean: np.ndarray                  # (len(axes),) w_0 [m/s]
    transition: np.ndarray            # (n, 2 n): [phi, q_factor], one product per step
    _cursor: _Cursor = dataclasses.field(repr=False, compare=False)

    @classmethod
    def realize(cls, params: WindParams, seed: int, axes: tuple[str, ...], dt: float) -> DrydenGust:
        axes = _check_axes(axes)
        dt = check_number('dt', dt, 0.0, None, low_open=True)
        filters = shaping_filters(params, axes)
        parts = [f.discretize(dt) for f in filters.values()]
        phi = scipy.linalg.block_diag(*[p[0] for p in parts])
        q = scipy.linalg.block_diag(*[p[1] for p in parts])
        p = scipy.linalg.block_diag(*[f.stationary_covariance() for f in filters.values()])
        components = scipy.linalg.block_diag(*[f.c for f in filters.values()])
        rotation = gust_axes(params, axes)
        q_factor = np.linalg.cholesky(q)
        return cls(params, int(seed), axes, dt, phi, q, q_factor, p, np.linalg.cholesky(p),
                   components, rotation, rotation @ components, mean_wind(params, axes), np.hstack([phi, q_factor]),
                   _Cursor(phi.shape[0]))

    def step_index(self, t: float) -> int:
        """k with t = k dt (within T_TOLERANCE relative), else a ValueError."""
        if not math.isfinite(t) or t < 0.0:
            raise ValueError(f'wind velocity asked at t = {t!r}: expected a finite t >= 0')
        k = round(t / self.dt)
        if abs(t - k * self.dt) > T_TOLERANCE * max(abs(t), self.dt):
            raise ValueError(f'wind velocity asked at t = {t!r}, not a multiple of the step {self.dt!r}')
        return k

    def velocity(self, t: float) -> np.ndarray:
        """The wind w_0 + gust at t = k dt [m/s] in the world axes; zero when disabled. A pure function
        of t: a later t advances the filter, a repeated one returns the same sample, an earlier one
        restarts it from the seed."""
        if not self.params.enabled:
            return np.zeros(len(self.axes))
        k = self.step_index(t)
        cursor, n = self._cursor, self.phi.shape[0]
        if k < cursor.k or cursor.k < 0:
            cursor.rng = np.random.default_rng(self.seed)
            np.dot(self.p_factor, cursor.rng.standard_normal(n), out=cursor.x)
            cursor.k, cursor.row = 0, NOISE_BLOCK
        while cursor.k < k:
            if cursor.row == NOISE_BLOCK:
                cursor.rng.standard_normal(out=cursor.noise)
                cursor.row = 0
            cursor.stacked[:n] = cursor.x
            cursor.stacked[n:] = cursor.noise[cursor.row]
            np.dot(self.transition, cursor.stacked, out=cursor.x)
            cursor.row += 1
            cursor.k += 1
        return self.mean + self.output @ cursor.x

    def force(self, velocity: np.ndarray) -> np.ndarray:
        """The force of the wind `velocity` on the base CoG (paper Eq 35) [N]."""
        return wind_force(self.params, velocity)

    def ensemble(self, n_steps: int, n_paths: int, seed: int | None = None, every: int = 1) -> np.ndarray:
        """Independent realizations at once, (ceil(n_steps / every), len(axes), n_paths) [m/s]: the
        samples k = 0, every, 2 every, ... < n_steps of n_paths paths, each step drawing the noise of
        all paths from one stream default_rng(seed) (the realization's own seed by default). With
        n_paths = 1 and the realization's seed it is velocity(k dt) (the same draws in the same order).
        For checks and tools (tests/unit/test_dryden.py, tools/wind_spectra.py); ignores `enabled`."""
        rng = np.random.default_rng(self.seed if seed is None else seed)
        n = self.phi.shape[0]
        stacked = np.empty((2 * n, n_paths))          # (x_k, e_k) of every path
        x = self.p_factor @ rng.standard_normal((n, n_paths))
        out = np.empty(((n_steps + every - 1) // every, len(self.axes), n_paths))
        for k in range(n_steps):
            if k % every == 0:
                np.dot(self.output, x, out=out[k // every])
            if k + 1 < n_steps:
                stacked[:n] = x
                rng.standard_normal(out=stacked[n:])
                np.dot(self.transition, stacked, out=x)
        out += self.mean[None, :, None]
        return out
