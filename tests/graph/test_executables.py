"""The executables are where `ros2 run` looks, start as a user starts them, talk
across processes, and shut down cleanly on SIGINT and SIGTERM (the recorder
closing a readable bag)."""

from __future__ import annotations

import signal
import subprocess
import sys
import time

import pytest

from uam_bringup.analysis.bag_reader import read_recording
from uam_bringup.running.executables import executable_dir, find_executable, list_executables
from uam_sim.graph import NODES as GRAPH_NODES

EXPECTED = {
    'uam_sim': ['state_talker', 'plant', 'sensor', 'pid_hover', 'recorder'],
    'uam_clik': ['state_listener', 'clik'],
    'uam_bringup': ['container'],
}
NODES = [(package, name) for package, names in EXPECTED.items() for name in names if package != 'uam_bringup']


@pytest.mark.parametrize('package', sorted(EXPECTED))
def test_executables_in_lib_package(package):
    folder = executable_dir(package)
    assert folder.parts[-2:] == ('lib', package)
    assert set(EXPECTED[package]) <= set(list_executables(package))


def test_missing_executable_is_named():
    with pytest.raises(FileNotFoundError, match="no executable 'nope' in package 'uam_sim'"):
        find_executable('uam_sim', 'nope')


def test_state_crosses_processes(start_node):
    listener = start_node('uam_clik', 'state_listener', '-p', 'expected:=50', '-p', 'timeout_s:=60.0')
    talker = start_node('uam_sim', 'state_talker', '-p', 'count:=50', '-p', 'rate_hz:=200.0',
                        '-p', 'n_joints:=3')
    try:
        out, err = listener.communicate(timeout=90)
    except Exception:
        pytest.fail('state_listener did not exit within 90 s: no /uam/state from state_talker')
    assert listener.returncode == 0, f'state_listener failed: {err.strip()}'
    assert 'received 50 /uam/state messages' in out
    talker.wait(timeout=30)
    assert talker.returncode == 0, talker.stderr.read()


def _wait_for_node(name: str, process: subprocess.Popen, env: dict[str, str], timeout: float = 60.0) -> None:
    """Until the node is in the graph: past its imports and rclpy.init (a signal during an import
    ends any Python program with a traceback), and into its construction or its spin."""
    import rclpy
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=int(env['ROS_DOMAIN_ID']))
    try:
        probe = rclpy.create_node('probe', context=context)
        deadline = time.monotonic() + timeout
        while name not in probe.get_node_names() and process.poll() is None and time.monotonic() < deadline:
            time.sleep(0.05)
        probe.destroy_node()
    finally:
        rclpy.shutdown(context=context)


@pytest.mark.parametrize('package,name', NODES)
@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM], ids=['SIGINT', 'SIGTERM'])
def test_clean_shutdown(start_node, ros_env, tmp_path, package, name, sig):
    args = ('-p', f'bag_path:={tmp_path / "bag"}') if name == 'recorder' else ()
    process = start_node(package, name, *args)
    _wait_for_node(name, process, ros_env)
    time.sleep(1.5)   # past its construction: the shutdown of a running node
    assert process.poll() is None, f'{name} exited early: {process.stderr.read()}'
    process.send_signal(sig)
    _, err = process.communicate(timeout=20)
    assert 'Traceback' not in err, err
    assert process.returncode in (0, -sig), (process.returncode, err)
    if name == 'recorder':
        assert (tmp_path / 'bag' / 'metadata.yaml').exists()


def test_nodes_talk_inside_a_namespace(start_node):
    # Topic names are relative: a graph started in a namespace keeps its traffic there.
    listener = start_node('uam_clik', 'state_listener', '-r', '__ns:=/robot1', '-p', 'expected:=20',
                          '-p', 'timeout_s:=30.0')
    start_node('uam_sim', 'state_talker', '-r', '__ns:=/robot1', '-p', 'count:=20', '-p', 'rate_hz:=200.0')
    out, err = listener.communicate(timeout=60)
    assert listener.returncode == 0, err
    assert 'received 20 /robot1/uam/state messages' in out


LOOK = """
import time, rclpy
rclpy.init()
node = rclpy.create_node('looker')
deadline = time.monotonic() + 30
while {'sensor', 'pid_hover'} - set(node.get_node_names()) and time.monotonic() < deadline:
    time.sleep(0.1)
print(' '.join(sorted(node.get_node_names())))
"""


def test_a_container_runs_its_nodes_and_stops_cleanly(ros_env):
    # The sensor and the PID in one process: both nodes are in the graph, and SIGTERM stops both.
    container = subprocess.Popen([str(find_executable('uam_bringup', 'container')), 'sensor', 'pid_hover'],
                                 env=ros_env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        seen = subprocess.run([sys.executable, '-c', LOOK], env=ros_env, capture_output=True, text=True, timeout=60)
        assert {'sensor', 'pid_hover'} <= set(seen.stdout.split()), seen.stdout + seen.stderr
        assert container.poll() is None
    finally:
        container.send_signal(signal.SIGTERM)
        _, err = container.communicate(timeout=20)
    assert container.returncode in (0, -signal.SIGTERM) and 'Traceback' not in err, err


@pytest.mark.parametrize('names', [[], ['sensor', 'nope'], ['sensor', 'sensor']])
def test_a_container_names_the_nodes_it_can_run(ros_env, names):
    result = subprocess.run([str(find_executable('uam_bringup', 'container')), *names, '--ros-args'], env=ros_env,
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 2
    assert f'name each node once, from: {", ".join(GRAPH_NODES)}' in result.stderr


def test_the_readme_recipe_ends_every_node_by_itself(start_node, tmp_path):
    # The README's `ros2 run` recipe, a process per node: once the plant has published the state
    # that ends the run, each node answers it and exits 0 (nodes/run_end.py), as the plant and the
    # recorder do; none is left running.
    steps, bag = 150, tmp_path / 'manual'
    started = [start_node('uam_sim', 'recorder', '-p', 'use_sim_time:=true', '-p', f'bag_path:={bag}',
                          '-p', f'steps:={steps}'),
               start_node('uam_sim', 'sensor', '-p', 'use_sim_time:=true', '-p', 'noise_seed:=7'),
               start_node('uam_sim', 'pid_hover', '-p', 'use_sim_time:=true'),
               start_node('uam_clik', 'clik', '-p', 'use_sim_time:=true', '-p', 'clik.algorithm:=acceleration'),
               start_node('uam_sim', 'plant', '-p', 'use_sim_time:=true', '-p', f'steps:={steps}')]
    for process in started:
        _, err = process.communicate(timeout=120)
        assert process.returncode == 0, (process.args, err[-2000:])
        assert 'Traceback' not in err, err
    recording = read_recording(bag)
    assert recording.partial is None and len(recording.topics['uam/state']['step']) == steps + 1
    assert recording.end is not None and recording.end.step == steps
