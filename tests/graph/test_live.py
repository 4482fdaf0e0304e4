"""Live views of a graph run. `uam run --live`: a WebSocket client speaking Foxglove's protocol
gets the channels, the frame transforms, the URDF and the run's messages while the run goes on,
and an impulse it publishes on /uam/impulse reaches the plant and the bag. `uam run --standard`:
the standard topics are recorded, and equal those of an export, for the planar and the spatial model."""

from __future__ import annotations

import json
import os
import socket
import struct
import subprocess
import sys
import time

import pytest
from rosbags.rosbag2 import Reader

from uam_bringup.analysis.bag_reader import read_recording
from uam_bringup.export.standard import standard_messages
from uam_sim.recording.bag import message_dir, project_typestore
from uam_sim.topics import EE_TRACKING, STANDARD_STEPPED

websockets = pytest.importorskip('websockets.sync.client')

# As a user types it in Foxglove's Publish panel: integers where they are whole.
IMPULSE = {'start': 0, 'duration': 0.1, 'peak': 5, 'direction': 3.141592653589793, 'profile': 'triangular'}
SERVER_MESSAGE, CLIENT_MESSAGE = 1, 1     # binary opcodes: server message data, client message data


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(('127.0.0.1', 0))
        return probe.getsockname()[1]


def connect(port: int, deadline: float):
    while time.monotonic() < deadline:
        try:
            return websockets.connect(f'ws://127.0.0.1:{port}', subprotocols=['foxglove.sdk.v1'], open_timeout=5)
        except OSError:
            time.sleep(0.2)
    pytest.fail('the live view did not open its port')


def test_the_live_view_serves_the_run_and_takes_an_impulse(tmp_path):
    port, bag = free_port(), tmp_path / 'bag'
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    run = subprocess.Popen([sys.executable, '-m', 'uam_bringup.cli', 'run', 'fig12_acc', '--live', str(port),
                            '--out', str(bag)], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        channels, received, payloads, sent, statuses = {}, {}, {}, False, []
        with connect(port, time.monotonic() + 120) as client:
            deadline = time.monotonic() + 60
            while time.monotonic() < deadline and not (sent and received.get('/tf', 0) > 100 and statuses):
                try:
                    message = client.recv(timeout=1)
                except TimeoutError:
                    continue
                if isinstance(message, str):
                    data = json.loads(message)
                    if data['op'] == 'status':
                        statuses.append(data)
                    if data['op'] == 'advertise':
                        channels.update({channel['id']: channel for channel in data['channels']})
                        client.send(json.dumps({'op': 'subscribe', 'subscriptions': [
                            {'id': channel['id'], 'channelId': channel['id']} for channel in data['channels']]}))
                elif message[0] == SERVER_MESSAGE:
                    # opcode, subscription id (uint32), log time (uint64), then the message
                    topic = channels[struct.unpack_from('<I', message, 1)[0]]['topic']
                    received[topic] = received.get(topic, 0) + 1
                    payloads.setdefault(topic, bytes(message[13:]))
                    if topic == '/tf' and received[topic] == 20:
                        client.send(json.dumps({'op': 'advertise', 'channels': [
                            {'id': 1, 'topic': '/uam/impulse', 'encoding': 'json',
                             'schemaName': 'uam_interfaces/msg/ImpulseRequest'}]}))
                        client.send(struct.pack('<BI', CLIENT_MESSAGE, 1) + json.dumps(IMPULSE).encode())
                        # well formed, but after the run's end: the plant refuses it, and the client hears why
                        client.send(struct.pack('<BI', CLIENT_MESSAGE, 1) + json.dumps({'start': 1e6}).encode())
                        sent = True
        out, err = run.communicate(timeout=300)
    finally:
        run.kill()
    assert run.returncode == 0, out + err
    by_topic = {channel['topic']: channel for channel in channels.values()}
    assert {'/uam/state', '/uam/ee_reference', '/uam/clik_status', '/tf', '/robot_description',
            '/uam/markers'} <= set(by_topic)
    assert by_topic['/uam/state']['encoding'] == 'cdr' and by_topic['/uam/state']['schemaEncoding'] == 'ros2msg'
    assert by_topic['/tf']['schemaName'] == 'foxglove.FrameTransforms'
    assert received['/tf'] > 100 and received['/uam/state'] > 100 and received['/robot_description'] >= 1
    assert b'end_effector' in payloads['/tf'] and b'<robot name="uam">' in payloads['/robot_description']
    assert received['/uam/markers'] >= 10 and b'end-effector trace' in payloads['/uam/markers']
    for topic in EE_TRACKING:      # the layout's poses and true error, as an export has them
        assert received[topic.bag_name] >= 90 and by_topic[topic.bag_name]['schemaName'] == topic.msgtype, topic
    assert f'uam run: live view for Foxglove on ws://127.0.0.1:{port}' in err
    applied = read_recording(bag).topics['uam/impulse_applied']
    assert len(applied['step']) == 1 and applied['peak'][0] == 5.0
    # The plant's refusal reached the client as an error status (Foxglove's Problems panel) and the console.
    assert [status['level'] for status in statuses] == [2], statuses
    assert statuses[0]['message'].startswith('uam/impulse refused: start 1e+06 s is not before the end of the run')
    assert 'uam/impulse refused: start 1e+06 s' in err


@pytest.mark.parametrize('scenario, extra, drawn', [
    ('fig10_vel_impulse', ['--set', 'impulses=[{start: 0.35, duration: 0.1, peak: 12.0}]'], b'link_2'),
    ('spatial_hover', [], b'rotor_1'),     # the spatial model: its frames from its own URDF
])
def test_the_standard_topics_live_are_those_of_an_export(tmp_path, scenario, extra, drawn):
    """`uam run --standard` (0.5 s, the planar and the spatial model): the standard_topics node's messages
    are recorded, one per step, and are byte for byte those `uam export` derives from the same bag."""
    bag = tmp_path / 'bag'
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    result = subprocess.run([sys.executable, '-m', 'uam_bringup.cli', 'run', scenario, '--standard',
                             '--set', 'trajectory.t_path=0.3', '--set', 'trajectory.t_post=0.2', *extra,
                             '--out', str(bag)], env=env, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stdout + result.stderr
    recorded: dict[str, list[tuple[int, bytes]]] = {}
    with Reader(bag) as reader:
        for connection, stamp, data in reader.messages():
            recorded.setdefault(connection.topic, []).append((stamp, bytes(data)))
    derived: dict[str, list[tuple[int, bytes]]] = {}
    for stamp, name, data in standard_messages(read_recording(bag), project_typestore(message_dir())):
        derived.setdefault(name, []).append((stamp, data))
    for topic in STANDARD_STEPPED:
        assert len(recorded[topic.bag_name]) == 501, topic.name
        assert recorded[topic.bag_name] == derived[topic.bag_name], topic.name
    assert drawn in derived['/tf'][0][1]


def test_a_taken_live_port_is_named_before_anything_starts(tmp_path):
    with socket.socket() as taken:
        taken.bind(('127.0.0.1', 0))
        taken.listen()
        port = taken.getsockname()[1]
        result = subprocess.run([sys.executable, '-m', 'uam_bringup.cli', 'run', 'fig12_acc', '--live', str(port),
                                 '--out', str(tmp_path / 'bag')], capture_output=True, text=True, timeout=120)
    assert result.returncode == 2
    assert f'--live: port {port} on 127.0.0.1 is taken' in result.stderr
    assert not (tmp_path / 'bag').exists()
