"""`uam scenarios` (and `uam run --list`): the scenarios there are."""

from __future__ import annotations

import argparse

from uam_bringup.configuration.paths import scenario_dir


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """No options."""


def command(_: argparse.Namespace) -> int:
    """The scenarios in config/scenarios (or the installed copy, uam_bringup.configuration.paths)
    with their descriptions."""
    from uam_bringup.configuration.scenario import load_scenario
    for path in sorted(scenario_dir().glob('*.yaml')):
        print(f'{path.stem:20s} {load_scenario(path).description}')
    return 0
