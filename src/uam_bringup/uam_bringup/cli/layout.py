"""`uam layout [--model M]`: the Foxglove layout."""

from __future__ import annotations

import argparse


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument('--model', default='planar',
                        help='the plant model whose runs it shows: planar (default, config/foxglove/uam.json) or '
                             'spatial (config/foxglove/uam_spatial.json)')


def command(args: argparse.Namespace) -> int:
    """The Foxglove layout for our bags and live runs of a model (config/foxglove/; docs/viewing.md)."""
    from uam_bringup.export.foxglove_layout import layout_json
    print(layout_json(args.model), end='')
    return 0
