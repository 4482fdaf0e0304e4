"""Figures like the paper's Figs 7-14 (matplotlib, files only; no display needed).

Left-hand figure: ||e(t)|| with the T_path line and the end-effector force on a second
axis. Right-hand figure: the x-z plane with the desired path, the end-effector, the
base CoG and the system CoG, and the arm drawn at a few instants. For several runs,
their error curves overlaid.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from uam_bringup.scoring.bag_reader import Recording  # noqa: E402
from uam_bringup.scoring.metrics import ee_error  # noqa: E402
from uam_bringup.scoring.score import Score  # noqa: E402
from uam_sim.models.planar.newton_euler import positions  # noqa: E402
from uam_sim.params import UamParams  # noqa: E402
from uam_sim.topics import DISTURBANCE, EE_REFERENCE, STATE  # noqa: E402

ARM_SNAPSHOTS = 5


def error_figure(recording: Recording, score: Score, path: Path) -> Path:
    steps, e = ee_error(recording.topics)
    t = steps * recording.dt
    fig, ax = plt.subplots(figsize=(7, 3.8))
    ax.plot(t, e * 1e3, color='tab:blue', lw=1.0, label='||e(t)||')
    if score.t_path is not None:
        ax.axvline(score.t_path, color='black', lw=1.0, label='T_path')
    ax.set_xlabel('t [s]')
    ax.set_ylabel('end-effector error [mm]')
    ax.set_title(f'{score.scenario}: {score.algorithm} CLIK ({score.status})')
    disturbance = recording.topics[DISTURBANCE.name]
    if len(disturbance['step']) and np.any(disturbance['ee_force']):
        twin = ax.twinx()
        twin.plot(disturbance['step'] * recording.dt, np.linalg.norm(disturbance['ee_force'], axis=1),
                  color='tab:orange', lw=1.0)
        twin.set_ylabel('end-effector force F_EE [N]', color='tab:orange')
    ax.legend(loc='upper left')
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def plane_figure(recording: Recording, score: Score, path: Path) -> Path:
    params = recording.run_info.scenario.plant if recording.run_info else UamParams()
    state, reference = recording.topics[STATE.name], recording.topics[EE_REFERENCE.name]
    fig, ax = plt.subplots(figsize=(5.5, 5.5))
    for k in np.linspace(0, len(state['step']) - 1, ARM_SNAPSHOTS).astype(int):
        chain = positions(params, state['base_pose'][k], state['q'][k])
        points = np.array([chain.base, *chain.joints])
        ax.plot(points[:, 0], points[:, 1], '-o', color='0.6', lw=1.5, ms=3, zorder=1)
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
    ax.legend(loc='best', fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def overlay_figure(recordings: Sequence[Recording], scores: Sequence[Score], path: Path) -> Path:
    fig, ax = plt.subplots(figsize=(7, 3.8))
    for recording, score in zip(recordings, scores):
        steps, e = ee_error(recording.topics)
        ax.plot(steps * recording.dt, e * 1e3, lw=1.0, label=f'{score.scenario} ({score.algorithm}, seed {score.seed})')
    ax.set_xlabel('t [s]')
    ax.set_ylabel('end-effector error [mm]')
    ax.set_yscale('log')
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
