"""`uam run SCENARIO`: a scenario through the node graph (or in one process), recorded to a bag
and scored."""

from __future__ import annotations

import argparse
import os
import socket
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING

from uam_bringup.cli import scenarios
from uam_bringup.cli.score import score_summary
from uam_bringup.configuration.paths import logs_of, repository_root, scenario_path
from uam_clik.params import ALGORITHMS
from uam_sim.params import COMMAND_TIMEOUT_RANGE, ParameterError, check_number
from uam_sim.termination import ExitStatus, RunEnd

if TYPE_CHECKING:
    from uam_bringup.configuration.scenario import Scenario


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument('scenario', nargs='?', help='a name from config/scenarios or a path to a .yaml')
    parser.add_argument('--list', action='store_true', help='list the scenarios')
    parser.add_argument('--algorithm', choices=ALGORITHMS)
    parser.add_argument('--set', action='append', default=[], metavar='KEY=VALUE',
                        help='override a scenario value, e.g. --set clik.kp=50 (repeatable)')
    parser.add_argument('--seed', type=int)
    parser.add_argument('--standard', action='store_true',
                        help='also publish and record joint_states, end-effector poses, true error, wrench '
                        '(docs/viewing.md)')
    parser.add_argument('--process-per-node', action='store_true',
                        help='every node in a process of its own, as `ros2 run` starts them (default: the '
                        'plant, sensor, PID and CLIK share one; docs/architecture.md)')
    parser.add_argument('--live', type=int, nargs='?', const=8765, metavar='PORT',
                        help='serve the run to Foxglove on ws://127.0.0.1:PORT while it goes (default 8765)')
    parser.add_argument('--replay', metavar='BAG', help='run again the run recorded in BAG (its scenario, seed '
                        'and every impulse, live ones included)')
    parser.add_argument('--in-process', action='store_true',
                        help='run in this process, without the ROS graph; writes the same bag')
    parser.add_argument('--out', help='bag directory to create (default: bags/<run>)')
    parser.add_argument('--command-timeout', type=float, default=10.0,
                        help='seconds the plant waits for a step\'s commands before failing')


def command(args: argparse.Namespace) -> int:
    """Run a scenario through the node graph (or in one process), record it to a bag, and print its score."""
    if args.list:
        return scenarios.command(args)
    from uam_bringup.configuration.scenario import default_bag
    scenario = _scenario(args)
    bag = Path(args.out) if args.out else default_bag(scenario)
    _check_options(args)
    _check_out(bag)
    print(f'uam run: {scenario.name} ({scenario.description}), {scenario.duration:g} s, seed {scenario.seed}')
    if args.in_process:
        return run_in_process(scenario, bag)
    if args.live:
        from uam_sim.recording.live import address
        print(f'uam run: live view for Foxglove on {address(args.live)} (Open connection -> Foxglove WebSocket; '
              'served once the graph is up)', file=sys.stderr, flush=True)
    from uam_bringup.running.launcher import run_graph
    result = run_graph(scenario, bag, logs_of(bag), repository_root(),
                       progress=lambda line: print(f'  {line}', flush=True), command_timeout_s=args.command_timeout,
                       live_port=args.live or 0, standard=args.standard, process_per_node=args.process_per_node)
    print(f'uam run: bag {result.bag} (real-time factor {result.real_time_factor:.2f} while stepping; '
          f'{result.wall_time:.1f} s wall, of which start-up {result.startup_time:.1f} s)')
    if result.end.status is ExitStatus.FAILED:
        print(f'uam run: FAILED: {result.reason}', file=sys.stderr)
        return result.end.status.exit_code
    return _report_end(result.bag, result.end)


def _scenario(args: argparse.Namespace) -> Scenario:
    """The scenario the options name: a recorded run's (--replay), or a scenario file's with
    --set, --seed and --algorithm."""
    if args.replay:
        if args.scenario or args.set or args.seed is not None or args.algorithm:
            raise ParameterError('--replay: the bag gives the whole run; no SCENARIO, --set, --seed or --algorithm')
        from uam_bringup.running.replay import replayed
        return replayed(args.replay)
    if not args.scenario:
        raise ParameterError('SCENARIO: name a scenario (uam run --list shows them)')
    from uam_bringup.configuration.scenario import load_scenario
    overrides = list(args.set) + ([f'clik.algorithm={args.algorithm}'] if args.algorithm else [])
    return load_scenario(scenario_path(args.scenario), overrides, args.seed)


def _check_options(args: argparse.Namespace) -> None:
    """The options that need a graph run, or a value in range."""
    check_number('--command-timeout', args.command_timeout, *COMMAND_TIMEOUT_RANGE)
    if args.live is not None:
        _check_live_port(args.live, args.in_process)
    if args.process_per_node and args.in_process:
        raise ParameterError('--process-per-node: an in-process run has no node processes')
    if args.standard and args.in_process:
        raise ParameterError('--standard: the standard topics are published by a node of the graph; for an '
                             'in-process run, uam export BAG writes them')


def _report_end(bag: Path, end: RunEnd) -> int:
    """The score of a run the simulation ended, and one line on how it ended where it failed;
    the exit code of its status (uam_sim.termination)."""
    print(score_summary(bag))
    if end.status.failed:
        print(f'uam run: {end.line()}', file=sys.stderr)
    return end.status.exit_code


def _check_live_port(port: int, in_process: bool) -> None:
    """--live: a port in range that nothing on this host listens on, for a graph run."""
    if in_process or not 1 <= port <= 65535:
        raise ParameterError('--live: a port in [1, 65535], for a run through the graph (not --in-process)')
    with socket.socket() as probe:
        try:
            probe.bind(('127.0.0.1', port))
        except OSError as error:
            raise ParameterError(f'--live: port {port} on 127.0.0.1 is taken ({error.strerror}); '
                                 'give another, e.g. --live 8766') from None


def _check_out(bag: Path) -> None:
    """The bag and its logs folder are new, and their folder can be made and written to."""
    for path in (bag, logs_of(bag)):
        if path.exists():
            raise ParameterError(f'--out: {path} exists already; a run never writes over another')
    try:
        bag.parent.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise ParameterError(f'--out: cannot create {bag.parent} ({error.strerror or error})') from None
    if not os.access(bag.parent, os.W_OK | os.X_OK):
        raise ParameterError(f'--out: {bag.parent} is not writable')


def run_in_process(scenario: Scenario, bag: Path) -> int:
    """The scenario in this process: the bag a graph run records (same topics, same messages), and its score."""
    from uam_bringup.configuration.run_info import RunInfo, git_revision
    from uam_bringup.export.bag import write_bag
    from uam_bringup.running.run_progress import steps_shown
    from uam_bringup.running.runner import run_scenario
    start = time.perf_counter()
    with steps_shown(scenario.steps, label='uam run') as on_step:
        record = run_scenario(scenario, on_step=on_step)
    stepped = time.perf_counter() - start
    write_bag(bag, record.topics, RunInfo(scenario, git_revision(repository_root())))
    print(f'uam run: bag {bag} (in-process: {stepped:.2f} s for {scenario.duration:g} s simulated, '
          f'{time.perf_counter() - start:.2f} s with the bag)')
    return _report_end(bag, record.verdict.end)
