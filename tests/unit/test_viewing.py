"""Viewing runs (docs/viewing.md). `uam export`: the URDF's frames over a run are the plant's
kinematics (pinocchio on the URDF, the project's recursion), the exported topics hold the
recorded numbers, every recorded message is kept byte for byte, and evo reads the poses and
gives the translation RMSE `uam score` gives. `uam animate`: one frame per 1/fps of the run.
The Foxglove layout plots the true end-effector error, labels the CLIK's estimate as such, and
names only topics the live view serves; `uam run --live` prints the viewer's address."""

from __future__ import annotations

import hashlib
import json
import re
import socket
import subprocess
import sys
import types
import zipfile
from pathlib import Path

import numpy as np
import pytest
from foxglove.websocket import StatusLevel
from rosbags.rosbag2 import Reader
from rosbags.typesys import Stores, get_typestore

from uam_bringup.analysis.bag_reader import read_recording
from uam_bringup.analysis.score import score_recording
from uam_bringup.cli.main import main
from uam_bringup.configuration.run_info import RunInfo
from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.export.animation import animate
from uam_bringup.export.bag import write_bag
from uam_bringup.export.foxglove_layout import ESTIMATED_ERROR, FILES, TRUE_ERROR, layout_json
from uam_bringup.export.standard import export
from uam_bringup.running.runner import run_scenario
from uam_sim import topics as contract
from uam_sim.models.base import FrameTrack
from uam_sim.models.planar.frames import frame_tracks
from uam_sim.models.planar.newton_euler import positions
from uam_sim.models.planar.urdf import WORLD, joint_names, link_names, urdf
from uam_sim.params import ParameterError
from uam_sim.recording import live
from uam_sim.recording.bag import message_dir, project_typestore
from uam_sim.recording.live import REFUSED_STATUS, LiveView, _Listener, impulse_request
from uam_sim.recording.standard import StandardMessages

from model_states import params_for, random_state

ROOT = Path(__file__).resolve().parents[2]


def world_placements(tracks: list[FrameTrack]) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Each frame's (position (N, 3), rotation matrices (N, 3, 3)) in world, composed along the tree."""
    def matrix(q: np.ndarray) -> np.ndarray:
        x, y, z, w = q.T
        return np.stack([np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
                         np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
                         np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1)], -2)
    steps = len(tracks[0].translation)
    placed = {WORLD: (np.zeros((steps, 3)), np.tile(np.eye(3), (steps, 1, 1)))}
    for track in tracks:
        position, rotation = placed[track.parent]
        placed[track.child] = (position + np.einsum('nij,nj->ni', rotation, track.translation),
                               rotation @ matrix(track.rotation))
    return placed


@pytest.mark.parametrize('n', [2, 3])
def test_the_frames_are_the_urdf_and_the_plant(n):
    pin = pytest.importorskip('pinocchio')
    params = params_for(n)
    model = pin.buildModelFromXML(urdf(params))
    data = model.createData()
    rng = np.random.default_rng(70 + n)
    states = [random_state(rng, n)[:2] for _ in range(20)]
    placed = world_placements(frame_tracks(params, np.array([s[0] for s in states]), np.array([s[1] for s in states])))
    for k, (base_pose, q) in enumerate(states):
        pin.framesForwardKinematics(model, data, np.concatenate([base_pose, q]))
        for frame in (*link_names(n), 'end_effector'):
            expected = data.oMf[model.getFrameId(frame)]
            np.testing.assert_allclose(placed[frame][0][k], expected.translation, rtol=0, atol=1e-12)
            np.testing.assert_allclose(placed[frame][1][k], expected.rotation, rtol=0, atol=1e-12)
        tip = positions(params, base_pose, q).ee
        np.testing.assert_allclose(placed['end_effector'][0][k], [tip[0], 0.0, tip[1]], rtol=0, atol=1e-12)


@pytest.fixture(scope='module')
def exported(tmp_path_factory):
    """A short Fig 10 run with its 12 N push, as the in-process bag, and its export."""
    folder = tmp_path_factory.mktemp('export')
    scenario = load_scenario(ROOT / 'config/scenarios/fig10_vel_impulse.yaml', [
        'trajectory.t_path=0.3', 'trajectory.t_post=0.4', 'impulses=[{start: 0.35, duration: 0.2, peak: 12.0}]'])
    record = run_scenario(scenario)
    bag = write_bag(folder / 'run', record.topics, RunInfo(scenario))
    return record, bag, export(bag, folder / 'standard', tf_rate=100.0)


def messages(bag: Path) -> dict[str, list[tuple[int, bytes]]]:
    found: dict[str, list[tuple[int, bytes]]] = {}
    with Reader(bag) as reader:
        for connection, stamp, data in reader.messages():
            found.setdefault(connection.topic, []).append((stamp, bytes(data)))
    return found


def test_the_export_holds_the_run_and_its_standard_topics(exported):
    record, bag, out = exported
    original, new = messages(bag), messages(out)
    for topic, payloads in original.items():
        assert new[topic] == payloads, topic                      # byte for byte, in order
    steps = record.scenario.steps + 1
    assert {topic.bag_name for topic in contract.STANDARD} <= set(new)
    for topic in contract.STANDARD_STEPPED:
        assert len(new[topic.bag_name]) == steps, topic.name
    assert len(new[contract.TF.bag_name]) == (steps - 1) // 10 + 1    # 100 Hz at dt = 1 ms
    store = get_typestore(Stores.ROS2_KILTED)
    description = store.deserialize_cdr(new[contract.ROBOT_DESCRIPTION.bag_name][0][1], 'std_msgs/msg/String')
    assert description.data == urdf(record.scenario.plant, record.scenario.wind)
    state = record.topics[contract.STATE.name]
    joints = [store.deserialize_cdr(data, contract.JOINT_STATES.msgtype) for _, data in new['/joint_states']]
    assert joints[0].name == list(joint_names(2))
    np.testing.assert_array_equal([j.position for j in joints], np.hstack([state['base_pose'], state['q']]))
    np.testing.assert_array_equal([j.effort[3:] for j in joints], state['tau'])
    thrust = record.topics[contract.THRUST.name]
    assert joints[5].effort[2] == thrust['actuation'][4, 1]                   # the moment of the interval ending there
    wrench = [store.deserialize_cdr(data, contract.EE_WRENCH.msgtype).wrench.force for _, data in new['/uam/ee_wrench']]
    np.testing.assert_array_equal([(f.x, f.z) for f in wrench], record.topics[contract.DISTURBANCE.name]['ee_force'])
    assert max(abs(f.x) for f in wrench) == pytest.approx(12.0, rel=1e-3)
    markers = [store.deserialize_cdr(data, contract.MARKERS.msgtype).markers for _, data in new['/uam/markers']]
    assert len(markers) == (steps - 1) // 100 + 1                        # 10 Hz
    path, trace = markers[-1]
    reference = record.topics[contract.EE_REFERENCE.name]['position']
    np.testing.assert_array_equal([(p.x, p.z) for p in path.points], reference[::10])
    np.testing.assert_array_equal([(p.x, p.z) for p in trace.points], state['ee_position'][::10])
    # The true error: the recorded end-effector less its recorded reference, (x, 0, z) in world.
    errors = [store.deserialize_cdr(data, contract.EE_ERROR.msgtype) for _, data in new[contract.EE_ERROR.bag_name]]
    assert {e.header.frame_id for e in errors} == {WORLD}
    np.testing.assert_array_equal([(e.vector.x, e.vector.z) for e in errors], state['ee_position'] - reference)
    assert {e.vector.y for e in errors} == {0.0}
    tf = store.deserialize_cdr(new['/tf'][3][1], contract.TF.msgtype)
    assert [(t.header.frame_id, t.child_frame_id) for t in tf.transforms][-1] == ('link_2', 'end_effector')
    assert tf.transforms[0].header.stamp.nanosec == 30_000_000


# The sha256 of every exported message (topic, stamp, CDR, in the bag's order) of the `exported` run but its
# run info (which grows as the scenario gains keys), as uam export wrote it before the standard topics
# asked the plant model (PlantModel.frames and the rest): the planar bags keep their bytes.
PLANAR_EXPORT_SHA256 = '546b4128593664933a1b51241be7a51757f31884305966ff233c0d4e23cd6842'


def test_the_planar_export_keeps_its_bytes(exported):
    digest = hashlib.sha256()
    with Reader(exported[2]) as reader:
        for connection, stamp, data in reader.messages():
            if connection.topic != contract.RUN_INFO.bag_name:
                digest.update(f'{connection.topic} {stamp} '.encode() + bytes(data))
    assert digest.hexdigest() == PLANAR_EXPORT_SHA256


def test_evo_reads_the_poses_and_agrees_with_uam_score(exported, tmp_path):
    record, _, out = exported
    results = tmp_path / 'ape.zip'
    evo_ape = Path(sys.executable).parent / 'evo_ape'     # evo's own command, installed beside this Python
    done = subprocess.run([str(evo_ape), 'bag2', str(out), '/uam/ee_pose_reference',
                           '/uam/ee_pose', '--save_results', str(results)], capture_output=True, text=True,
                          timeout=300, env={'HOME': str(tmp_path), 'PATH': '/usr/bin:/bin', 'MPLBACKEND': 'Agg'})
    assert done.returncode == 0, done.stdout + done.stderr
    with zipfile.ZipFile(results) as archive:
        stats = json.loads(archive.read('stats.json'))
    assert stats['rmse'] == pytest.approx(score_recording(record.recording()).phases['whole'].rmse, rel=0, abs=1e-9)


def test_an_animation_of_the_run(exported, tmp_path):
    image = pytest.importorskip('PIL.Image')
    record, bag, _ = exported
    out = animate(read_recording(bag), tmp_path / 'run.gif', fps=20.0, speed=1.0)
    with image.open(out) as gif:
        assert gif.n_frames == int(record.scenario.duration * 20) + 1 and gif.size[0] > 200
    with pytest.raises(ParameterError, match=r'--out: run.avi must end in .gif or .mp4'):
        animate(read_recording(bag), tmp_path / 'run.avi')
    with pytest.raises(ParameterError, match=r'--fps: 0 is outside the allowed range \[1, 60\]'):
        animate(read_recording(bag), tmp_path / 'run.gif', fps=0.0)


@pytest.mark.parametrize('model', sorted(FILES))
def test_the_shipped_foxglove_layout_is_the_generated_one(model):
    shipped = (ROOT / 'config/foxglove' / FILES[model]).read_text()
    assert shipped == layout_json(model), f'regenerate: uam layout --model {model} > config/foxglove/{FILES[model]}'
    known = {topic.bag_name for topic in (*contract.RECORDED, *contract.STANDARD)}
    found = layout_topics(shipped)
    assert found and found <= known, found - known


def layout_topics(text: str) -> set[str]:
    """The topics a layout's JSON names (a topic, or a message path on one)."""
    return set(re.findall(r'"(/[a-z_/]+)(?:\.[a-z_\[\]0-9.]+)?"', json.dumps(json.loads(text))))


@pytest.mark.parametrize('data, message', [
    (b'{"start": 1.0, "peak": true}', 'impulse.peak: expected a number, got True'),   # before: 1.0 N
    (b'{"start": 1.0, "peek": 12}', "unknown field 'peek'; allowed: start, duration"),   # before: ignored
    (b'{"profile": 3}', 'impulse.profile: expected text, got 3'),
    (b'[1, 2]', 'expected a JSON object'),
    (b'\xff', 'not JSON'),
])
def test_a_live_impulse_request_of_the_wrong_shape_is_refused_naming_the_field(data, message):
    with pytest.raises(ParameterError, match=re.escape(message)):
        impulse_request(data)
    assert impulse_request(b'{"header": {}, "start": 1, "peak": 12, "profile": "half_sine"}') == {
        'start': 1.0, 'peak': 12.0, 'profile': 'half_sine'}


def _plots(layout: dict) -> dict[str, list[dict]]:
    """The layout's plot panels: title -> series."""
    found: dict[str, list[dict]] = {}

    def walk(item: object) -> None:
        if isinstance(item, dict):
            if item.get('type') == 'Plot' or ('paths' in item.get('config', {})):
                found[item['title']] = item['config']['paths']
            for value in item.values():
                walk(value)
        elif isinstance(item, list):
            for value in item:
                walk(value)
    walk(layout)
    return found


def test_the_layout_plots_the_true_error_and_labels_the_estimate():
    plots = _plots(json.loads(layout_json()))
    error = contract.EE_ERROR.bag_name
    assert [(s['value'], s['label']) for s in plots[TRUE_ERROR]] == [(f'{error}.vector.x', 'x'),
                                                                      (f'{error}.vector.z', 'z')]
    assert [s['value'] for s in plots[ESTIMATED_ERROR]] == [f'{contract.CLIK_STATUS.bag_name}.error_norm']
    assert 'estimate' in ESTIMATED_ERROR and 'true' in TRUE_ERROR
    # The estimate is plotted nowhere else.
    assert [title for title, series in plots.items() if any('error_norm' in s['value'] for s in series)] == [
        ESTIMATED_ERROR]


def test_the_layout_names_only_what_the_live_view_serves():
    served = {topic.bag_name for topic in (*live.SERVED, *live.TAKEN)}
    named = layout_topics(layout_json())
    assert {contract.EE_POSE.bag_name, contract.EE_POSE_REFERENCE.bag_name, contract.EE_ERROR.bag_name} <= named
    assert named <= served, named - served


class _Log:
    def __init__(self) -> None:
        self.logged: list[tuple[bytes, int]] = []

    def log(self, data: bytes, log_time: int) -> None:
        self.logged.append((bytes(data), log_time))


@pytest.mark.parametrize('reference_first', [True, False])
def test_the_live_view_serves_the_end_effector_poses_and_true_error(reference_first):
    params = params_for(2)
    store = project_typestore(message_dir())
    names = {topic: topic.bag_name for topic in live.FORWARDED}
    view = live.LiveView(0, store, names, params, 1, lambda fields: None)
    try:
        view.tracking = {topic: _Log() for topic in contract.EE_TRACKING}
        base_pose, q = np.array([0.1, 1.0, 0.05]), np.array([-0.6, 1.2])
        ee, reference, stamp = np.array([0.5, 0.6]), np.array([0.51, 0.58]), 7_000_000
        if reference_first:
            view.reference(stamp, reference)
        view.state(stamp, base_pose, q, ee)
        if not reference_first:
            view.reference(stamp, reference)
        expected = StandardMessages(store, params).tracking(stamp, base_pose, q, ee, reference)
        assert [(topic, view.tracking[topic].logged) for topic, _ in expected] == [
            (topic, [(data, stamp)]) for topic, data in expected]
        error = store.deserialize_cdr(expected[-1][1], contract.EE_ERROR.msgtype).vector
        assert (error.x, error.y, error.z) == pytest.approx((-0.01, 0.0, 0.02), abs=1e-15)
    finally:
        view.close()


class _Started(Exception):
    pass


def test_a_live_run_prints_the_viewer_address_on_stderr(capsys, tmp_path, monkeypatch):
    # The graph is not started (ROS is not importable here): the launcher stops at its start.
    def run_graph(*args, **kwargs):
        raise _Started
    monkeypatch.setitem(sys.modules, 'uam_bringup.running.launcher', types.SimpleNamespace(run_graph=run_graph))
    with socket.socket() as probe:
        probe.bind(('127.0.0.1', 0))
        port = probe.getsockname()[1]
    with pytest.raises(_Started):
        main(['run', 'fig12_acc', '--live', str(port), '--out', str(tmp_path / 'bag')])
    lines = [line for line in capsys.readouterr().err.splitlines() if live.address(port) in line]
    assert len(lines) == 1 and lines[0].startswith('uam run: live view for Foxglove on ws://127.0.0.1:')


def test_a_refused_request_is_told_to_the_foxglove_clients():
    """Before: a malformed request was refused in the recorder's log only; now every client gets an
    error status naming the field (Foxglove shows it in its Problems panel)."""
    statuses, taken = [], []

    class Server:
        def publish_status(self, message, level, id=None):
            statuses.append((message, level, id))

    view = types.SimpleNamespace(server=Server(), on_impulse=taken.append)
    view.refused = lambda reason: LiveView.refused(view, reason)
    listener = _Listener(view)
    client, channel = types.SimpleNamespace(id=7), types.SimpleNamespace(id=1, topic=contract.IMPULSE.bag_name)
    listener.on_client_advertise(client, channel)
    listener.on_message_data(client, 1, b'{"peak": true}')
    assert not taken and len(statuses) == 1
    message, level, status_id = statuses[0]
    assert message.startswith('/uam/impulse refused: impulse.peak: expected a number') and level == StatusLevel.Error
    assert status_id == REFUSED_STATUS   # one status for refusals: a new one replaces it
    listener.on_message_data(client, 1, b'{"start": 1.0, "peak": 12}')
    assert taken == [{'start': 1.0, 'peak': 12.0}] and len(statuses) == 1
