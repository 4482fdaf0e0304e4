"""The wind models against MIL-F-8785C: for `paper` (the sum of sines, uam_sim/disturbances/wind.py)
and `mil_f_8785c` (the shaping filters, uam_sim/disturbances/dryden.py) at the defaults (3 m, 15 kt,
no mean wind, so V = wind.airspeed_min = 1 m/s), the realized sigma of each component against the
specification's, and the worst error of the estimated PSD in dB over the decade 0.15-1.5 rad/s (the
upper decade of the paper's band), at dt = 1e-4, 1e-3, 2e-2 s. The table is docs/wind.md's.

Estimates: an ensemble of PATHS independent realizations (seeds) of RECORD s each, kept at 50 Hz
(every sample of dt = 2e-2; every 20th, 200th of the finer steps, which sample the same continuous
process: the filter is exact), Welch with Hann segments of SEGMENT s averaged over segments and paths
and then over 10 log-spaced bands in the decade; the `noise` column is the estimate's own 1-sigma
scatter in a band's worst case (from the number of averages), the floor of what can be resolved.
The sum of sines is a function of t alone: dt only samples it, so its rows agree.

Run: tools/in-env python tools/wind_spectra.py [--figure]   (about a minute; most of it dt = 1e-4)
"""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path

import numpy as np
import scipy.signal

from uam_sim.disturbances import dryden, wind
from uam_sim.disturbances.dryden import PLANAR, DrydenGust
from uam_sim.params import WindParams

STEPS = (1e-4, 1e-3, 2e-2)           # [s]
KEEP = 2e-2                          # [s] the kept sampling interval
SEGMENT = 2 ** 14                    # Welch segment, samples at KEEP (328 s: 0.019 rad/s resolution)
RECORD = 2 ** 15                     # samples at KEEP per path (655 s, 3 half-overlapping segments)
PATHS = 32
DECADE = (0.15, 1.5)                 # [rad/s]
BANDS = 10
FIGURE = Path(__file__).resolve().parents[1] / 'docs' / 'figures' / 'wind_spectra.png'


def mil_record(params: WindParams, dt: float) -> np.ndarray:
    """(RECORD, 2, PATHS) of mil_f_8785c, (horizontal, vertical), sampled every KEEP."""
    every = round(KEEP / dt)
    return DrydenGust.realize(params, 1, PLANAR, dt).ensemble(RECORD * every, PATHS, every=every)


def paper_record(params: WindParams, dt: float) -> np.ndarray:
    """(RECORD, 2, PATHS) of the sum of sines at t = k KEEP (k KEEP / dt steps of dt), seeds 1..PATHS."""
    t = np.arange(RECORD) * KEEP
    out = np.empty((RECORD, 2, PATHS))
    for path in range(PATHS):
        gust = wind.SumOfSinesGust.realize(params, path + 1, PLANAR, dt)
        phase = gust.omega[None, :, None] * t + gust.phases[:, :, None]
        out[:, :, path] = (gust.static[:, None] + np.sum(gust.amplitudes[:, :, None] * np.sin(phase), axis=1)).T
    return out


def psd_estimate(series: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(omega [rad/s], one-sided PSD [(m/s)^2 / (rad/s)]) by Welch, averaged over the paths."""
    f, s = scipy.signal.welch(series, fs=1.0 / KEEP, nperseg=SEGMENT, axis=0)
    return 2.0 * np.pi * f, s.mean(axis=1) / (2.0 * np.pi)


def band_errors(omega: np.ndarray, estimate: np.ndarray, analytic: np.ndarray) -> tuple[float, float]:
    """(the worst |error| [dB] of the band-averaged estimate, the worst band's 1-sigma scatter [dB])."""
    edges = np.geomspace(DECADE[0], DECADE[1], BANDS + 1)
    averages = 3 * PATHS                         # Welch segments (50 % overlap, 3 in RECORD) times paths
    worst, scatter = 0.0, 0.0
    for lo, hi in zip(edges[:-1], edges[1:], strict=True):
        band = (omega >= lo) & (omega < hi)
        if not band.any():
            continue
        error = 10.0 * np.log10(estimate[band].mean() / analytic[band].mean())
        worst = max(worst, abs(float(error)))
        scatter = max(scatter, 10.0 * np.log10(1.0 + 1.0 / np.sqrt(averages * band.sum())))
    return worst, scatter


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--figure', action='store_true', help=f'write {FIGURE.relative_to(FIGURE.parents[2])}')
    args = parser.parse_args()
    paper = WindParams()
    mil = dataclasses.replace(paper, model='mil_f_8785c')
    su, _, sw = dryden.intensities(mil)
    print(f'specification: sigma_u {su:.3f} m/s, sigma_w {sw:.3f} m/s; L_u {dryden.length_scales(mil)[0]:.2f} m, '
          f'L_w {dryden.length_scales(mil)[2]:.2f} m; V {dryden.airspeed(mil):g} m/s')
    exact = np.sqrt(np.sum(wind.SumOfSinesGust.realize(paper, 1, PLANAR, 1e-3).amplitudes ** 2, axis=1) / 2)
    print(f'paper, exact time-averaged sigma: horizontal {exact[0]:.3f}, vertical {exact[1]:.3f} m/s')
    print(f'{PATHS} paths x {RECORD * KEEP:.0f} s; PSD over {DECADE[0]}-{DECADE[1]} rad/s in {BANDS} bands')
    print('| model | dt [s] | sigma_h / spec [m/s] | sigma_v / spec [m/s] | worst PSD error h, v [dB] | noise [dB] |')
    print('|---|---|---|---|---|---|')
    curves = {}
    for name, params, record in (('paper', paper, paper_record), ('mil_f_8785c', mil, mil_record)):
        for dt in STEPS:
            series = record(params, dt)
            cells, errors, noise = [], [], 0.0
            for axis, (component, sigma) in enumerate((('u', su), ('w', sw))):
                cells.append(f'{series[:, axis, :].std():.3f} / {sigma:.3f}')
                omega, estimate = psd_estimate(series[:, axis, :])
                worst, scatter = band_errors(omega, estimate, dryden.psd(mil, component, omega))
                errors.append(f'{worst:.2f}')
                noise = max(noise, scatter)
                if dt == 1e-3:
                    curves[name, component] = (omega, estimate)
            print(f'| {name} | {dt:g} | {cells[0]} | {cells[1]} | {", ".join(errors)} | {noise:.2f} |', flush=True)
    if args.figure:
        write_figure(mil, curves)


def write_figure(params: WindParams, curves: dict[tuple[str, str], tuple[np.ndarray, np.ndarray]]) -> None:
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, component, title in zip(axes, ('u', 'w'), ('horizontal (u)', 'vertical (w)'), strict=True):
        omega = np.geomspace(0.005, 20.0, 400)
        ax.loglog(omega, dryden.psd(params, component, omega), 'k', label='MIL-F-8785C, V = 1 m/s')
        for name, style in (('paper', 'C1'), ('mil_f_8785c', 'C0')):
            w, s = curves[name, component]
            keep = (w > 0) & (w <= 20.0)
            ax.loglog(w[keep], s[keep], style, lw=0.8, alpha=0.8, label=f'{name} (Welch, dt 1e-3)')
        ax.axvspan(*DECADE, color='0.9', zorder=0)
        ax.set_title(title)
        ax.set_xlabel('omega [rad/s]')
        ax.set_ylim(1e-5, 1e2)
    axes[0].set_ylabel('PSD [(m/s)^2 / (rad/s)]')
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    FIGURE.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(FIGURE, dpi=110)
    print(f'wrote {FIGURE}')


if __name__ == '__main__':
    main()
