"""`uam`: the project's command line, for machines with or without the ROS 2 CLI."""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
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
