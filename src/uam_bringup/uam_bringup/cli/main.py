"""`uam`: the project's command line, for machines with or without the ROS 2 CLI."""

from __future__ import annotations

import argparse
import dataclasses
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING

from uam_bringup.paths import default_bag, repository_root, scenario_dir, scenario_path, use_installed_fastdds_profile
from uam_clik.algorithms import ALGORITHMS
from uam_sim.params import ParameterError, check_number
from uam_sim.termination import ExitStatus, RunEnd

if TYPE_CHECKING:
    from uam_bringup.scenario import Scenario
    from uam_bringup.scoring.bag_reader import Recording
    from uam_bringup.scoring.score import Score

SMOKE_MESSAGES = 200


def smoke(args: argparse.Namespace) -> int:
    """Two node processes exchange state messages in a domain of their own."""
    from uam_bringup.domain_id import reserved_domain_id
    from uam_bringup.executables import find_executable
    with reserved_domain_id() as reservation:
        domain_id = reservation.domain_id
        env = dict(os.environ, ROS_DOMAIN_ID=str(domain_id))
        env.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
        print(f'uam smoke: ROS_DOMAIN_ID={domain_id}, discovery {env["ROS_AUTOMATIC_DISCOVERY_RANGE"]}')
        listener = subprocess.Popen(
            [find_executable('uam_clik', 'state_listener'), '--ros-args',
             '-p', f'expected:={args.messages}', '-p', f'timeout_s:={args.timeout}'], env=env)
        talker = subprocess.Popen(
            [find_executable('uam_sim', 'state_talker'), '--ros-args',
             '-p', f'count:={args.messages}', '-p', 'rate_hz:=1000.0'], env=env)
        try:
            code = listener.wait(timeout=args.timeout + 30)
        finally:
            for process in (listener, talker):
                if process.poll() is None:
                    process.terminate()
                    process.wait(timeout=10)
    print('uam smoke: ' + ('ok' if code == 0 else f'FAILED (state_listener exit {code})'))
    return code


def list_scenarios(_: argparse.Namespace) -> int:
    """The scenarios in config/scenarios (or the installed copy, uam_bringup.paths) with their descriptions."""
    from uam_bringup.scenario import load_scenario
    for path in sorted(scenario_dir().glob('*.yaml')):
        print(f'{path.stem:20s} {load_scenario(path).description}')
    return 0


def run(args: argparse.Namespace) -> int:
    """Run a scenario through the node graph (or in one process), record it to a bag, and print its score."""
    if args.list:
        return list_scenarios(args)
    if args.replay:
        scenario = replayed(args)
    elif not args.scenario:
        raise ParameterError('SCENARIO: name a scenario (uam run --list shows them)')
    else:
        from uam_bringup.scenario import load_scenario
        overrides = list(args.set) + ([f'clik.algorithm={args.algorithm}'] if args.algorithm else [])
        scenario = load_scenario(scenario_path(args.scenario), overrides, args.seed)
    bag = Path(args.out) if args.out else default_bag(scenario)
    check_number('--command-timeout', args.command_timeout, 0.01, 3600.0)
    if args.live is not None:
        _check_live_port(args.live, args.in_process)
    if args.process_per_node and args.in_process:
        raise ParameterError('--process-per-node: an in-process run has no node processes')
    if args.standard and args.in_process:
        raise ParameterError('--standard: the standard topics are published by a node of the graph; for an '
                             'in-process run, uam export BAG writes them')
    _check_out(bag)
    print(f'uam run: {scenario.name} ({scenario.description}), {scenario.duration:g} s, seed {scenario.seed}')
    if args.in_process:
        return run_in_process(scenario, bag)
    from uam_bringup.launcher import run_graph
    result = run_graph(scenario, bag, logs_of(bag), repository_root(),
                       progress=lambda line: print(f'  {line}', flush=True), command_timeout_s=args.command_timeout,
                       live_port=args.live or 0, standard=args.standard, process_per_node=args.process_per_node)
    print(f'uam run: bag {result.bag} (real-time factor {result.real_time_factor:.2f} while stepping; '
          f'{result.wall_time:.1f} s wall, of which start-up {result.startup_time:.1f} s)')
    if result.end.status is ExitStatus.FAILED:
        print(f'uam run: FAILED: {result.reason}', file=sys.stderr)
        return result.end.status.exit_code
    return _report_end(result.bag, result.end)


def _report_end(bag: Path, end: RunEnd) -> int:
    """The score of a run the simulation ended, and one line on how it ended where it failed;
    the exit code of its status (uam_sim.termination)."""
    print(score_summary(bag))
    if end.status.failed:
        print(f'uam run: {end.line()}', file=sys.stderr)
    return end.status.exit_code


def replayed(args: argparse.Namespace) -> Scenario:
    """The scenario of a recorded run, with every impulse it had, live ones included: the bag alone
    gives the run again, to the last bit."""
    from uam_bringup.scoring.bag_reader import BagError, read_recording
    if args.scenario or args.set or args.seed is not None or args.algorithm:
        raise ParameterError('--replay: the bag gives the whole run; no SCENARIO, --set, --seed or --algorithm')
    try:
        recording = read_recording(args.replay)
    except BagError as error:
        raise ParameterError(f'--replay: {error}') from None
    if recording.run_info is None:
        raise ParameterError(f'--replay: {args.replay} has no run info to replay')
    return dataclasses.replace(recording.run_info.scenario, impulses=recording.impulses)


def logs_of(bag: Path) -> Path:
    """Where a graph run keeps its node logs and parameter files: beside its bag."""
    return bag.with_name(bag.name + '.logs')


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
    from uam_bringup.run_info import RunInfo, git_revision
    from uam_bringup.run_progress import steps_shown
    from uam_bringup.runner import run_scenario
    from uam_bringup.scoring.bag_export import write_bag
    start = time.perf_counter()
    with steps_shown(scenario.steps, label='uam run') as on_step:
        record = run_scenario(scenario, on_step=on_step)
    stepped = time.perf_counter() - start
    write_bag(bag, record.topics, RunInfo(scenario, git_revision(repository_root())))
    print(f'uam run: bag {bag} (in-process: {stepped:.2f} s for {scenario.duration:g} s simulated, '
          f'{time.perf_counter() - start:.2f} s with the bag)')
    return _report_end(bag, record.verdict.end)


def print_urdf(args: argparse.Namespace) -> int:
    """Print the URDF of a scenario's plant (uam_sim.models.planar.urdf), as the plant publishes it."""
    from uam_bringup.scenario import load_scenario
    from uam_sim.models.planar.urdf import urdf
    scenario = load_scenario(scenario_path(args.scenario), args.set)
    sys.stdout.write(urdf(scenario.plant, scenario.wind))
    return 0


def score_summary(bag: Path) -> str:
    """The score table of a recorded run (what `uam score BAG` prints)."""
    from uam_bringup.scoring.bag_reader import read_recording
    from uam_bringup.scoring.score import score_recording
    from uam_bringup.scoring.tables import score_table
    return score_table(score_recording(read_recording(bag)))


def score(args: argparse.Namespace) -> int:
    """Score recorded runs offline (no ROS needed): tables, JSON, CSV, figures."""
    import json

    from uam_bringup.scoring.bag_reader import BagError, read_recording
    from uam_bringup.scoring.score import score_recording
    from uam_bringup.scoring.tables import comparison_table, score_table, scores_csv
    check_number('--threshold', args.threshold, 0.0, 1e4, low_open=True)
    check_number('--band', args.band, 0.0, 1e4, low_open=True)
    recordings, scores, failed = [], [], False
    for bag in args.bags:
        try:
            recording = read_recording(bag)
            result = score_recording(recording, args.threshold * 1e-3, args.band * 1e-3)
        except BagError as error:
            print(f'uam score: {error}', file=sys.stderr)
            failed = True
            continue
        except Exception as error:  # a damaged bag must end in one line, never a traceback
            print(f'uam score: {bag}: cannot be scored ({type(error).__name__}: {error})', file=sys.stderr)
            failed = True
            continue
        recordings.append(recording)
        scores.append(result)
        print(score_table(result))
    if len(scores) > 1:
        print(comparison_table(scores, args.phase))
    if args.json and scores:
        _write(args.json, json.dumps([s.to_dict() for s in scores], indent=2, allow_nan=True) + '\n')
    if args.csv and scores:
        _write(args.csv, scores_csv(scores))
    if args.plot and scores:
        from uam_bringup.scoring.figures import overlay_figure, run_figures
        out = Path(args.plot)
        out.mkdir(parents=True, exist_ok=True)
        for recording, result in zip(recordings, scores):
            run_figures(recording, result, out, args.log)
        if len(scores) > 1:
            overlay_figure(recordings, scores, out / 'comparison_error.png')
        print(f'figures in {out}')
    if failed:
        return 1
    return DAMAGED if any(s.status in ('partial', 'corrupt') for s in scores) else 0


def compare(args: argparse.Namespace) -> int:
    """Tabulate scores saved by `uam score --json` (one comparison table, like evo_res)."""
    import json

    from uam_bringup.scoring.score import Score
    from uam_bringup.scoring.tables import comparison_table, scores_csv
    scores = []
    for path in map(Path, args.results):
        try:
            # Only a regular file of sane size: a FIFO would block, /dev/zero would fill the memory.
            if not path.is_file():
                raise ValueError('not a regular file')
            if path.stat().st_size > MAX_SCORE_FILE:
                raise ValueError(f'larger than {MAX_SCORE_FILE // 2**20} MiB')
            items = json.loads(path.read_text())
            if not isinstance(items, list) or not all(isinstance(item, dict) for item in items):
                raise ValueError('expected the list of scores that uam score --json writes')
            scores += [Score.from_dict(item) for item in items]
        except (OSError, ValueError, KeyError, TypeError, AttributeError, RecursionError) as error:
            print(f'uam compare: {path}: not a saved score ({type(error).__name__}: {error})', file=sys.stderr)
            return 1
    if not scores:
        print('uam compare: no scores in ' + ', '.join(args.results), file=sys.stderr)
        return 1
    print(comparison_table(scores, args.phase))
    if args.csv:
        _write(args.csv, scores_csv(scores))
    return 0


DAMAGED = 3   # exit code of `uam score` when a bag was scored but is partial or corrupt (docs/scoring.md)
MAX_SCORE_FILE = 16 * 2**20   # [bytes] a saved score of a large comparison is a few hundred kB


def _write(target: str, text: str) -> None:
    if target == '-':
        sys.stdout.write(text)
    else:
        Path(target).write_text(text)


def reproduce(args: argparse.Namespace) -> int:
    """Run the eight paper scenarios (through the node graph unless --in-process), score them,
    and write the results table (docs/results.md; with --in-process bags/reproduce_<time>/results.md)
    and the figures beside it."""
    from uam_bringup.report import PAPER_SCENARIOS, results_markdown, write_section
    from uam_bringup.scenario import load_scenario
    from uam_bringup.scoring.score import score_recording
    scored = []
    bags = Path(args.bags) if args.bags else repository_root() / 'bags' / f'reproduce_{time.strftime("%Y%m%d-%H%M%S")}'
    out = Path(args.out) if args.out else reproduce_default_out(args.in_process, bags)
    figures = out.parent / 'figures'
    for i, name in enumerate(PAPER_SCENARIOS, 1):
        scenario = load_scenario(scenario_path(name))
        how = 'in-process' if args.in_process else 'node graph'
        print(f'[{i}/{len(PAPER_SCENARIOS)}] {name}: {scenario.duration:g} s simulated ({how})', flush=True)
        recording = _reproduced_in_process(scenario) if args.in_process else _reproduced_in_graph(scenario, bags)
        if recording is None:
            return 1
        score = score_recording(recording)
        _paper_figures(recording, score, figures)
        scored.append((scenario, score))
    source = ('in-process runner (`uam reproduce --in-process`), seed 1; figures in [figures/](figures/)'
              if args.in_process else
              f'the node graph with recording (`uam reproduce`), seed 1; bags in `{bags.name}/`, figures in '
              '[figures/](figures/)')
    table = results_markdown(scored, source)
    out.parent.mkdir(parents=True, exist_ok=True)
    write_section(out, 'results', table)
    print(table)
    print(f'wrote {out} and the figures in {figures}')
    return 0


def reproduce_default_out(in_process: bool, bags: Path) -> Path:
    """Where `uam reproduce` writes its table without --out: the tracked docs/results.md for the
    graph, whose runs it documents; for --in-process, beside the bags' folder, so that a quick
    run never overwrites the documented results."""
    return bags / 'results.md' if in_process else repository_root() / 'docs' / 'results.md'


def _reproduced_in_process(scenario: Scenario) -> Recording:
    from uam_bringup.runner import run_scenario
    return run_scenario(scenario).recording()


def _reproduced_in_graph(scenario: Scenario, bags: Path) -> Recording | None:
    """The scenario through the node graph, recorded into bags/NAME and read back; None (and a
    line on stderr) where the graph failed."""
    from uam_bringup.launcher import run_graph
    from uam_bringup.scoring.bag_reader import read_recording
    bag = bags / scenario.name
    run = run_graph(scenario, bag, logs_of(bag), repository_root(),
                    progress=lambda line: print(f'    {line}', flush=True))
    if not run.completed:
        print(f'uam reproduce: {scenario.name} failed: {run.reason}', file=sys.stderr)
        return None
    print(f'    real-time factor {run.real_time_factor:.2f}; bag {bag}', flush=True)
    return read_recording(bag)


def _paper_figures(recording: Recording, score: Score, figures: Path) -> None:
    """The two figures of a paper experiment, NAME_error.png and NAME_plane.png, into `figures`."""
    from uam_bringup.scoring.figures import error_figure, plane_figure
    figures.mkdir(parents=True, exist_ok=True)
    error_figure(recording, score, figures / f'{score.scenario}_error.png')
    plane_figure(recording, score, figures / f'{score.scenario}_plane.png')


def campaign(args: argparse.Namespace) -> int:
    """Run a campaign spec on Dask (`uam campaign SPEC.yaml`), or report on its results
    (`uam campaign report DIR`); docs/campaigns.md."""
    from uam_bringup.campaign.command import report_campaign, run_campaign
    if args.target == 'report':
        if not args.folder:
            raise ParameterError('uam campaign report DIR: name the results folder')
        return report_campaign(Path(args.folder), Path(args.markdown) if args.markdown else None,
                               Path(args.figures) if args.figures else None, scenario_path)
    if args.folder:
        raise ParameterError(f'uam campaign {args.target}: one spec, then options (--out DIR for the results)')
    return run_campaign(Path(args.target), Path(args.out) if args.out else None, args.workers, args.scheduler,
                        args.graph_sample, scenario_path, repository_root())


def export(args: argparse.Namespace) -> int:
    """A recorded run with standard ROS 2 messages beside its own (joint_states, end-effector poses
    and wrench, /tf, robot_description), for evo, Foxglove and RViz (docs/viewing.md); or, with
    --mat, its recorded topics as a MATLAB file."""
    from uam_bringup.scoring.bag_reader import BagError
    bag = Path(args.bag)
    try:
        if args.mat:
            out = _export_mat(bag, Path(args.mat), args)
        else:
            from uam_bringup.standard_export import export as export_bag
            out = Path(args.out) if args.out else bag.with_name(f'{bag.name}_standard')
            export_bag(bag, out, args.tf_rate, shown=True)
    except BagError as error:
        raise ParameterError(str(error)) from None
    print(f'wrote {out}')
    return 0


def _export_mat(bag: Path, out: Path, args: argparse.Namespace) -> Path:
    """`uam export BAG --mat FILE`: the run's topics as MATLAB structs (scoring/mat_export.py)."""
    from uam_bringup.scoring.bag_reader import read_recording
    from uam_bringup.scoring.mat_export import write_mat
    if args.out:
        raise ParameterError('--out: with --mat, FILE names what is written; no bag is')
    return write_mat(read_recording(bag), out)


def animate(args: argparse.Namespace) -> int:
    """The run in the x-z plane as a GIF or MP4: base, arm, desired path, end-effector trace,
    the impulse's force."""
    from uam_bringup.progress_bar import FrameCallback
    from uam_bringup.scoring.animation import animate as write_animation
    from uam_bringup.scoring.bag_reader import BagError, read_recording
    bag = Path(args.bag)
    out = Path(args.out) if args.out else bag.with_name(f'{bag.name}.gif')
    try:
        recording = read_recording(bag)
    except BagError as error:
        raise ParameterError(str(error)) from None
    progress = FrameCallback('uam animate', 'frame')
    try:
        write_animation(recording, out, args.fps, args.speed, progress)
    finally:
        progress.close()
    print(f'wrote {out}')
    return 0


def print_layout(args: argparse.Namespace) -> int:
    """The Foxglove layout for our bags and live runs (config/foxglove/uam.json; docs/viewing.md)."""
    from uam_bringup.foxglove_layout import layout_json
    print(layout_json(), end='')
    return 0


def controllers(args: argparse.Namespace) -> int:
    """Every CLIK algorithm and variant on the paper's circle and impulse, one table (campaigns on
    Dask, resumable; docs/controllers.md)."""
    from uam_bringup.controllers_table import run_controllers
    if not 1 <= args.realizations <= 10_000:
        raise ParameterError(f'--realizations: expected 1 to 10000, got {args.realizations}')
    return run_controllers(args.realizations, args.workers, args.scheduler,
                           Path(args.markdown) if args.markdown else None, scenario_path, repository_root())


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog='uam', description=__doc__)
    commands = parser.add_subparsers(dest='command', required=True)
    smoke_parser = commands.add_parser('smoke', help=smoke.__doc__)
    smoke_parser.add_argument('--messages', type=int, default=SMOKE_MESSAGES)
    smoke_parser.add_argument('--timeout', type=float, default=60.0, help='seconds')
    smoke_parser.set_defaults(func=smoke)
    commands.add_parser('scenarios', help=list_scenarios.__doc__).set_defaults(func=list_scenarios)
    run_parser = commands.add_parser('run', help=run.__doc__)
    run_parser.add_argument('scenario', nargs='?', help='a name from config/scenarios or a path to a .yaml')
    run_parser.add_argument('--list', action='store_true', help='list the scenarios')
    run_parser.add_argument('--algorithm', choices=ALGORITHMS)
    run_parser.add_argument('--set', action='append', default=[], metavar='KEY=VALUE',
                            help='override a scenario value, e.g. --set clik.kp=50 (repeatable)')
    run_parser.add_argument('--seed', type=int)
    run_parser.add_argument('--standard', action='store_true',
                            help='also publish and record joint_states, end-effector poses, wrench (docs/viewing.md)')
    run_parser.add_argument('--process-per-node', action='store_true',
                            help='every node in a process of its own, as `ros2 run` starts them (default: the '
                            'plant, sensor, PID and CLIK share one; docs/architecture.md)')
    run_parser.add_argument('--live', type=int, nargs='?', const=8765, metavar='PORT',
                            help='serve the run to Foxglove on ws://127.0.0.1:PORT while it goes (default 8765)')
    run_parser.add_argument('--replay', metavar='BAG', help='run again the run recorded in BAG (its scenario, seed '
                            'and every impulse, live ones included)')
    run_parser.add_argument('--in-process', action='store_true',
                            help='run in this process, without the ROS graph; writes the same bag')
    run_parser.add_argument('--out', help='bag directory to create (default: bags/<run>)')
    run_parser.add_argument('--command-timeout', type=float, default=10.0,
                            help='seconds the plant waits for a step\'s commands before failing')
    run_parser.set_defaults(func=run)
    urdf_parser = commands.add_parser('urdf', help=print_urdf.__doc__)
    urdf_parser.add_argument('scenario', nargs='?', default='fig12_acc',
                             help='a name from config/scenarios or a path to a .yaml (default fig12_acc)')
    urdf_parser.add_argument('--set', action='append', default=[], metavar='KEY=VALUE',
                             help='override a scenario value, e.g. --set plant.uav.mass=5 (repeatable)')
    urdf_parser.set_defaults(func=print_urdf)
    reproduce_parser = commands.add_parser('reproduce', help=reproduce.__doc__)
    reproduce_parser.add_argument('--in-process', action='store_true', help='run in one process, not the graph')
    reproduce_parser.add_argument('--out', metavar='FILE.md',
                                  help='the results table (default: docs/results.md through the graph; with '
                                  '--in-process, results.md in the bags folder, so the tracked file is kept); '
                                  'the figures go into figures/ beside it')
    reproduce_parser.add_argument('--bags', help='folder for the eight bags of a graph run, and for the '
                                  'table of an --in-process one (default: bags/reproduce_<time>)')
    reproduce_parser.set_defaults(func=reproduce)
    score_parser = commands.add_parser('score', help=score.__doc__)
    score_parser.add_argument('bags', nargs='+', metavar='BAG', help='rosbag2 directories (or .mcap files)')
    score_parser.add_argument('--json', metavar='FILE', help="write the scores as JSON ('-': stdout)")
    score_parser.add_argument('--csv', metavar='FILE', help="write the scores as CSV ('-': stdout)")
    score_parser.add_argument('--plot', metavar='DIR', help='write PNG figures into DIR (docs/scoring.md, Figures)')
    score_parser.add_argument('--log', action='store_true', help='with --plot: the error figure on a log scale')
    score_parser.add_argument('--threshold', type=float, default=5.0, help='error threshold [mm] (default 5)')
    score_parser.add_argument('--band', type=float, default=0.1, help='settling band [mm] (default 0.1)')
    score_parser.add_argument('--phase', default='path', help='phase of the comparison table (default path)')
    score_parser.set_defaults(func=score)
    compare_parser = commands.add_parser('compare', help=compare.__doc__)
    compare_parser.add_argument('results', nargs='+', metavar='JSON', help='files written by uam score --json')
    compare_parser.add_argument('--phase', default='path', help='phase to compare (default path)')
    compare_parser.add_argument('--csv', metavar='FILE', help="also write them as CSV ('-': stdout)")
    compare_parser.set_defaults(func=compare)
    campaign_parser = commands.add_parser('campaign', help=campaign.__doc__)
    campaign_parser.add_argument('target', metavar='SPEC|report', help="a campaign spec (.yaml), or 'report'")
    campaign_parser.add_argument('folder', nargs='?', metavar='DIR', help='with report: the results folder')
    campaign_parser.add_argument('--out', help='results folder (default: bags/campaigns/<name>); the same folder '
                                 'resumes an interrupted campaign')
    campaign_parser.add_argument('--workers', type=int, help='worker processes of the local cluster '
                                 '(default: one per core)')
    campaign_parser.add_argument('--scheduler', metavar='ADDRESS', help='an existing Dask scheduler, tcp://HOST:PORT')
    campaign_parser.add_argument('--graph-sample', type=int, default=0, metavar='K',
                                 help='also run K of the runs through the node graph and check their scores')
    campaign_parser.add_argument('--markdown', metavar='FILE', help='with report: write the report there')
    campaign_parser.add_argument('--figures', metavar='DIR', help='with report: figures folder (default DIR/figures)')
    campaign_parser.set_defaults(func=campaign)
    export_parser = commands.add_parser('export', help=export.__doc__)
    export_parser.add_argument('bag', help='a recorded run (a rosbag2 directory)')
    export_parser.add_argument('--out', help='the new bag directory (default: BAG_standard beside it)')
    export_parser.add_argument('--tf-rate', type=float, default=100.0, metavar='HZ', help='rate of /tf (default 100)')
    export_parser.add_argument('--mat', metavar='FILE.mat', help='write the recorded topics as a MATLAB file instead '
                               '(scipy.io.savemat: a struct per topic, run_info as text)')
    export_parser.set_defaults(func=export)
    commands.add_parser('layout', help=print_layout.__doc__).set_defaults(func=print_layout)
    animate_parser = commands.add_parser('animate', help=animate.__doc__)
    animate_parser.add_argument('bag', help='a recorded run (a rosbag2 directory)')
    animate_parser.add_argument('--out', help='FILE.gif or FILE.mp4 (default: BAG.gif beside it)')
    animate_parser.add_argument('--fps', type=float, default=20.0, help='frames per second (default 20)')
    animate_parser.add_argument('--speed', type=float, default=1.0, help='simulated seconds per second (default 1)')
    animate_parser.set_defaults(func=animate)
    controllers_parser = commands.add_parser('controllers', help=controllers.__doc__)
    controllers_parser.add_argument('--realizations', type=int, default=10,
                                    help='wind and noise draws of the circle (default 10)')
    controllers_parser.add_argument('--workers', type=int, help='worker processes (default: one per core)')
    controllers_parser.add_argument('--scheduler', metavar='ADDRESS', help='an existing Dask scheduler')
    controllers_parser.add_argument('--markdown', metavar='FILE', help='write the table into FILE '
                                    '(between its controllers:table markers)')
    controllers_parser.set_defaults(func=controllers)
    args = parser.parse_args(argv)
    use_installed_fastdds_profile()
    try:
        return args.func(args)
    except ParameterError as error:
        print(f'uam: {error}', file=sys.stderr)
        return 2
    except KeyboardInterrupt as stop:   # Ctrl-C, or SIGTERM/SIGHUP to a graph run (launcher.Stopped)
        number = getattr(stop, 'signal_number', signal.SIGINT)
        print(f'uam: stopped by {signal.Signals(number).name}; every process it started has ended',
              file=sys.stderr)
        return 128 + number


if __name__ == '__main__':
    sys.exit(main())
