"""`uam`: the project's command line, for machines with or without the ROS 2 CLI."""

from __future__ import annotations

import argparse
import os
import subprocess
import sys

from uam_sim.graph.domain_id import reserved_domain_id
from uam_sim.graph.executables import find_executable

SMOKE_MESSAGES = 200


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


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog='uam', description=__doc__)
    commands = parser.add_subparsers(dest='command', required=True)
    smoke_parser = commands.add_parser('smoke', help=smoke.__doc__)
    smoke_parser.add_argument('--messages', type=int, default=SMOKE_MESSAGES)
    smoke_parser.add_argument('--timeout', type=float, default=60.0, help='seconds')
    smoke_parser.set_defaults(func=smoke)
    args = parser.parse_args(argv)
    return args.func(args)


if __name__ == '__main__':
    sys.exit(main())
