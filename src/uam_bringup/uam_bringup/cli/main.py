"""`uam`: the project's command line, for machines with or without the ROS 2 CLI."""

from __future__ import annotations

import argparse
import signal
import sys
from collections.abc import Callable
from types import ModuleType

from uam_bringup.cli import (
    animate,
    campaign,
    compare,
    controllers,
    export,
    layout,
    params,
    reproduce,
    run,
    scenarios,
    score,
    smoke,
    urdf,
)
from uam_bringup.configuration.paths import use_installed_fastdds_profile
from uam_sim.params import ParameterError

# Each subcommand is a module with `add_arguments(parser)` and `command(args) -> exit code`
# (its docstring is the subcommand's help), listed in the order `uam --help` shows them.
COMMANDS: dict[str, ModuleType] = {
    'smoke': smoke, 'scenarios': scenarios, 'run': run, 'params': params, 'urdf': urdf, 'reproduce': reproduce,
    'score': score,
    'compare': compare, 'campaign': campaign, 'export': export, 'layout': layout, 'animate': animate,
    'controllers': controllers}


def parser() -> argparse.ArgumentParser:
    """The `uam` parser, a subparser per module of COMMANDS."""
    uam = argparse.ArgumentParser(prog='uam', description=__doc__)
    commands = uam.add_subparsers(dest='command', required=True)
    for name, module in COMMANDS.items():
        sub = commands.add_parser(name, help=module.command.__doc__)
        module.add_arguments(sub)
        sub.set_defaults(func=module.command)
    return uam


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    use_installed_fastdds_profile()
    command: Callable[[argparse.Namespace], int] = args.func
    try:
        return command(args)
    except ParameterError as error:
        print(f'uam: {error}', file=sys.stderr)
        return 2
    except KeyboardInterrupt as stop:   # Ctrl-C, or SIGTERM/SIGHUP to a graph run (launcher.Stopped)
        number = getattr(stop, 'signal_number', signal.SIGINT)
        print(f'uam: stopped by {signal.Signals(number).name}; every process it started has ended',
              file=sys.stderr)
        return 128 + number

