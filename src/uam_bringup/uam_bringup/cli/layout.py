"""`uam layout`: the Foxglove layout."""

from __future__ import annotations

import argparse


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """No options."""


def command(_: argparse.Namespace) -> int:
    """The Foxglove layout for our bags and live runs (config/foxglove/uam.json; docs/viewing.md)."""
    from uam_bringup.export.foxglove_layout import layout_json
    print(layout_json(), end='')
    return 0
