"""Figures like the paper's Figs 7-14, and the run's signals (matplotlib, files only; no display
needed).

Error figure: ||e(t)|| with the T_path line, the score's threshold, the claim's bound, the
settling band and when the error settled into it, and the end-effector force on a second axis
(linear or log scale). Components: the x and z error. Plane: the x-z plane with the desired path,
the end-effector, the base CoG and the system CoG, and the arm drawn at a few instants, each
labelled with its time. States: base pose, joint angles, rates and torques, U1 and U2 against
time. For several runs, their error curves overlaid.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import ticker  # noqa: E402

from uam_bringup.analysis.metrics import ee_error, ee_error_components  # noqa: E402
from uam_bringup.analysis.score import Score  # noqa: E402
from uam_bringup.analysis.tables import bag_labels  # noqa: E402
from uam_bringup.configuration.claim import Claim  # noqa: E402
from uam_bringup.record import Recording  # noqa: E402
from uam_sim.models.planar.newton_euler import positions  # noqa: E402
from uam_sim.params import UamParams  # noqa: E402
from uam_sim.topics import DISTURBANCE, EE_REFERENCE, STATE, THRUST  # noqa: E402

ARM_SNAPSHOTS = 5
DPI = 120


def legible_log_axis(ax: Any, which: str = 'y') -> None:
    """A log scale on `ax`'s `which` axis whose ticks read as numbers (0.5, 1, 2, 5, 10, ...), not
    as powers of ten."""
    (ax.set_xscale if which == 'x' else ax.set_yscale)('log')
    axis = ax.xaxis if which == 'x' else ax.yaxis
    axis.set_major_locator(ticker.LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    axis.set_major_formatter(ticker.FuncFormatter(lambda value, _: f'{value:g}'))
    axis.set_minor_formatter(ticker.NullFormatter())


def _save(fig: Any, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def _claim_lines(ax: Any, claim: Claim, score: Score) -> None:
    """The claim's bounds, in red: on the error [mm], below max_error and above min_error; in
    time, the instant by which the error is to settle after the first impulse."""
    if claim.max_error is not None:
        ax.axhline(claim.max_error * 1e3, color='tab:red', ls='--', lw=1.0,
                   label=f'claim: max < {claim.max_error * 1e3:g} mm')
    if claim.min_error is not None:
        ax.axhline(claim.min_error * 1e3, color='tab:red', ls=':', lw=1.0,
                   label=f'claim: error > {claim.min_error * 1e3:g} mm')
    if claim.settles_within is not None and score.impulses:
        ax.axvline(score.impulses[0].start + claim.settles_within, color='tab:red', ls='--', lw=1.0,
                   label=f'claim: settles within {claim.settles_within:g} s')


def _settling(ax: Any, score: Score) -> None:
    """The settling band, and when the error entered it for good after each impulse."""
    if not score.impulses:
        return
    ax.axhline(score.band * 1e3, color='tab:green', lw=0.8, label=f'settling band {score.band * 1e3:g} mm')
    settled = [impulse.start + impulse.settling_time for impulse in score.impulses
               if impulse.settling_time is not None]
    for i, time in enumerate(settled):
        ax.axvline(time, color='tab:green', ls=':', lw=1.0, label='inside the band from here' if i == 0 else None)


def error_figure(recording: Recording, score: Score, path: Path, log: bool = False) -> Path:
    """||e(t)|| [mm] with the phase, threshold, claim and settling lines; log scale if `log`."""
    steps, e = ee_error(recording.topics)
    t = steps * recording.dt
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    ax.plot(t, e * 1e3, color='tab:blue', lw=1.0, label='||e(t)||')
    if score.t_path is not None:
        ax.axvline(score.t_path, color='black', lw=1.0, label='T_path')
    ax.axhline(score.threshold * 1e3, color='0.5', ls='-.', lw=0.8, label=f'threshold {score.threshold * 1e3:g} mm')
    if recording.run_info is not None:
        _claim_lines(ax, recording.run_info.scenario.claim, score)
    _settling(ax, score)
    if log:
        legible_log_axis(ax)
        # From a hundredth of the band: the first steps' 1e-12 m would squash what matters.
        ax.set_ylim(score.band * 1e3 / 100, None)
    ax.set_xlabel('t [s]')
    ax.set_ylabel('end-effector error [mm]')
    ax.set_title(f'{score.scenario}: {score.algorithm} CLIK ({score.status})')
    disturbance = recording.topics[DISTURBANCE.name]
    if len(disturbance['step']) and np.any(disturbance['ee_force']):
        twin = ax.twinx()
        twin.plot(disturbance['step'] * recording.dt, np.linalg.norm(disturbance['ee_force'], axis=1),
                  color='tab:orange', lw=1.0)
        twin.set_ylabel('end-effector force F_EE [N]', color='tab:orange')
    ax.legend(loc='upper right', fontsize=7, framealpha=0.9)
    return _save(fig, path)


def components_figure(recording: Recording, score: Score, path: Path) -> Path:
    """The error's x and z components [mm], x_e,des - x_e."""
    steps, components = ee_error_components(recording.topics)
    t = steps * recording.dt
    fig, ax = plt.subplots(figsize=(7.5, 3.6))
    for axis, name in enumerate(('x', 'z')):
        ax.plot(t, components[:, axis] * 1e3, lw=1.0, label=f'e_{name}')
    ax.axhline(0.0, color='0.7', lw=0.6)
    if score.t_path is not None:
        ax.axvline(score.t_path, color='black', lw=1.0, label='T_path')
    ax.set_xlabel('t [s]')
    ax.set_ylabel('x_e,des - x_e [mm]')
    ax.set_title(f'{score.scenario}: end-effector error components')
    ax.legend(loc='upper right', fontsize=8)
    return _save(fig, path)


def _series(ax: Any, t: np.ndarray, values: np.ndarray, names: Sequence[str], unit: str, title: str) -> None:
    """One panel of the states figure: a line per column of `values`."""
    for column, name in zip(np.atleast_2d(values.T), names, strict=True):
        ax.plot(t, column, lw=0.9, label=name)
    ax.set_ylabel(unit)
    ax.set_title(title, fontsize=9, loc='left')
    ax.legend(loc='best', fontsize=7, ncol=len(names))


def states_figure(recording: Recording, score: Score, path: Path) -> Path:
    """Base pose, joint angles, rates and torques, and the thrust commands against time."""
    state, thrust = recording.topics[STATE.name], recording.topics[THRUST.name]
    t, joints = state['step'] * recording.dt, [f'q{i + 1}' for i in range(state['q'].shape[1])]
    fig, axes = plt.subplots(6, 1, figsize=(8, 13), sharex=True)
    _series(axes[0], t, state['base_pose'][:, :2], ('x', 'z'), '[m]', 'base position')
    _series(axes[1], t, np.degrees(state['base_pose'][:, 2]), ('pitch',), '[deg]', 'base pitch')
    _series(axes[2], t, state['q'], joints, '[rad]', 'joint angles')
    _series(axes[3], t, state['dq'], [f'dq{i + 1}' for i in range(len(joints))], '[rad/s]', 'joint rates')
    _series(axes[4], t, state['tau'], [f'tau{i + 1}' for i in range(len(joints))], '[N m]', 'joint torques')
    t_thrust = thrust['step'] * recording.dt
    _series(axes[5], t_thrust, thrust['actuation'][:, 0], ('U1',), 'U1 [N]', 'thrust U1 and moment U2')
    twin = axes[5].twinx()
    twin.plot(t_thrust, thrust['actuation'][:, 1], color='tab:orange', lw=0.9)
    twin.set_ylabel('U2 [N m]', color='tab:orange')
    for ax in axes:
        if score.t_path is not None:
            ax.axvline(score.t_path, color='black', lw=0.8)
    axes[-1].set_xlabel('t [s]')
    fig.suptitle(f'{score.scenario}: {score.algorithm} CLIK, states and commands (T_path: black line)', fontsize=10)
    return _save(fig, path)


def plane_figure(recording: Recording, score: Score, path: Path) -> Path:
    params = recording.run_info.scenario.plant if recording.run_info else UamParams()
    state, reference = recording.topics[STATE.name], recording.topics[EE_REFERENCE.name]
    fig, ax = plt.subplots(figsize=(6, 6))
    # The arm at a few instants, light to dark as time goes, each named in the legend with its
    # time (labels at the arm would pile up where the snapshots meet).
    snapshots = np.linspace(0, len(state['step']) - 1, ARM_SNAPSHOTS).astype(int)
    for shade, k in zip(np.linspace(0.75, 0.2, ARM_SNAPSHOTS), snapshots, strict=True):
        chain = positions(params, state['base_pose'][k], state['q'][k])
        points = np.array([chain.base, *chain.joints])
        ax.plot(points[:, 0], points[:, 1], '-o', color=str(shade), lw=1.5, ms=3, zorder=1,
                label=f'arm at t = {state["step"][k] * recording.dt:.2f} s')
    ax.plot(reference['position'][:, 0], reference['position'][:, 1], color='tab:cyan', lw=2.5, label='desired path')
    ax.plot(state['ee_position'][:, 0], state['ee_position'][:, 1], color='tab:blue', lw=0.8, label='end-effector')
    ax.plot(state['base_pose'][:, 0], state['base_pose'][:, 1], color='tab:green', lw=1.0, label='base CoG')
    ax.plot(state['cog_position'][:, 0], state['cog_position'][:, 1], color='tab:purple', lw=1.0,
            label='system CoG')
    ax.plot(*state['cog_position'][0], '*', color='tab:blue', ms=12, label='system CoG at t = 0')
    ax.set_aspect('equal', adjustable='datalim')
    ax.set_xlabel('x [m]')
    ax.set_ylabel('z [m]')
    ax.set_title(f'{score.scenario}: x-z plane')
    ax.legend(loc='best', fontsize=7)
    return _save(fig, path)


def overlay_figure(recordings: Sequence[Recording], scores: Sequence[Score], path: Path) -> Path:
    """The error curves of several runs on a log axis, each labelled by its bag (tables.bag_labels)."""
    fig, ax = plt.subplots(figsize=(7.5, 4))
    for recording, score, label in zip(recordings, scores, bag_labels(scores), strict=True):
        steps, e = ee_error(recording.topics)
        ax.plot(steps * recording.dt, e * 1e3, lw=1.0, label=f'{label}: {score.algorithm}, seed {score.seed}')
    ax.set_xlabel('t [s]')
    ax.set_ylabel('end-effector error [mm]')
    legible_log_axis(ax)
    ax.legend(fontsize=7)
    return _save(fig, path)


def run_figures(recording: Recording, score: Score, folder: Path, log: bool = False) -> list[Path]:
    """Every figure of one run into `folder`, named after its bag: _error, _components, _plane, _states."""
    stem = Path(score.bag).name
    return [error_figure(recording, score, folder / f'{stem}_error.png', log),
            components_figure(recording, score, folder / f'{stem}_components.png'),
            plane_figure(recording, score, folder / f'{stem}_plane.png'),
            states_figure(recording, score, folder / f'{stem}_states.png')]
