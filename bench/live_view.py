"""Benchmark of the live view: the graph's real-time factor with `--live` and a Foxglove-protocol
client subscribed to every channel, against the same runs without it (median of several each).

Run: tools/in-env python bench/live_view.py [--scenario fig12_acc] [--runs 3]
Prints each run's figure, both medians and their ratio; nothing is asserted.
"""

from __future__ import annotations

import argparse
import json
import socket
import statistics
import tempfile
import threading
import time
from pathlib import Path

from websockets.sync.client import connect

from uam_bringup.configuration.paths import logs_of, repository_root, scenario_path
from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.running.launcher import run_graph


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(('127.0.0.1', 0))
        return probe.getsockname()[1]


def viewer(port: int, stop: threading.Event, counts: list[int]) -> None:
    """A client that subscribes to every channel and takes every message, as Foxglove would."""
    while not stop.is_set():
        try:
            client = connect(f'ws://127.0.0.1:{port}', subprotocols=['foxglove.sdk.v1'], open_timeout=2)
            break
        except OSError:
            time.sleep(0.1)
    else:
        return
    with client:
        while not stop.is_set():
            try:
                message = client.recv(timeout=0.5)
            except TimeoutError:
                continue
            except Exception:      # the server went away with the run
                return
            if isinstance(message, str) and json.loads(message)['op'] == 'advertise':
                channels = json.loads(message)['channels']
                client.send(json.dumps({'op': 'subscribe', 'subscriptions': [
                    {'id': c['id'], 'channelId': c['id']} for c in channels]}))
            elif isinstance(message, bytes):
                counts[0] += 1


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--scenario', default='fig12_acc')
    parser.add_argument('--runs', type=int, default=3)
    args = parser.parse_args()
    scenario = load_scenario(scenario_path(args.scenario))
    factors: dict[bool, list[float]] = {False: [], True: []}
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(args.runs):
            for live in (False, True):
                bag = Path(tmp) / f'run{i}_{live}'
                port, stop, counts = free_port(), threading.Event(), [0]
                client = threading.Thread(target=viewer, args=(port, stop, counts))
                if live:
                    client.start()
                result = run_graph(scenario, bag, logs_of(bag), repository_root(), progress=lambda line: None,
                                   live_port=port if live else 0)
                stop.set()
                if live:
                    client.join()
                if not result.completed:
                    raise SystemExit(f'run {i} failed: {result.reason}')
                factors[live].append(result.real_time_factor)
                print(f'run {i} {"live" if live else "plain"}: real-time factor {result.real_time_factor:.3f}'
                      + (f', {counts[0]} messages to the viewer' if live else ''), flush=True)
    plain, live = statistics.median(factors[False]), statistics.median(factors[True])
    print(f'{args.scenario}: median real-time factor {plain:.3f} without, {live:.3f} with the live view and a '
          f'viewer ({100 * (plain / live - 1):+.1f} % time per step)')


if __name__ == '__main__':
    main()
