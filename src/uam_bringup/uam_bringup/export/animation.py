"""`uam animate BAG`: the run in the x-z plane as an animation (matplotlib; a GIF with Pillow,
an MP4 with ffmpeg): the base drawn as the paper's cylinder seen from the side, the arm, the
desired path, the end-effector's trace and, during an impulse, the force on the end-effector as
an arrow. Played at the run's own pace times `speed`.
"""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.animation import FFMpegWriter, FuncAnimation, PillowWriter  # noqa: E402
from matplotlib.artist import Artist  # noqa: E402

from uam_bringup.record import Recording  # noqa: E402
from uam_sim.models.planar.newton_euler import positions  # noqa: E402
from uam_sim.params import ParameterError  # noqa: E402
from uam_sim.recording.standard import check_drawn  # noqa: E402
from uam_sim.topics import DISTURBANCE, EE_REFERENCE, STATE  # noqa: E402

FORCE_SCALE = 0.01     # [m/N] of the drawn force arrow: 12 N is 12 cm
WRITERS = {'.gif': PillowWriter, '.mp4': FFMpegWriter}


def _frames(recording: Recording, fps: float, speed: float) -> np.ndarray:
    """The indices of the states shown, one per frame."""
    steps = recording.topics[STATE.name]['step']
    times = steps * recording.dt
    shown = np.arange(times[0], times[-1] + 1e-12, speed / fps)
    return np.searchsorted(times, shown).clip(0, len(steps) - 1)


def animate(recording: Recording, out: Path, fps: float = 20.0, speed: float = 1.0,
            progress: Callable[[int, int], None] | None = None) -> Path:
    """Write the animation of `recording` to `out` (.gif or .mp4); `progress(frame, frames)` is
    called as each frame is drawn (matplotlib's progress_callback)."""
    if out.suffix not in WRITERS:
        raise ParameterError(f'--out: {out.name} must end in {" or ".join(WRITERS)}')
    if out.suffix == '.mp4' and not shutil.which('ffmpeg'):
        raise ParameterError('--out: an .mp4 needs ffmpeg on the PATH, which this machine lacks; write a .gif')
    if not 1.0 <= fps <= 60.0:
        raise ParameterError(f'--fps: {fps:g} is outside the allowed range [1, 60]')
    if not 0.01 <= speed <= 100.0:
        raise ParameterError(f'--speed: {speed:g} is outside the allowed range [0.01, 100]')
    if recording.run_info is None:
        raise ParameterError(f'{recording.path}: the bag has no run info, so its plant is unknown')
    scenario = recording.run_info.scenario
    params, radius = check_drawn(scenario.plant), scenario.wind.cylinder_radius
    state, reference = recording.topics[STATE.name], recording.topics[EE_REFERENCE.name]
    force = recording.topics[DISTURBANCE.name]['ee_force']
    frames = _frames(recording, fps, speed)

    fig, ax = plt.subplots(figsize=(5.0, 4.4))
    ax.plot(reference['position'][:, 0], reference['position'][:, 1], color='tab:cyan', lw=2.5, label='desired path')
    trace, = ax.plot([], [], color='tab:blue', lw=1.0, label='end-effector')
    base, = ax.plot([], [], color='0.2', lw=4, solid_capstyle='butt', label='base')
    arm, = ax.plot([], [], '-o', color='tab:orange', lw=2, ms=3, label='arm')
    arrow = ax.annotate('', xy=(0, 0), xytext=(0, 0), arrowprops={'arrowstyle': '->', 'color': 'tab:red', 'lw': 2})
    clock = ax.text(0.02, 0.96, '', transform=ax.transAxes, va='top')
    chains = [positions(params, state['base_pose'][k], state['q'][k]) for k in frames]
    points = np.array([[c.base, *c.joints] for c in chains])
    everything = np.vstack([points.reshape(-1, 2), reference['position'], state['base_pose'][:, :2]])
    low, high = everything.min(axis=0) - radius, everything.max(axis=0) + radius
    ax.set_xlim(low[0], high[0])
    ax.set_ylim(low[1], high[1])
    ax.set_aspect('equal')
    ax.set_xlabel('x [m]')
    ax.set_ylabel('z [m]')
    ax.set_title(f'{scenario.name}: {scenario.clik.algorithm} CLIK')
    ax.legend(loc='lower right', fontsize=7)

    def draw(frame: int) -> list[Artist]:
        k = frames[frame]
        x, z, pitch = state['base_pose'][k]
        along = radius * np.array([np.cos(pitch), np.sin(pitch)])
        base.set_data([x - along[0], x + along[0]], [z - along[1], z + along[1]])
        arm.set_data(points[frame, :, 0], points[frame, :, 1])
        trace.set_data(state['ee_position'][:k + 1, 0], state['ee_position'][:k + 1, 1])
        tip = state['ee_position'][k]
        arrow.xy, arrow.xyann = tip + FORCE_SCALE * force[k], tip
        arrow.set_visible(bool(np.any(force[k])))
        clock.set_text(f't = {state["step"][k] * recording.dt:.2f} s')
        return [base, arm, trace, arrow, clock]

    animation = FuncAnimation(fig, draw, frames=len(frames), blit=False)
    animation.save(out, writer=WRITERS[out.suffix](fps=fps), dpi=80, progress_callback=progress)
    plt.close(fig)
    return out
