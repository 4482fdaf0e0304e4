"""The node graph: a recorded run through separate processes (the lock-step loop's nodes in one,
or every node in its own) equals the in-process runner, the bag is complete and decodable, bad
parameters and dying nodes end the run with a clear reason, and parallel runs never see each
other."""

from __future__ import annotations

import contextlib
import fcntl
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from rosbags.rosbag2 import Reader

from uam_bringup.analysis.bag_reader import read_recording, read_topics
from uam_bringup.analysis.metrics import ee_error
from uam_bringup.running.domain_id import lock_path
from uam_bringup.running.executables import find_executable
from uam_bringup.running.launcher import CONTROL_LOOP, process_of, processes_of
from uam_bringup.running.runner import run_scenario

ALL_TOPICS = {'/clock', '/uam/state', '/uam/disturbance', '/uam/measured', '/uam/thrust', '/uam/joint_command',
              '/uam/ee_reference', '/uam/clik_status', '/uam/run_info', '/uam/impulse', '/uam/impulse_applied',
              '/uam/run_end'}
EVENT_TOPICS = {'/uam/run_info', '/uam/impulse', '/uam/impulse_applied', '/uam/run_end'}
STEPPED_TOPICS = ALL_TOPICS - EVENT_TOPICS   # one message per step
SHORT = ['--set', 'trajectory.t_path=0.4', '--set', 'trajectory.t_post=0.1']


def uam(*args: str, timeout: float = 300) -> subprocess.CompletedProcess:
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    return subprocess.run([sys.executable, '-m', 'uam_bringup.cli', *args], env=env, capture_output=True,
                          text=True, timeout=timeout)


def assert_equal_to_in_process(bag: Path) -> None:
    # The graph runs the very objects of the in-process runner on the very messages, so the
    # numbers agree to the last bit; the issue asks for 1e-9.
    expected = run_scenario(read_recording(bag).run_info.scenario).topics
    recorded = read_topics(bag)
    for topic, fields in expected.items():
        for name, values in fields.items():
            got = recorded[topic][name]
            assert got.shape == values.shape, (topic, name, got.shape, values.shape)
            if values.dtype.kind == 'U':   # the run end's status and reason
                np.testing.assert_array_equal(got, values, err_msg=f'{topic}.{name}')
                continue
            np.testing.assert_allclose(got.astype(float), values.astype(float), rtol=0, atol=1e-9,
                                       err_msg=f'{topic}.{name}')


@pytest.mark.parametrize('scenario, extra, layout', [
    # acceleration CLIK, all disturbances; an integer for a double; a null-space task (a string parameter)
    ('fig12_acc', ['--set', 'clik.kd=20', '--set', 'clik.null_space=manipulability'], []),
    # velocity CLIK, an impulse, the base position loop, a torque limit that acts in the push (74
    # steps) given as a list with a null; every node in its own process
    ('fig10_vel_impulse', ['--set', 'impulses=[{start: 0.2, peak: 12.0}]', '--set', 'pid.control_x=true',
                           '--set', 'plant.joint_limits.torque=[3.0, null]'], ['--process-per-node']),
    # the spatial model (quaternion pose, three task axes, four actuation values), the stateful Dryden
    # wind stepped by the plant node, an impulse across the arm's plane (its heading a parameter array)
    ('spatial_hover', ['--set', 'wind.model=mil_f_8785c',
                       '--set', 'impulses=[{start: 0.2, peak: 12.0, direction: 0.0, heading: 1.5707963267948966}]'],
     []),
])
def test_graph_run_records_the_in_process_run(tmp_path, scenario, extra, layout):
    bag = tmp_path / 'bag'
    result = uam('run', scenario, *SHORT, *extra, *layout, '--out', str(bag))
    assert result.returncode == 0, result.stdout + result.stderr
    assert 'graph connected' in result.stdout and 'real-time factor' in result.stdout
    assert f'bag {bag}' in result.stdout and 'end-effector error [mm]' in result.stdout
    assert f'scenario {scenario}' in result.stdout and ': completed' in result.stdout
    assert sorted(p.suffix for p in bag.iterdir()) == ['.mcap', '.yaml']

    with Reader(bag) as reader:
        assert set(reader.topics) == ALL_TOPICS
        counts = {topic: info.msgcount for topic, info in reader.topics.items()}
        clock = [timestamp for _, timestamp, _ in reader.messages([c for c in reader.connections
                                                                     if c.topic == '/clock'])]
    assert counts['/uam/run_info'] == counts['/uam/run_end'] == 1
    assert set(counts[t] for t in STEPPED_TOPICS) == {501}
    assert counts['/uam/impulse'] == counts['/uam/impulse_applied'] == 0     # no live impulse
    assert np.all(np.diff(clock) == 1_000_000)            # 1 kHz, monotonic, no gaps
    topics = read_topics(bag)
    np.testing.assert_array_equal(topics['uam/state']['step'], np.arange(501))
    assert_equal_to_in_process(bag)

    metadata = yaml.safe_load((bag / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert metadata['storage_identifier'] == 'mcap' and metadata['version'] == 9
    info = read_recording(bag).run_info
    assert info.scenario.seed == 1 and info.git_revision and info.scenario.name == scenario
    assert info.node_parameters['clik']['clik.algorithm'] == info.scenario.clik.algorithm
    # The launcher solved the initial condition once and handed the posture to every node.
    for node in ('plant', 'pid_hover', 'clik'):
        assert len(info.node_parameters[node]['initial.q']) == info.scenario.plant.arm.n

    # `uam run --in-process` writes the same messages, byte for byte, without the graph.
    in_process = tmp_path / 'in_process'
    result = uam('run', scenario, *SHORT, *extra, '--in-process', '--out', str(in_process))
    assert result.returncode == 0, result.stdout + result.stderr
    assert 'in-process' in result.stdout and f'scenario {scenario}' in result.stdout
    assert_same_messages(bag, in_process, STEPPED_TOPICS | {'/uam/run_end'})


def assert_same_messages(bag: Path, other: Path, topics: set[str]) -> None:
    """The two bags hold the same messages, byte for byte, on exactly `topics` (run info aside)."""
    messages, other_messages = payloads(bag), payloads(other)
    assert set(messages) == set(other_messages) == topics
    for topic, found in messages.items():
        assert found == other_messages[topic], topic


def payloads(bag: Path) -> dict[str, list[tuple[int, bytes]]]:
    """(timestamp, serialized message) of every stepped topic, in step order."""
    with Reader(bag) as reader:
        found: dict[str, list[tuple[int, bytes]]] = {}
        for connection, timestamp, data in reader.messages():
            if connection.topic != '/uam/run_info':
                found.setdefault(connection.topic, []).append((timestamp, bytes(data)))
    return {topic: sorted(messages) for topic, messages in found.items()}


# A 200 N push 0.3 s into a 2 s run: the base leaves the bounds at t = 0.938 s (tests/unit/test_termination.py).
DIVERGING = ['--set', 'trajectory.t_path=0.4', '--set', 'trajectory.t_post=1.6',
             '--set', 'impulses=[{start: 0.3, peak: 200.0}]']


def test_a_diverging_run_ends_as_in_process_at_the_same_step_with_one_line(tmp_path):
    runs = {}
    for mode in ('graph', 'in_process'):
        bag = tmp_path / mode
        result = uam('run', 'fig14_acc_impulse', *DIVERGING, *(['--in-process'] if mode == 'in_process' else []),
                     '--out', str(bag))
        runs[mode] = result
        assert result.returncode == 4, result.stdout + result.stderr   # ExitStatus.DIVERGED
        # The one line naming the end, last (an in-process run shows its progress before it).
        line = 'uam run: diverged at t = 0.938 s (step 938): base beyond 100 m'
        assert result.stderr.splitlines()[-1] == line and result.stderr.count('diverged') == 1
        assert 'Traceback' not in result.stdout + result.stderr
        recording = read_recording(bag)
        assert recording.partial is None and recording.end.step == 938
        assert 'failed: diverged at t = 0.938 s' in result.stdout
    assert_same_messages(tmp_path / 'graph', tmp_path / 'in_process', STEPPED_TOPICS | {'/uam/run_end'})


@pytest.mark.parametrize('override, message', [
    ('clik.algorithm=jerk', "clik.algorithm: 'jerk' is not one of velocity, acceleration"),
    ('plant.uav.mass=-1', 'uav.mass: -1 is outside the allowed range'),
])
def test_bad_parameter_is_named(tmp_path, override, message):
    result = uam('run', 'fig12_acc', '--set', override, '--out', str(tmp_path / 'bag'))
    assert result.returncode == 2
    assert message in result.stderr
    assert not (tmp_path / 'bag').exists()


def test_clik_node_rejects_an_unknown_algorithm(ros_env):
    result = subprocess.run([str(find_executable('uam_clik', 'clik')), '--ros-args', '-p', 'clik.algorithm:=jerk'],
                            env=ros_env, capture_output=True, text=True, timeout=60)
    assert result.returncode == 2
    assert "clik.algorithm: 'jerk' is not one of velocity, acceleration, fixed_base, frozen" in result.stderr


def test_plant_alone_says_what_is_missing(ros_env):
    result = subprocess.run([str(find_executable('uam_sim', 'plant')), '--ros-args', '-p', 'startup_timeout_s:=2.0',
                             '-p', 'subscribers.state:=1'], env=ros_env, capture_output=True, text=True, timeout=60)
    assert result.returncode == 1
    assert 'graph not connected after 2 s: /uam/state has 0 of 1 subscribers' in result.stderr
    assert '/clock has 0 of 1 subscribers' in result.stderr
    assert '/uam/thrust has no publisher' in result.stderr


def _plant_log(logs: Path, options: tuple[str, ...] = ()) -> Path:
    """The log of the plant's process, as the launcher names it."""
    return logs / f"{process_of('plant', processes_of(process_per_node='--process-per-node' in options))}.log"


def _running_graph(tmp_path: Path, *options: str) -> tuple[subprocess.Popen, Path, Path]:
    """`uam run fig12_acc [options]` started and stepping past its first bag chunk; (run, bag, logs)."""
    bag, logs = tmp_path / 'bag', tmp_path / 'bag.logs'
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    run = subprocess.Popen([sys.executable, '-m', 'uam_bringup.cli', 'run', 'fig12_acc', '--out', str(bag), *options],
                           env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        time.sleep(0.5)
        plant_log = _plant_log(logs, options)
        # Past the first 1 MiB chunk of the bag (about 0.7 s simulated).
        if plant_log.exists() and 'progress 1500 ' in plant_log.read_text():
            return run, bag, logs
    run.kill()
    pytest.fail('the run did not get going')


def _node_pid(logs: Path, node: str) -> int:
    params = logs / f'{node}.params.yaml'
    return int(subprocess.run(['pgrep', '-f', '--', f'--params-file {params}'], capture_output=True, text=True,
                              check=True).stdout.split()[0])


def _domain_of(logs: Path) -> int:
    environment = Path(f'/proc/{_node_pid(logs, "plant")}/environ').read_bytes().split(b'\0')
    return int(next(v for v in environment if v.startswith(b'ROS_DOMAIN_ID=')).split(b'=')[1])


def _nodes_alive(logs: Path) -> bool:
    return subprocess.run(['pgrep', '-f', '--', str(logs)], capture_output=True, text=True).stdout.strip() != ''


def _kill_mid_run(tmp_path: Path, node: str, *options: str) -> tuple[subprocess.Popen, str, Path]:
    """Start `uam run fig12_acc [options]`, SIGKILL the process of `node` once the plant is stepping;
    (run, stderr, bag)."""
    run, bag, logs = _running_graph(tmp_path, *options)
    try:
        os.kill(_node_pid(logs, node), signal.SIGKILL)
        _, err = run.communicate(timeout=120)
    finally:
        if run.poll() is None:
            run.kill()
    assert not _nodes_alive(logs), 'processes left behind'
    return run, err, bag


@pytest.mark.parametrize('sig', [signal.SIGTERM, signal.SIGHUP])
def test_a_stopped_launcher_stops_every_node(tmp_path, sig):
    # As ros2 launch does: SIGTERM or SIGHUP to `uam run` stops the nodes, the recorder last, then exits.
    run, bag, logs = _running_graph(tmp_path)
    run.send_signal(sig)
    _, err = run.communicate(timeout=60)
    assert run.returncode == 128 + sig, err
    assert f'stopped by {sig.name}' in err and 'Traceback' not in err
    assert not _nodes_alive(logs), 'processes left behind'
    recording = read_recording(bag)
    assert (bag / 'metadata.yaml').exists() and 'of 8000 steps recorded' in recording.partial


def test_a_killed_launcher_takes_its_nodes_and_holds_their_domain(tmp_path):
    # SIGKILL cannot be handled: the nodes die with the launcher (PR_SET_PDEATHSIG), and since they
    # hold the domain's lock too, no other run can take the domain while any of them still runs.
    run, bag, logs = _running_graph(tmp_path)
    domain = _domain_of(logs)
    run.kill()
    run.wait()
    deadline = time.monotonic() + 30
    while _nodes_alive(logs):
        assert time.monotonic() < deadline, 'nodes outlived their launcher'
        with open(lock_path(domain), 'w') as handle:
            try:
                fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                continue   # held, as it must be while a node runs
            assert not _nodes_alive(logs), f'domain {domain} free while its nodes still run'
        time.sleep(0.05)


@pytest.mark.parametrize('options, reason', [
    ((), f'process {CONTROL_LOOP} (nodes plant, sensor, pid_hover, clik) exited with code -9'),
    (('--process-per-node',), 'node clik exited with code -9 during the run'),
])
def test_killed_node_ends_the_run_and_leaves_a_readable_bag(tmp_path, options, reason):
    run, err, bag = _kill_mid_run(tmp_path, 'clik', *options)
    assert run.returncode == 1
    assert reason in err
    recording = read_recording(bag)
    assert 0 < len(recording.topics['uam/state']['step']) < 8001
    assert recording.partial is not None and 'of 8000 steps recorded' in recording.partial


def test_killed_recorder_leaves_a_bag_that_scores_as_partial(tmp_path):
    # The harshest stop: the recorder itself dies, so no metadata.yaml and no MCAP summary.
    run, err, bag = _kill_mid_run(tmp_path, 'recorder')
    assert run.returncode == 1 and 'node recorder exited with code -9' in err
    assert not (bag / 'metadata.yaml').exists()
    result = uam('score', str(bag))
    assert result.returncode == 3, result.stderr          # scored, but partial
    assert 'partial: the .mcap ends early' in result.stdout or 'partial: the .mcap has no footer' in result.stdout


def test_parallel_runs_do_not_cross_talk(tmp_path):
    # Two runs at once, with different seeds: if either saw the other's topics its plant
    # would take foreign commands and its numbers would leave the in-process run's.
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    runs = [subprocess.Popen([sys.executable, '-m', 'uam_bringup.cli', 'run', 'fig08_vel', *SHORT, '--seed', str(seed),
                              '--out', str(tmp_path / f'bag{seed}')], env=env, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True) for seed in (5, 6)]
    outputs = [run.communicate(timeout=300) for run in runs]
    for run, (out, err) in zip(runs, outputs, strict=True):
        assert run.returncode == 0, out + err
    domains = {line.split('ROS_DOMAIN_ID=')[1].split(',')[0] for out, _ in outputs for line in out.splitlines()
               if 'ROS_DOMAIN_ID=' in line}
    assert len(domains) == 2
    for seed in (5, 6):
        assert_equal_to_in_process(tmp_path / f'bag{seed}')


def test_list_scenarios():
    result = uam('run', '--list')
    assert result.returncode == 0
    for name in ('fig07_vel_open', 'fig12_acc', 'fig14_acc_impulse'):
        assert name in result.stdout


def test_nodes_started_by_hand_with_their_defaults(start_node, tmp_path):
    # The README's `ros2 run` lines: every node on its defaults (the paper's Fig 12 setting
    # without wind or noise seeds given) must form a working graph on its own.
    bag = tmp_path / 'manual'
    sim = ('-p', 'use_sim_time:=true')
    recorder = start_node('uam_sim', 'recorder', *sim, '-p', f'bag_path:={bag}', '-p', 'steps:=200')
    for package, name in (('uam_sim', 'sensor'), ('uam_sim', 'pid_hover'), ('uam_clik', 'clik')):
        start_node(package, name, *sim)
    plant = start_node('uam_sim', 'plant', *sim, '-p', 'steps:=200')
    assert plant.wait(timeout=120) == 0, plant.stderr.read()
    assert recorder.wait(timeout=60) == 0, recorder.stderr.read()
    recording = read_recording(bag)
    for topic in ('/uam/state', '/uam/measured', '/uam/thrust', '/uam/joint_command', '/uam/ee_reference'):
        np.testing.assert_array_equal(recording.topics[topic.lstrip('/')]['step'], np.arange(201))
    # The defaults agree with each other: the acceleration CLIK tracks its default circle from the
    # plant's default start, within the paper's 4 mm despite the default noise and model error.
    _, e = ee_error(recording.topics)
    assert e.max() < 0.004


def test_a_plant_stopped_mid_run_is_named_at_once(tmp_path):
    run, bag, logs = _running_graph(tmp_path)
    os.kill(_node_pid(logs, 'plant'), signal.SIGTERM)
    start = time.monotonic()
    _, err = run.communicate(timeout=60)
    assert time.monotonic() - start < 10, 'the launcher took too long to name the plant'
    assert run.returncode == 1, err
    assert f'process {CONTROL_LOOP} (nodes plant, sensor, pid_hover, clik) exited with code 1' in err
    assert 'plant: stopped by a signal at step' in err
    assert not _nodes_alive(logs)


def test_the_smoke_campaign_with_a_graph_sample(tmp_path):
    # CI's campaign: the in-process runs on a local Dask cluster, then two of them through the
    # node graph with recording, whose scores must equal the in-process rows figure for figure.
    out = tmp_path / 'smoke'
    result = uam('campaign', 'config/campaigns/smoke.yaml', '--out', str(out), '--graph-sample', '2', timeout=600)
    assert result.returncode == 0, result.stdout + result.stderr
    assert '8 of 8 done, 0 errors' in result.stdout
    assert result.stdout.count('equals the in-process run') == 2, result.stdout
    report = uam('campaign', 'report', str(out), '--markdown', str(tmp_path / 'smoke.md'))
    assert report.returncode == 0, report.stderr
    assert '| fig08_vel vs fig12_acc | - | max error [mm] | 4 |' in (tmp_path / 'smoke.md').read_text()


STRAY = '''
import sys, time, rclpy
from rclpy.node import Node
from uam_interfaces.msg import ThrustCommand
from uam_sim.nodes.runtime import GRAPH_QOS
rclpy.init()
node = Node(sys.argv[1])
publisher = node.create_publisher(ThrustCommand, 'uam/thrust', GRAPH_QOS)
step = int(sys.argv[2])
end = time.monotonic() + 20
while time.monotonic() < end:
    if step >= 0 and publisher.get_subscription_count():
        message = ThrustCommand(actuation=[99.0, 0.0])
        message.header.stamp.sec, message.header.stamp.nanosec = divmod(step * 1_000_000, 1_000_000_000)
        publisher.publish(message)
        step = -1
    time.sleep(0.01)
'''


@pytest.mark.parametrize('name, step, reason', [
    # A node the graph does not know, silent: named by the plant's look at the graph.
    ('intruder', -1, "/uam/thrust has a publisher that is not the graph's: node /intruder"),
    # Impersonating the PID, with a command for a future step: refused at once by the plant or the
    # CLIK (lock-step) or the recorder (a hole), whichever takes it first.
    ('pid_hover', 100_000, 'step 100000 arrived'),
])
def test_a_stray_publisher_fails_the_run_at_once(tmp_path, name, step, reason):
    run, bag, logs = _running_graph(tmp_path)
    env = dict(os.environ, ROS_DOMAIN_ID=str(_domain_of(logs)), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    stray = subprocess.Popen([sys.executable, '-c', STRAY, name, str(step)], env=env)
    try:
        _, err = run.communicate(timeout=120)
    finally:
        stray.kill()
        stray.wait()
    assert run.returncode == 1, err
    assert reason in err
    assert not _nodes_alive(logs), 'processes left behind'


@pytest.mark.parametrize('node, options', [('recorder', ()), ('standard_topics', ('--standard',))])
def test_a_node_that_falls_behind_fails_the_run_saying_what_was_lost(tmp_path, node, options):
    # The recorder and the observer are outside the lock-step: slowed down, one falls more than the
    # QoS depth behind and its reader drops the oldest messages it has not taken. It must stop at
    # the first hole with a reason, not wait forever, time out later or record past it. It is
    # slowed, not frozen: stopped for 10 ms of every 12, its DDS threads still drain what arrives.
    # (A frozen reader makes Fast DDS's shared memory transport block the writers:
    # docs/architecture.md, "A slow reader and a frozen one".) The run is long enough that the hole
    # comes well before its end.
    run, bag, logs = _running_graph(tmp_path, '--set', 'trajectory.t_post=16.0', *options)
    slowed = _node_pid(logs, node)
    start = time.monotonic()
    with contextlib.suppress(ProcessLookupError):   # the node has exited
        while run.poll() is None and time.monotonic() - start < 60:
            os.kill(slowed, signal.SIGSTOP)
            time.sleep(0.010)
            os.kill(slowed, signal.SIGCONT)
            time.sleep(0.002)
    _, err = run.communicate(timeout=60)
    assert run.returncode == 1 and f'node {node} exited with code 1' in err, err
    assert re.search(r'step \d+ arrived where step \d+ was due \(\d+ messages lost', err), err
    assert not re.search(r'finished \d+ steps', _plant_log(logs).read_text()), 'the run went on to its end'
    # At once: long before the run's end (23 s simulated, which the plant's log shows it did not
    # reach) and before any watchdog; 15-17 s seen on a machine busy with other work.
    assert time.monotonic() - start < 20, 'the loss was not reported at once'
    assert not _nodes_alive(logs)
    # The bag is closed and holds every step before the hole, in order.
    steps = read_recording(bag).topics['uam/state']['step']
    assert (bag / 'metadata.yaml').exists() and len(steps) > 1000
    assert np.array_equal(steps, np.arange(len(steps)))


IMPULSE = '''
import sys, time, rclpy
from rclpy.node import Node
from uam_interfaces.msg import ImpulseRequest
from uam_sim.nodes.runtime import GRAPH_QOS
rclpy.init()
node = Node('experimenter')
publisher = node.create_publisher(ImpulseRequest, 'uam/impulse', GRAPH_QOS)
while publisher.get_subscription_count() < 2:   # the plant and the recorder
    time.sleep(0.01)
publisher.publish(ImpulseRequest(start=0.0, duration=1e-9, peak=1e4, profile='rectangular'))   # refused
publisher.publish(ImpulseRequest(start=0.0, duration=0.2, peak=12.0, direction=3.14159, profile='triangular'))
publisher.wait_for_all_acked(rclpy.duration.Duration(seconds=5.0))
'''


def test_a_live_impulse_is_recorded_and_replayed_bit_for_bit(tmp_path):
    run, bag, logs = _running_graph(tmp_path)
    env = dict(os.environ, ROS_DOMAIN_ID=str(_domain_of(logs)), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    subprocess.run([sys.executable, '-c', IMPULSE], env=env, check=True, timeout=60)
    out, err = run.communicate(timeout=300)
    assert run.returncode == 0, out + err
    # The refused request is said on the console of `uam run`, with the reason and the step.
    assert re.search(r'uam run: uam/impulse refused: impulse\.duration: 1e-09 s is shorter than one step; '
                     r'allowed \[0\.001, inf\) \(dt = 0\.001 s\); at step \d+', err), err
    recording = read_recording(bag)
    applied = recording.topics['uam/impulse_applied']
    assert len(applied['step']) == 1 and applied['peak'][0] == 12.0
    assert applied['start'][0] == pytest.approx((applied['step'][0] + 1) * 0.001)   # from the next step on
    assert len(recording.impulses) == 1
    assert 'impulse 0 at' in uam('score', str(bag)).stdout
    replay = tmp_path / 'replay'
    result = uam('run', '--replay', str(bag), '--in-process', '--out', str(replay))
    assert result.returncode == 0, result.stderr
    original, again = read_topics(bag), read_topics(replay)
    for topic, fields in original.items():
        if topic == 'uam/impulse_applied':
            continue     # a replay has the impulse in its scenario: nothing is live
        for name, values in fields.items():
            np.testing.assert_array_equal(again[topic][name], values, err_msg=f'{topic}.{name}')
    assert np.max(np.abs(again['uam/disturbance']['ee_force'])) > 1.0
