"""`uam smoke`: the smallest graph (uam_bringup.running.smoke)."""

from __future__ import annotations

import argparse

from uam_bringup.running.smoke import MESSAGES


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument('--messages', type=int, default=MESSAGES)
    parser.add_argument('--timeout', type=float, default=60.0, help='seconds')


def command(args: argparse.Namespace) -> int:
    """Two node processes exchange state messages in a domain of their own."""
    from uam_bringup.running.smoke import smoke
    return smoke(args.messages, args.timeout)
