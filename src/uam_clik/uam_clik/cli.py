"""`uam`: the project's command line, for machines with or without the ROS 2 CLI."""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
from pathlib import Path

from uam_sim.graph.domain_id import reserved_domain_id
from uam_sim.graph.executables import find_executable
from uam_sim.params import ParameterError

SMOKE_MESSAGES = 200


def repository_root() -> Path:
    """The checkout this command runs from (UAM_ROOT, set by tools/env.sh, or the cwd)."""
    return Path(os.environ.get('UAM_ROOT', os.getcwd()))


def scenario_dir() -> Path:
    return repository_root() / 'config' / 'scenarios'


def scenario_path(name: str) -> Path:
    path = Path(name)
    if path.suffix == '.yaml' and path.exists():
        return path
    path = scenario_dir() / f'{name}.yaml'
    if not path.exists():
        known = ', '.join(sorted(p.stem for p in scenario_dir().glob('*.yaml')))
        raise ParameterError(f"no scenario '{name}' in {scenario_dir()}; known: {known}")
    return path


def smoke(args: argparse.Namespace) -> int:
    """Two node processes exchange /uam/state in a domain of their own."""
    with reserved_domain_id() as domain_id:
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
    """The scenarios in config/scenarios with their descriptions."""
    from uam_clik.experiment.scenario import load_scenario
    for path in sorted(scenario_dir().glob('*.yaml')):
        print(f'{path.stem:20s} {load_scenario(path).description}')
    return 0


def run(args: argparse.Namespace) -> int:
    """Run a scenario through the node graph, record it to a bag, and print its score."""
    if args.list:
        return list_scenarios(args)
    if not args.scenario:
        raise ParameterError('SCENARIO: name a scenario (uam run --list shows them)')
    from uam_clik.experiment.graph import run_graph
    from uam_clik.experiment.scenario import apply_overrides, load_scenario_data, scenario_from_mapping
    overrides = list(args.set)
    if args.algorithm:
        overrides.append(f'clik.algorithm={args.algorithm}')
    data = apply_overrides(load_scenario_data(scenario_path(args.scenario)), overrides)
    if args.seed is not None:
        data['seed'] = args.seed
    scenario = scenario_from_mapping(data)
    run_name = (f'{scenario.name}_{time.strftime("%Y%m%d-%H%M%S")}_{scenario.clik.algorithm}_s{scenario.seed}')
    bag = Path(args.out) if args.out else repository_root() / 'bags' / run_name
    if bag.exists():
        raise ParameterError(f'--out: {bag} exists already; a bag is never overwritten')
    logs = bag.with_name(bag.name + '.logs')
    print(f'uam run: {scenario.name} ({scenario.description}), {scenario.duration:g} s, seed {scenario.seed}')
    result = run_graph(data, scenario, bag, logs, repository_root(),
                       progress=lambda line: print(f'  {line}', flush=True), command_timeout_s=args.command_timeout)
    print(f'uam run: bag {result.bag} (real-time factor {result.real_time_factor:.2f} while stepping; '
          f'{result.wall_time:.1f} s wall with start-up)')
    if not result.completed:
        print(f'uam run: FAILED: {result.reason}', file=sys.stderr)
        return 1
    print(score_summary(result.bag, scenario))
    return 0


def score_summary(bag: Path, scenario) -> str:
    from uam_clik.scoring.bag_reader import read_topics
    from uam_clik.scoring.report import summarize
    topics = read_topics(bag, scenario.dt)
    r = summarize(scenario.name, scenario.claim, topics, scenario.dt, scenario.trajectory.t_path,
                  [i.start for i in scenario.impulses], True, 'completed')
    lines = [f'score of {bag.name} (end-effector error, true position vs reference):',
             f'  path: max {r.path.max * 1e3:.3f} mm, rmse {r.path.rmse * 1e3:.3f} mm, '
             f'{r.path.fraction_under:.1%} under 5 mm',
             f'  hold: max {r.hold.max * 1e3:.3f} mm, rmse {r.hold.rmse * 1e3:.3f} mm']
    if r.impulse is not None:
        settle = 'never' if r.impulse.settling_time is None else f'{r.impulse.settling_time:.2f} s'
        lines.append(f'  impulse at {r.impulse.start:g} s: peak {r.impulse.peak * 1e3:.2f} mm, '
                     f'under 0.1 mm after {settle}')
    lines.append(f'  base: max |x| {r.base["max_abs_x"]:.3f} m, x drift {r.base["x_drift"]:.3f} m')
    return '\n'.join(lines)


def reproduce(args: argparse.Namespace) -> int:
    """Run the eight paper scenarios and write the results table."""
    from uam_clik.experiment.runner import run_scenario
    from uam_clik.experiment.scenario import load_scenario
    from uam_clik.scoring.report import NOTES, results_markdown, summarize
    names = ['fig07_vel_open', 'fig08_vel', 'fig09_vel_3dof', 'fig10_vel_impulse',
             'fig11_acc_open', 'fig12_acc', 'fig13_acc_3dof', 'fig14_acc_impulse']
    results = []
    for i, name in enumerate(names, 1):
        scenario = load_scenario(scenario_path(name))
        print(f'[{i}/{len(names)}] {name} ({scenario.duration:g} s simulated, in-process)', flush=True)
        record = run_scenario(scenario)
        results.append(summarize(name, scenario.claim, record.topics, scenario.dt, scenario.trajectory.t_path,
                                 [imp.start for imp in scenario.impulses], record.verdict.completed,
                                 record.verdict.reason))
    table = results_markdown(results, NOTES, 'in-process runner (`uam reproduce --in-process`), seed 1')
    out = Path(args.out)
    text = out.read_text() if out.exists() else ''
    begin, end = '<!-- results:begin -->', '<!-- results:end -->'
    if begin in text and end in text:
        text = text[:text.index(begin) + len(begin)] + '\n' + table + text[text.index(end):]
    else:
        text = f'{text}{begin}\n{table}{end}\n'
    out.write_text(text)
    print(table)
    print(f'wrote {out}')
    return 0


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
    run_parser.add_argument('--algorithm', choices=('velocity', 'acceleration'))
    run_parser.add_argument('--set', action='append', default=[], metavar='KEY=VALUE',
                            help='override a scenario value, e.g. --set clik.kp=50 (repeatable)')
    run_parser.add_argument('--seed', type=int)
    run_parser.add_argument('--out', help='bag directory to create (default: bags/<run>)')
    run_parser.add_argument('--command-timeout', type=float, default=10.0,
                            help='seconds the plant waits for a step\'s commands before failing')
    run_parser.set_defaults(func=run)
    reproduce_parser = commands.add_parser('reproduce', help=reproduce.__doc__)
    reproduce_parser.add_argument('--in-process', action='store_true', required=True,
                                  help='run in one process (the node graph comes with `uam run`)')
    reproduce_parser.add_argument('--out', default=str(repository_root() / 'docs' / 'results.md'))
    reproduce_parser.set_defaults(func=reproduce)
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except ParameterError as error:
        print(f'uam: {error}', file=sys.stderr)
        return 2


if __name__ == '__main__':
    sys.exit(main())
