"""`uam params SCENARIO --out DIR`: every node's parameter file for a graph started by hand."""

from __future__ import annotations

import argparse
from pathlib import Path

from uam_bringup.configuration.paths import repository_root, scenario_path
from uam_sim.params import ParameterError


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument('scenario', help='a name from config/scenarios or a path to a .yaml')
    parser.add_argument('--set', action='append', default=[], metavar='KEY=VALUE',
                        help='override a scenario value, e.g. --set clik.kp=50 (repeatable)')
    parser.add_argument('--seed', type=int, help="the scenario's seed (wind, noise, model error)")
    parser.add_argument('--out', required=True, help='the folder to create for the files')
    parser.add_argument('--bag', help='the bag the recorder writes (default: bags/<run>)')


def command(args: argparse.Namespace) -> int:
    """Write `<node>.params.yaml` for every node of the graph, as `uam run` hands them to its nodes (the
    recorder's with the run info, so its bag is scored as a `uam run` bag), and print how to start them."""
    from uam_bringup.configuration.scenario import default_bag, load_scenario
    from uam_bringup.running.node_parameters import write_parameter_files
    from uam_sim.graph import NODES, PLANT
    scenario = load_scenario(scenario_path(args.scenario), args.set, args.seed)
    out = Path(args.out)
    try:
        out.mkdir(parents=True)
    except FileExistsError:
        raise ParameterError(f'--out: {out} exists already') from None
    except OSError as error:
        raise ParameterError(f'--out: cannot create {out} ({error.strerror})') from None
    bag = Path(args.bag) if args.bag else default_bag(scenario)
    files = write_parameter_files(out, scenario, bag, repository_root())
    print(f'uam params: {scenario.name}, seed {scenario.seed}, the bag {bag}; start each node with its file, '
          'the plant last:')
    for node, path in sorted(files.items(), key=lambda item: item[0] == PLANT.name):
        print(f'  ros2 run {NODES[node].package} {node} --ros-args --params-file {path}')
    return 0
