"""Graph tests: they need the built workspace (rclpy, the messages, the executables).
Fixtures: an isolated ROS 2 domain per test, and node processes."""

from __future__ import annotations

import os
import signal
import subprocess
from collections.abc import Iterator

import pytest

from uam_bringup.running.domain_id import reserved_domain_id
from uam_bringup.running.executables import find_executable


@pytest.fixture
def ros_env() -> Iterator[dict[str, str]]:
    """Environment for node processes: own domain id, discovery on this host only."""
    with reserved_domain_id() as reservation:
        env = dict(os.environ)
        env['ROS_DOMAIN_ID'] = str(reservation.domain_id)
        env['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
        yield env


@pytest.fixture
def start_node(ros_env):
    """Start `ros2 run`-style executables; every process is killed at teardown."""
    processes: list[subprocess.Popen] = []

    def start(package: str, executable: str, *ros_args: str) -> subprocess.Popen:
        argv = [str(find_executable(package, executable))]
        if ros_args:
            argv += ['--ros-args', *ros_args]
        process = subprocess.Popen(argv, env=ros_env, stdout=subprocess.PIPE,
                                   stderr=subprocess.PIPE, text=True)
        processes.append(process)
        return process

    yield start
    for process in processes:
        if process.poll() is None:
            process.send_signal(signal.SIGKILL)
            process.wait()
