"""`uam export BAG`: a recorded run for other tools (uam_bringup.export)."""

from __future__ import annotations

import argparse
from pathlib import Path

from uam_sim.params import ParameterError


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument('bag', help='a recorded run (a rosbag2 directory)')
    parser.add_argument('--out', help='the new bag directory (default: BAG_standard beside it)')
    parser.add_argument('--tf-rate', type=float, default=100.0, metavar='HZ', help='rate of /tf (default 100)')
    parser.add_argument('--mat', metavar='FILE.mat', help='write the recorded topics as a MATLAB file instead '
                        '(scipy.io.savemat: a struct per topic, run_info as text)')


def command(args: argparse.Namespace) -> int:
    """A recorded run with standard ROS 2 messages beside its own (joint_states, end-effector poses
    and wrench, /tf, robot_description), for evo, Foxglove and RViz (docs/viewing.md); or, with
    --mat, its recorded topics as a MATLAB file."""
    from uam_bringup.analysis.bag_reader import BagError
    bag = Path(args.bag)
    try:
        if args.mat:
            out = _export_mat(bag, Path(args.mat), args)
        else:
            from uam_bringup.export.standard import export as export_bag
            out = Path(args.out) if args.out else bag.with_name(f'{bag.name}_standard')
            export_bag(bag, out, args.tf_rate, shown=True)
    except BagError as error:
        raise ParameterError(str(error)) from None
    print(f'wrote {out}')
    return 0


def _export_mat(bag: Path, out: Path, args: argparse.Namespace) -> Path:
    """`uam export BAG --mat FILE`: the run's topics as MATLAB structs (uam_bringup/export/mat.py)."""
    from uam_bringup.analysis.bag_reader import read_intact
    from uam_bringup.export.mat import write_mat
    if args.out:
        raise ParameterError('--out: with --mat, FILE names what is written; no bag is')
    return write_mat(read_intact(bag), out)
