"""`uam controllers`: every CLIK algorithm and variant in one table (uam_bringup.campaign.controllers)."""

from __future__ import annotations

import argparse
from pathlib import Path

from uam_sim.params import ParameterError


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument('--realizations', type=int, default=10, help='wind and noise draws of the circle (default 10)')
    parser.add_argument('--workers', type=int, help='worker processes (default: one per core)')
    parser.add_argument('--scheduler', metavar='ADDRESS', help='an existing Dask scheduler')
    parser.add_argument('--markdown', metavar='FILE', help='write the table into FILE '
                        '(between its controllers:table markers)')


def command(args: argparse.Namespace) -> int:
    """Every CLIK algorithm and variant on the paper's circle and impulse, one table (campaigns on
    Dask, resumable; docs/controllers.md)."""
    from uam_bringup.campaign.controllers import run_controllers
    if not 1 <= args.realizations <= 10_000:
        raise ParameterError(f'--realizations: expected 1 to 10000, got {args.realizations}')
    return run_controllers(args.realizations, args.workers, args.scheduler,
                           Path(args.markdown) if args.markdown else None)
