"""Several of the graph's nodes in one process: `ros2 run uam_bringup container plant sensor
pid_hover clik --ros-args --params-file ...`.

Each node is the same rclpy node its own executable runs (its `MAIN`, in the module the graph's
registry names: uam_sim.graph), built in the order
given and spun in one executor; they still talk only through their topics. The launcher
runs the lock-step loop this way: its nodes take turns anyway, and messages between nodes
of one process skip the inter-process transport (docs/architecture.md, "Processes"). Node
parameters go in parameter files under each node's name; a `-p` on the command line
applies to every node of the process.
"""

from __future__ import annotations

import importlib
import sys

from uam_sim.graph import NODES
from uam_sim.nodes.runtime import run_nodes


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    names = args[:args.index('--ros-args')] if '--ros-args' in args else args
    unknown = [name for name in names if name not in NODES]
    if not names or unknown or len(set(names)) != len(names):
        print(f'container: nodes: {" ".join(names) or "none"} given; name each node once, from: '
              f'{", ".join(NODES)}', file=sys.stderr)
        return 2
    # Only the nodes asked for are imported (the recorder's and the observer's pull in the bag and
    # Foxglove libraries).
    return run_nodes([importlib.import_module(NODES[name].module).MAIN for name in names])


if __name__ == '__main__':
    sys.exit(main())
