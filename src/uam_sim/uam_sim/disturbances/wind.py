"""Dryden wind gusts as a sum of sines and the force they exert on the base (paper Sec 4.1).

Eq 29:  w(t) = w_0 + dw(t), (horizontal, vertical) [m/s]
Eq 30:  dw_j(t) = sum_i a_j,i sin(Omega_i t + phi_j,i)
Eq 31:  a_j,i = sqrt(dOmega Phi_j(Omega_i))
Eq 32:  Phi_h = sigma_h^2 (2 L_h / pi) / (1 + (L_h Omega)^2)
        Phi_v = sigma_v^2 (L_v / pi) (1 + 3 (L_v Omega)^2) / (1 + (L_v Omega)^2)^2
Eq 33:  L_h / L_v = (0.177 + 0.0027 z)^-1.2,  sigma_h / sigma_v = (0.177 + 0.0027 z)^-0.4
        with L_v = z and sigma_v = 0.1 w_20.
Eq 34-36: F = S_e A |w|^2 projected on the wind direction psi_w,
        S_ex = beta pi r^2 sin(theta) + alpha pi r h cos(theta), S_ez likewise with phi.

Eq 36 as printed multiplies beta (named the lateral fill factor) by the base area
pi r^2 and alpha (the base fill factor) by the lateral area pi r h, the reverse of
their names; it is implemented as printed. With the paper's theta = 0 and S_ez held
constant (phi = 0): S_ex = S_ez = alpha pi r h.

Equal spacing: Omega_i = linspace(omega_min, omega_max, n); dOmega is their spacing
(omega_max - omega_min) / (n - 1). Phases are uniform in [0, 2 pi) from the seed,
drawn separately for the horizontal and vertical components.

In space (docs/wind.md). The paper's horizontal component is x; y is a second horizontal one with
the same spectrum Phi_h and phases of its own, drawn after the paper's (so x and z are the planar
realization's for the same seed), and no static part. The base is the paper's upright cylinder,
symmetric about z: a horizontal wind meets the lateral area whichever way it blows, so
F = A |w| (S_ex w_x, S_ex w_y, S_ez w_z), which is Eq 35 in the x-z plane.
"""

from __future__ import annotations

import dataclasses
import math

import numba
import numpy as np

from uam_sim.disturbances.base import world_indices
from uam_sim.params import KNOTS_TO_MPS, WindParams


def length_scales(params: WindParams) -> tuple[float, float]:
    """(L_h, L_v) [m] of Eq 33 at the configured altitude."""
    lv = params.altitude
    return lv / (0.177 + 0.0027 * params.altitude) ** 1.2, lv


def intensities(params: WindParams) -> tuple[float, float]:
    """(sigma_h, sigma_v) [m/s] of Eq 33."""
    sigma_v = 0.1 * params.w20_knots * KNOTS_TO_MPS
    return sigma_v / (0.177 + 0.0027 * params.altitude) ** 0.4, sigma_v


def psd_horizontal(params: WindParams, omega: np.ndarray) -> np.ndarray:
    """Phi_h(Omega) of Eq 32 [(m/s)^2 / (rad/s)]."""
    lh, _ = length_scales(params)
    sigma_h, _ = intensities(params)
    return sigma_h ** 2 * 2.0 * lh / np.pi / (1.0 + (lh * omega) ** 2)


def psd_vertical(params: WindParams, omega: np.ndarray) -> np.ndarray:
    """Phi_v(Omega) of Eq 32 [(m/s)^2 / (rad/s)]."""
    _, lv = length_scales(params)
    _, sigma_v = intensities(params)
    x = (lv * omega) ** 2
    return sigma_v ** 2 * lv / np.pi * (1.0 + 3.0 * x) / (1.0 + x) ** 2


def frequencies(params: WindParams) -> np.ndarray:
    """Omega_i equally spaced in [omega_min, omega_max] [rad/s]."""
    return np.linspace(params.omega_min, params.omega_max, params.n_sines)


def frequency_step(params: WindParams) -> float:
    """dOmega of Eq 31 [rad/s]; for a single sine, the whole band."""
    if params.n_sines == 1:
        return params.omega_max - params.omega_min
    return (params.omega_max - params.omega_min) / (params.n_sines - 1)


@dataclasses.dataclass(frozen=True)
class SumOfSinesGust:
    """One realization of the paper's gust (wind.model: paper): amplitudes, frequencies and phases
    of Eq 30, and the force of Eqs 34-36; a Wind (uam_sim.disturbances.base)."""

    params: WindParams
    omega: np.ndarray                 # (n,)
    amplitudes: np.ndarray            # (axes, n): per world axis [m/s] (planar: horizontal, vertical)
    phases: np.ndarray                # (axes, n) [rad]
    static: np.ndarray                # w_0 of Eq 29 (axes,) [m/s]

    @classmethod
    def realize(cls, params: WindParams, seed: int, axes: tuple[str, ...], dt: float) -> SumOfSinesGust:
        """The realization of `seed` in the world `axes` (uam_sim.disturbances.base); a sum of sines
        is a function of t, whatever the step dt."""
        rows = list(world_indices(axes))
        omega = frequencies(params)
        step = frequency_step(params)
        horizontal, vertical = psd_horizontal(params, omega), psd_vertical(params, omega)
        amplitudes = np.sqrt(step * np.vstack([horizontal, horizontal, vertical]))
        rng = np.random.default_rng(seed)
        paper = rng.uniform(0.0, 2.0 * np.pi, size=(2, params.n_sines))
        lateral = rng.uniform(0.0, 2.0 * np.pi, size=params.n_sines)
        phases = np.vstack([paper[0], lateral, paper[1]])
        w0_h, w0_v = params.static_wind
        static = np.array([w0_h, 0.0, w0_v])
        return cls(params, omega, amplitudes[rows], phases[rows], static[rows])

    def velocity(self, t: float) -> np.ndarray:
        """w(t) = w_0 + dw(t) (Eqs 29, 30) in the world axes [m/s] (planar: horizontal, vertical);
        zero when disabled."""
        if not self.params.enabled:
            return np.zeros(len(self.static))
        gust = np.sum(self.amplitudes * np.sin(self.omega * t + self.phases), axis=1)
        return self.static + gust

    def force(self, velocity: np.ndarray) -> np.ndarray:
        """The force of the wind `velocity` on the base CoG (Eq 35) [N]."""
        return wind_force(self.params, velocity)


def effective_areas(params: WindParams, theta: float = 0.0, phi: float = 0.0) -> tuple[float, float]:
    """(S_ex, S_ez) [m^2] of Eq 36, as printed (see the module docstring)."""
    r, h = params.cylinder_radius, params.cylinder_height
    base_area, lateral_area = math.pi * r * r, math.pi * r * h
    s_ex = params.beta * base_area * math.sin(theta) + params.alpha * lateral_area * math.cos(theta)
    s_ez = params.beta * base_area * math.sin(phi) + params.alpha * lateral_area * math.cos(phi)
    return s_ex, s_ez


def wind_force(params: WindParams, velocity: np.ndarray) -> np.ndarray:
    """Aerodynamic force on the base CoG (Eq 35) [N] of the wind `velocity`: (x, z), along the wind
    direction psi_w, or (x, y, z) as the module docstring gives it."""
    if len(velocity) == 3:
        return _spatial_force(params, velocity)
    s_ex, s_ez = effective_areas(params)
    return np.array(plane_force(s_ex, s_ez, params.air_factor, float(velocity[0]), float(velocity[1])))


@numba.njit(cache=True)
def plane_force(s_ex: float, s_ez: float, air_factor: float, wx: float, wz: float) -> tuple[float, float]:
    """Eq 35 in the x-z plane: (F_x, F_z) [N] of the wind (wx, wz) [m/s] along its direction psi_w, with the
    effective areas (S_ex, S_ez) [m^2] of Eq 36 and the air factor A [kg/m^3]; (0, 0) in still air. Compiled,
    so that the plant and the batched engine (uam_bringup.batch) run the same arithmetic."""
    speed_sq = wx * wx + wz * wz
    if speed_sq == 0.0:
        return 0.0, 0.0
    psi = math.atan2(wz, wx)
    return s_ex * air_factor * speed_sq * math.cos(psi), s_ez * air_factor * speed_sq * math.sin(psi)


def _spatial_force(params: WindParams, velocity: np.ndarray) -> np.ndarray:
    """F = A |w| (S_ex w_x, S_ex w_y, S_ez w_z) [N] (the module docstring, "In space")."""
    s_ex, s_ez = effective_areas(params)
    w = np.asarray(velocity, dtype=float)
    scale = params.air_factor * math.sqrt(float(w @ w))
    return np.array([scale * s_ex * w[0], scale * s_ex * w[1], scale * s_ez * w[2]])
