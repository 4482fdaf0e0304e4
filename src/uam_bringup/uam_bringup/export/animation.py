"""`uam animate BAG`: the run projected on a plane of the world (matplotlib; a GIF with Pillow,
an MP4 with ffmpeg): the x-z side view by default, the x-y top view or the y-z view (`view`). Drawn
in it: the base as the paper's cylinder, its diameter along the body's x axis (and, seen from above,
the one along its y axis), the arm through the model's frames (PlantModel.arm_frames, placed by
PlantModel.frames, the /tf of an export), the desired path, the end-effector's trace and, during an
impulse, the force on the end-effector as an arrow. Every point is the world's, projected: a view
onto an axis the model does not have (y, for the planar model) is refused, not drawn flat. Played at
the run's own pace times `speed`.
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
from uam_sim.disturbances.base import SPACE, in_space, world_indices  # noqa: E402
from uam_sim.models.base import world_placements  # noqa: E402
from uam_sim.params import ParameterError, quoted  # noqa: E402
from uam_sim.recording.standard import drawn_model  # noqa: E402
from uam_sim.topics import DISTURBANCE, EE_REFERENCE, STATE  # noqa: E402

FORCE_SCALE = 0.01     # [m/N] of the drawn force arrow: 12 N is 12 cm
WRITERS = {'.gif': PillowWriter, '.mp4': FFMpegWriter}
VIEWS = {'xz': (0, 2), 'xy': (0, 1), 'yz': (1, 2)}     # the world axes (horizontal, vertical) of each view
VIEW_NAMES = {'xz': 'x-z side view', 'xy': 'x-y top view', 'yz': 'y-z front view'}


def _frames(recording: Recording, fps: float, speed: float) -> np.ndarray:
    """The indices of the states shown, one per frame."""
    steps = recording.topics[STATE.name]['step']
    times = steps * recording.dt
    shown = np.arange(times[0], times[-1] + 1e-12, speed / fps)
    return np.searchsorted(times, shown).clip(0, len(steps) - 1)


def animate(recording: Recording, out: Path, fps: float = 20.0, speed: float = 1.0,
            progress: Callable[[int, int], None] | None = None, view: str = 'xz') -> Path:
    """Write the animation of `recording` to `out` (.gif or .mp4) seen in `view` (VIEWS); `progress(frame,
    frames)` is called as each frame is drawn (matplotlib's progress_callback)."""
    if out.suffix not in WRITERS:
        raise ParameterError(f'--out: {out.name} must end in {" or ".join(WRITERS)}')
    if out.suffix == '.mp4' and not shutil.which('ffmpeg'):
        raise ParameterError('--out: an .mp4 needs ffmpeg on the PATH, which this machine lacks; write a .gif')
    if not 1.0 <= fps <= 60.0:
        raise ParameterError(f'--fps: {fps:g} is outside the allowed range [1, 60]')
    if not 0.01 <= speed <= 100.0:
        raise ParameterError(f'--speed: {speed:g} is outside the allowed range [0.01, 100]')
    if view not in VIEWS:
        raise ParameterError(f"--view: {quoted(view)} is not one of {', '.join(VIEWS)}")
    if recording.run_info is None:
        raise ParameterError(f'{recording.path}: the bag has no run info, so its plant is unknown')
    scenario = recording.run_info.scenario
    model, radius = drawn_model(scenario.plant), scenario.wind.cylinder_radius
    axes = world_indices(model.dimensions.task)
    horizontal, vertical = VIEWS[view]
    if not {horizontal, vertical} <= set(axes):
        raise ParameterError(f'--view: {view}: the {scenario.plant.model} model moves in '
                             f"{'-'.join(model.dimensions.task)} only; its view is "
                             f"{''.join(model.dimensions.task[:1] + model.dimensions.task[-1:])}")
    seen = [horizontal, vertical]
    state, reference = recording.topics[STATE.name], recording.topics[EE_REFERENCE.name]
    force = in_space(recording.topics[DISTURBANCE.name]['ee_force'], axes)[:, seen]
    ee = in_space(state['ee_position'], axes)[:, seen]
    path = in_space(reference['position'], axes)[:, seen]
    frames = _frames(recording, fps, speed)
    placed = world_placements(model.frames(state['base_pose'][frames], state['q'][frames]))
    drawn = model.arm_frames()
    points = np.stack([placed[name][0] for name in drawn], axis=1)[:, :, seen]     # (frames, joints, 2)
    centre, body = placed[drawn[0]]
    # The base's diameters along its x and y axes, projected: (frames, 2 ends, 2) each.
    diameters = [np.stack([centre - radius * body[:, :, k], centre + radius * body[:, :, k]], axis=1)[:, :, seen]
                 for k in (0, 1)]

    fig, ax = plt.subplots(figsize=(5.0, 4.4))
    ax.plot(path[:, 0], path[:, 1], color='tab:cyan', lw=2.5, label='desired path')
    trace, = ax.plot([], [], color='tab:blue', lw=1.0, label='end-effector')
    base, = ax.plot([], [], color='0.2', lw=4, solid_capstyle='butt', label='base')
    across, = ax.plot([], [], color='0.5', lw=4, solid_capstyle='butt')
    arm, = ax.plot([], [], '-o', color='tab:orange', lw=2, ms=3, label='arm')
    arrow = ax.annotate('', xy=(0, 0), xytext=(0, 0), arrowprops={'arrowstyle': '->', 'color': 'tab:red', 'lw': 2})
    clock = ax.text(0.02, 0.96, '', transform=ax.transAxes, va='top')
    everything = np.vstack([points.reshape(-1, 2), path, ee])
    low, high = everything.min(axis=0) - radius, everything.max(axis=0) + radius
    ax.set_xlim(low[0], high[0])
    ax.set_ylim(low[1], high[1])
    ax.set_aspect('equal')
    ax.set_xlabel(f'{SPACE[horizontal]} [m]')
    ax.set_ylabel(f'{SPACE[vertical]} [m]')
    title = f'{scenario.name}: {scenario.clik.algorithm} CLIK'
    ax.set_title(title if view == 'xz' else f'{title}, {VIEW_NAMES[view]}')
    ax.legend(loc='lower right', fontsize=7)

    def draw(frame: int) -> list[Artist]:
        k = frames[frame]
        for line, diameter in zip((base, across), diameters, strict=True):
            line.set_data(diameter[frame, :, 0], diameter[frame, :, 1])
        arm.set_data(points[frame, :, 0], points[frame, :, 1])
        trace.set_data(ee[:k + 1, 0], ee[:k + 1, 1])
        tip = ee[k]
        arrow.xy, arrow.xyann = tip + FORCE_SCALE * force[k], tip
        arrow.set_visible(bool(np.any(force[k])))
        clock.set_text(f't = {state["step"][k] * recording.dt:.2f} s')
        return [base, across, arm, trace, arrow, clock]

    animation = FuncAnimation(fig, draw, frames=len(frames), blit=False)
    animation.save(out, writer=WRITERS[out.suffix](fps=fps), dpi=80, progress_callback=progress)
    plt.close(fig)
    return out
