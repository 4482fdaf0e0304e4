"""`uam urdf SCENARIO`: the plant of a scenario as a URDF."""

from __future__ import annotations

import argparse
import sys

from uam_bringup.configuration.paths import scenario_path


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument('scenario', nargs='?', default='fig12_acc',
                        help='a name from config/scenarios or a path to a .yaml (default fig12_acc)')
    parser.add_argument('--set', action='append', default=[], metavar='KEY=VALUE',
                        help='override a scenario value, e.g. --set plant.uav.mass=5 (repeatable)')


def command(args: argparse.Namespace) -> int:
    """Print the URDF of a scenario's plant (its model's `description`), as the plant publishes it."""
    from uam_bringup.configuration.scenario import load_scenario
    from uam_sim.models.registry import make_model
    scenario = load_scenario(scenario_path(args.scenario), args.set)
    sys.stdout.write(make_model(scenario.plant).description(scenario.wind))
    return 0
