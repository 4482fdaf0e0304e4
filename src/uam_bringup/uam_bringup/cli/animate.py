"""`uam animate BAG`: a recorded run animated (uam_bringup.export.animation)."""

from __future__ import annotations

import argparse
from pathlib import Path

from uam_sim.params import ParameterError


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument('bag', help='a recorded run (a rosbag2 directory)')
    parser.add_argument('--out', help='FILE.gif or FILE.mp4 (default: BAG.gif beside it)')
    parser.add_argument('--fps', type=float, default=20.0, help='frames per second (default 20)')
    parser.add_argument('--speed', type=float, default=1.0, help='simulated seconds per second (default 1)')
    parser.add_argument('--view', default='xz',
                        help='the view drawn: xz the side view (default), xy the top view, yz the front view, 3d '
                             'a 3D view (xy, yz and 3d: a spatial run; the planar model has xz only)')


def command(args: argparse.Namespace) -> int:
    """The run projected on a world plane (--view) as a GIF or MP4: base, arm, desired path,
    end-effector trace, the impulse's force."""
    from uam_bringup.analysis.bag_reader import BagError, read_intact
    from uam_bringup.export.animation import animate as write_animation
    from uam_bringup.running.progress_bar import FrameCallback
    bag = Path(args.bag)
    out = Path(args.out) if args.out else bag.with_name(f'{bag.name}.gif')
    try:
        recording = read_intact(bag)
    except BagError as error:
        raise ParameterError(str(error)) from None
    progress = FrameCallback('uam animate', 'frame')
    try:
        write_animation(recording, out, args.fps, args.speed, progress, args.view)
    finally:
        progress.close()
    print(f'wrote {out}')
    return 0
