"""`uam animate BAG`: the run projected on a plane of the world (matplotlib; a GIF with Pillow,
an MP4 with ffmpeg): the x-z side view by default, the x-y top view, the y-z view, or a 3D view
(matplotlib's mplot3d, equal scales on the three axes) (`view`). Drawn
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
from typing import Any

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
VIEWS = {'xz': (0, 2), 'xy': (0, 1), 'yz': (1, 2), '3d': (0, 1, 2)}   # the world axes each view shows
VIEW_NAMES = {'xz': 'x-z side view', 'xy': 'x-y top view', 'yz': 'y-z front view', '3d': '3D view'}


def _frames(recording: Recording, fps: float, speed: float) -> np.ndarray:
    """The indices of the states shown, one per frame."""
    steps = recording.topics[STATE.name]['step']
    times = steps * recording.dt
    shown = np.arange(times[0], times[-1] + 1e-12, speed / fps)
    return np.searchsorted(times, shown).clip(0, len(steps) - 1)


def _check_options(out: Path, fps: float, speed: float, view: str) -> None:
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


def _frame_axes(ax: Any, seen: list[int], everything: np.ndarray, radius: float) -> None:
    """The limits (the drawn points and the base's radius about them; a cube in 3D, so that the lengths
    are true), equal scales and the axes' labels."""
    low, high = everything.min(axis=0) - radius, everything.max(axis=0) + radius
    if len(seen) == 3:
        middle, half = (low + high) / 2, (high - low).max() / 2
        low, high = middle - half, middle + half
        ax.set_box_aspect((1.0, 1.0, 1.0))
    else:
        ax.set_aspect('equal')
    for i, axis in enumerate(seen):
        getattr(ax, ('set_xlim', 'set_ylim', 'set_zlim')[i])(low[i], high[i])
        getattr(ax, ('set_xlabel', 'set_ylabel', 'set_zlabel')[i])(f'{SPACE[axis]} [m]')


def animate(recording: Recording, out: Path, fps: float = 20.0, speed: float = 1.0,
            progress: Callable[[int, int], None] | None = None, view: str = 'xz') -> Path:
    """Write the animation of `recording` to `out` (.gif or .mp4) seen in `view` (VIEWS); `progress(frame,
    frames)` is called as each frame is drawn (matplotlib's progress_callback)."""
    _check_options(out, fps, speed, view)
    if recording.run_info is None:
        raise ParameterError(f'{recording.path}: the bag has no run info, so its plant is unknown')
    scenario = recording.run_info.scenario
    model, radius = drawn_model(scenario.plant), scenario.wind.cylinder_radius
    axes = world_indices(model.dimensions.task)
    seen = list(VIEWS[view])
    if not set(seen) <= set(axes):
        raise ParameterError(f'--view: {view}: the {scenario.plant.model} model moves in '
                             f"{'-'.join(model.dimensions.task)} only; its view is "
                             f"{''.join(model.dimensions.task[:1] + model.dimensions.task[-1:])}")
    state, reference = recording.topics[STATE.name], recording.topics[EE_REFERENCE.name]
    force = in_space(recording.topics[DISTURBANCE.name]['ee_force'], axes)[:, seen]
    ee = in_space(state['ee_position'], axes)[:, seen]
    path = in_space(reference['position'], axes)[:, seen]
    frames = _frames(recording, fps, speed)
    placed = world_placements(model.frames(state['base_pose'][frames], state['q'][frames]))
    drawn = model.arm_frames()
    points = np.stack([placed[name][0] for name in drawn], axis=1)[:, :, seen]     # (frames, joints, shown)
    centre, body = placed[drawn[0]]
    # The base's diameters along its x and y axes, projected: (frames, 2 ends, shown) each.
    diameters = [np.stack([centre - radius * body[:, :, k], centre + radius * body[:, :, k]], axis=1)[:, :, seen]
                 for k in (0, 1)]

    solid = len(seen) == 3
    fig = plt.figure(figsize=(5.0, 4.4))
    ax: Any = fig.add_subplot(projection='3d') if solid else fig.add_subplot()
    ax.plot(*path.T, color='tab:cyan', lw=2.5, label='desired path')
    trace, = ax.plot(*np.zeros((len(seen), 0)), color='tab:blue', lw=1.0, label='end-effector')
    base, = ax.plot(*np.zeros((len(seen), 0)), color='0.2', lw=4, solid_capstyle='butt', label='base')
    across, = ax.plot(*np.zeros((len(seen), 0)), color='0.5', lw=4, solid_capstyle='butt')
    arm, = ax.plot(*np.zeros((len(seen), 0)), '-o', color='tab:orange', lw=2, ms=3, label='arm')
    if solid:      # a 3D axes has no annotation arrows: the force is a red segment from the end-effector
        pushed, = ax.plot(*np.zeros((3, 0)), color='tab:red', lw=2)
        clock = ax.text2D(0.02, 0.96, '', transform=ax.transAxes, va='top')
    else:
        arrow = ax.annotate('', xy=(0, 0), xytext=(0, 0), arrowprops={'arrowstyle': '->', 'color': 'tab:red', 'lw': 2})
        clock = ax.text(0.02, 0.96, '', transform=ax.transAxes, va='top')
    _frame_axes(ax, seen, np.vstack([points.reshape(-1, len(seen)), path, ee]), radius)
    title = f'{scenario.name}: {scenario.clik.algorithm} CLIK'
    ax.set_title(title if view == 'xz' else f'{title}, {VIEW_NAMES[view]}')
    ax.legend(loc='upper right' if solid else 'lower right', fontsize=7)

    def put(line: Any, xyz: np.ndarray) -> None:
        """Points (k, shown) on a line of the 2D or the 3D axes."""
        if solid:
            line.set_data_3d(xyz[:, 0], xyz[:, 1], xyz[:, 2])
        else:
            line.set_data(xyz[:, 0], xyz[:, 1])

    def draw(frame: int) -> list[Artist]:
        k = frames[frame]
        for line, diameter in zip((base, across), diameters, strict=True):
            put(line, diameter[frame])
        put(arm, points[frame])
        put(trace, ee[:k + 1])
        tip, pushing = ee[k], bool(np.any(force[k]))
        if solid:
            put(pushed, np.array([tip, tip + FORCE_SCALE * force[k]]))
            pushed.set_visible(pushing)
            shown = pushed
        else:
            arrow.xy, arrow.xyann = tip + FORCE_SCALE * force[k], tip
            arrow.set_visible(pushing)
            shown = arrow
        clock.set_text(f't = {state["step"][k] * recording.dt:.2f} s')
        return [base, across, arm, trace, shown, clock]

    animation = FuncAnimation(fig, draw, frames=len(frames), blit=False)
    animation.save(out, writer=WRITERS[out.suffix](fps=fps), dpi=80, progress_callback=progress)
    plt.close(fig)
    return out
