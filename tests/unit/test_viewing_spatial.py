"""Viewing a spatial run (docs/viewing.md): the spatial model's URDF frames are its own kinematics and
pinocchio's forward kinematics of its URDF; `uam export` of a short spatial_hover run is read by rosbags,
its /tf reaches every URDF link from `world`, its joint_states name the URDF's movable joints and its
poses, error and force are the recorded ones in 3D; `uam animate` draws a chosen projection and refuses
one the model cannot show; the live view serves its frames and poses; a model without the viewing
methods is refused by name."""

from __future__ import annotations

import math
import types
import xml.etree.ElementTree as ElementTree
from pathlib import Path

import numpy as np
import pytest
from rosbags.rosbag2 import Reader
from rosbags.typesys import Stores, get_typestore

from uam_bringup.analysis.bag_reader import read_recording
from uam_bringup.configuration.run_info import RunInfo
from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.export.animation import animate
from uam_bringup.export.bag import write_bag
from uam_bringup.export.standard import export
from uam_bringup.running.runner import run_scenario
from uam_sim import topics as contract
from uam_sim.models.base import WORLD, FrameTrack, world_placements
from uam_sim.models.spatial.model import SpatialModel
from uam_sim.models.spatial.params import ArmJoint, SpatialArm, SpatialParams, octocopter_rotors
from uam_sim.params import ParameterError, UamParams, WindParams
from uam_sim.recording import live, standard
from uam_sim.recording.bag import message_dir, project_typestore

ROOT = Path(__file__).resolve().parents[2]
SHORT = ('trajectory.t_path=0.3', 'trajectory.t_post=0.2')     # 0.5 s: 501 states


def random_vehicle(rng: np.random.Generator, n: int) -> SpatialParams:
    """The octocopter's rotors and a random n-joint arm: arbitrary origins, rpy and axes, every other joint
    prismatic, a turned mount and an end-effector off the last link's axes."""
    joints = []
    for i in range(n):
        axis = rng.normal(size=3)
        joints.append(ArmJoint(name=f'joint_{i + 1}', kind='prismatic' if i % 2 else 'revolute',
                               xyz=tuple(rng.uniform(-0.2, 0.2, 3)), rpy=tuple(rng.uniform(-math.pi, math.pi, 3)),
                               axis=tuple(axis / np.linalg.norm(axis))))
    arm = SpatialArm(tuple(joints), mount_xyz=tuple(rng.uniform(-0.1, 0.1, 3)),
                     mount_rpy=tuple(rng.uniform(-math.pi, math.pi, 3)), ee=tuple(rng.uniform(-0.2, 0.2, 3)))
    return SpatialParams(rotors=octocopter_rotors(), arm=arm)


def random_states(rng: np.random.Generator, n: int, count: int) -> tuple[np.ndarray, np.ndarray]:
    quaternions = rng.normal(size=(count, 4))
    poses = np.hstack([rng.uniform(-1.0, 1.0, (count, 3)), quaternions / np.linalg.norm(quaternions, axis=1)[:, None]])
    return poses, rng.uniform(-math.pi, math.pi, (count, n))


def urdf_links_and_joints(text: str) -> tuple[set[str], list[str]]:
    """The URDF's links and its movable joints in order."""
    robot = ElementTree.fromstring(text)
    return ({link.get('name', '') for link in robot.findall('link')},
            [joint.get('name', '') for joint in robot.findall('joint') if joint.get('type') != 'fixed'])


def assert_tree_complete(tracks: list[tuple[str, str]], links: set[str]) -> None:
    """Each parent placed before its children, from `world`, and every URDF link reached."""
    reached = {WORLD}
    for parent, child in tracks:
        assert parent in reached, (parent, child)
        reached.add(child)
    assert reached == links | {WORLD}


@pytest.mark.parametrize('n', [1, 2, 3, 6])
def test_the_spatial_frames_are_the_model_and_its_urdf(n):
    rng = np.random.default_rng(240 + n)
    model = SpatialModel(UamParams(model='spatial'), random_vehicle(rng, n))
    poses, qs = random_states(rng, n, 20)
    tracks = model.frames(poses, qs)
    links, movable = urdf_links_and_joints(model.description(WindParams()))
    assert_tree_complete([(t.parent, t.child) for t in tracks], links)
    assert list(model.joint_names()) == movable
    placed = world_placements(tracks)
    orientation = model.ee_orientation(poses, qs)
    for k, (pose, q) in enumerate(zip(poses, qs, strict=True)):
        terms = model.terms(pose, q)
        np.testing.assert_allclose(placed['end_effector'][0][k], terms.ee, rtol=0, atol=1e-12)
        np.testing.assert_allclose(placed['base_link'][0][k], pose[:3], rtol=0, atol=0)
    np.testing.assert_allclose(world_placements([FrameTrack(WORLD, 'ee', np.zeros((20, 3)), orientation)])['ee'][1],
                               placed['end_effector'][1], rtol=0, atol=1e-12)
    pin = pytest.importorskip('pinocchio')
    oracle = pin.buildModelFromXML(model.description(WindParams()), pin.JointModelFreeFlyer())
    data = oracle.createData()
    for k, (pose, q) in enumerate(zip(poses, qs, strict=True)):
        pin.framesForwardKinematics(oracle, data, np.concatenate([pose[:3], pose[4:7], pose[3:4], q]))
        for frame in links:
            expected = data.oMf[oracle.getFrameId(frame)]
            np.testing.assert_allclose(placed[frame][0][k], expected.translation, rtol=0, atol=1e-12, err_msg=frame)
            np.testing.assert_allclose(placed[frame][1][k], expected.rotation, rtol=0, atol=1e-12, err_msg=frame)


@pytest.fixture(scope='module')
def exported(tmp_path_factory):
    """A short spatial_hover run (wind, noise, the arm swinging), as the in-process bag, and its export."""
    folder = tmp_path_factory.mktemp('spatial')
    scenario = load_scenario(ROOT / 'config/scenarios/spatial_hover.yaml', list(SHORT))
    record = run_scenario(scenario)
    bag = write_bag(folder / 'run', record.topics, RunInfo(scenario))
    return record, bag, export(bag, folder / 'standard', tf_rate=100.0)


def test_the_spatial_export_holds_the_run_in_3d(exported):
    record, bag, out = exported
    store = get_typestore(Stores.ROS2_KILTED)
    found: dict[str, list[bytes]] = {}
    with Reader(out) as reader:                     # rosbags reads it
        for connection, _, data in reader.messages():
            found.setdefault(connection.topic, []).append(bytes(data))
    original: dict[str, list[bytes]] = {}
    with Reader(bag) as reader:
        for connection, _, data in reader.messages():
            original.setdefault(connection.topic, []).append(bytes(data))
    for topic, payloads in original.items():
        assert found[topic] == payloads, topic                    # the recording kept, byte for byte
    steps = record.scenario.steps + 1
    for topic in contract.STANDARD_STEPPED:
        assert len(found[topic.bag_name]) == steps, topic.name
    description = store.deserialize_cdr(found[contract.ROBOT_DESCRIPTION.bag_name][0], 'std_msgs/msg/String').data
    model = SpatialModel(record.scenario.plant)
    assert description == model.description(record.scenario.wind)
    links, movable = urdf_links_and_joints(description)
    state, reference = record.topics[contract.STATE.name], record.topics[contract.EE_REFERENCE.name]
    joints = [store.deserialize_cdr(data, contract.JOINT_STATES.msgtype) for data in found['/joint_states']]
    assert {tuple(j.name) for j in joints} == {tuple(movable)} and movable == ['joint_1', 'joint_2']
    np.testing.assert_array_equal([j.position for j in joints], state['q'])
    np.testing.assert_array_equal([j.velocity for j in joints], state['dq'])
    np.testing.assert_array_equal([j.effort for j in joints], state['tau'])
    poses = [store.deserialize_cdr(data, contract.EE_POSE.msgtype).pose for data in found['/uam/ee_pose']]
    np.testing.assert_array_equal([(p.position.x, p.position.y, p.position.z) for p in poses], state['ee_position'])
    np.testing.assert_array_equal([(p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w)
                                   for p in poses], model.ee_orientation(state['base_pose'], state['q']))
    errors = [store.deserialize_cdr(data, contract.EE_ERROR.msgtype).vector for data in found['/uam/ee_error']]
    np.testing.assert_array_equal([(e.x, e.y, e.z) for e in errors], state['ee_position'] - reference['position'])
    wrench = [store.deserialize_cdr(data, contract.EE_WRENCH.msgtype).wrench.force for data in found['/uam/ee_wrench']]
    np.testing.assert_array_equal([(f.x, f.y, f.z) for f in wrench],
                                  record.topics[contract.DISTURBANCE.name]['ee_force'])
    tfs = [store.deserialize_cdr(data, contract.TF.msgtype).transforms for data in found['/tf']]
    assert len(tfs) == (steps - 1) // 10 + 1
    for k, transforms in zip(range(0, steps, 10), tfs, strict=True):
        assert_tree_complete([(t.header.frame_id, t.child_frame_id) for t in transforms], links)
        placed = world_placements([FrameTrack(t.header.frame_id, t.child_frame_id,
                                              np.array([[t.transform.translation.x, t.transform.translation.y,
                                                         t.transform.translation.z]]),
                                              np.array([[t.transform.rotation.x, t.transform.rotation.y,
                                                         t.transform.rotation.z, t.transform.rotation.w]]))
                                   for t in transforms])
        # The end-effector placed by /tf is the plant's recorded one.
        np.testing.assert_allclose(placed['end_effector'][0][0], state['ee_position'][k], rtol=0, atol=1e-12)
    markers = [store.deserialize_cdr(data, contract.MARKERS.msgtype).markers for data in found['/uam/markers']]
    path, trace = markers[-1]
    np.testing.assert_array_equal([(p.x, p.y, p.z) for p in path.points], reference['position'][::10])
    np.testing.assert_array_equal([(p.x, p.y, p.z) for p in trace.points], state['ee_position'][::10])


@pytest.mark.parametrize('view', ['xz', 'xy', 'yz', '3d'])
def test_a_spatial_animation_in_a_chosen_view(exported, tmp_path, view):
    image = pytest.importorskip('PIL.Image')
    out = animate(read_recording(exported[1]), tmp_path / 'run.gif', fps=4.0, view=view)
    with image.open(out) as gif:
        assert gif.n_frames == 3 and gif.size[0] > 200      # 0.5 s at 4 frames a second
    with pytest.raises(ParameterError, match=r"--view: 'side' is not one of xz, xy, yz, 3d"):
        animate(read_recording(exported[1]), tmp_path / 'run.gif', view='side')


def test_a_planar_run_is_not_drawn_in_a_view_it_has_no_axis_of(tmp_path):
    scenario = load_scenario(ROOT / 'config/scenarios/fig12_acc.yaml',
                             ['trajectory.t_path=0.05', 'trajectory.t_post=0'])
    bag = write_bag(tmp_path / 'run', run_scenario(scenario).topics, RunInfo(scenario))
    with pytest.raises(ParameterError, match=r'--view: xy: the planar model moves in x-z only; its view is xz'):
        animate(read_recording(bag), tmp_path / 'run.gif', view='xy')


def test_a_model_without_the_viewing_methods_is_refused(monkeypatch):
    monkeypatch.setattr(standard, 'make_model', lambda params: types.SimpleNamespace(frames=lambda *a: []))
    with pytest.raises(ParameterError, match=r"plant.model: 'planar' lacks what the standard topics.*"
                                             r'\(joint_names, joint_state, base_effort, ee_orientation, arm_frames'):
        standard.check_drawn(UamParams())


class _Log:
    def __init__(self) -> None:
        self.logged: list[tuple[object, int]] = []

    def log(self, data: object, log_time: int) -> None:
        self.logged.append((data, log_time))


def test_the_live_view_serves_the_spatial_frames_and_poses(monkeypatch):
    # foxglove's messages have no accessors: the tracks the view turns into FrameTransforms are kept instead.
    monkeypatch.setattr(live, '_frame_transform', lambda stamp, track: track)
    monkeypatch.setattr(live, 'FrameTransforms', lambda transforms: transforms)
    params = UamParams(model='spatial')
    store = project_typestore(message_dir())
    view = live.LiveView(0, store, {topic: topic.bag_name for topic in live.FORWARDED}, params, 1, lambda fields: None)
    try:
        view.tracking = {topic: _Log() for topic in contract.EE_TRACKING}
        view.tf, view.markers = _Log(), _Log()      # type: ignore[assignment]
        rng = np.random.default_rng(24)
        (pose,), (q,) = random_states(rng, 2, 1)
        model = SpatialModel(params)
        ee, reference, stamp = model.terms(pose, q).ee, np.array([0.1, 0.02, -0.5]), 7_000_000
        view.reference(stamp, reference)
        view.state(stamp, pose, q, ee)
        expected = standard.StandardMessages(store, params).tracking(stamp, pose, q, ee, reference)
        assert [(topic, view.tracking[topic].logged) for topic, _ in expected] == [
            (topic, [(data, stamp)]) for topic, data in expected]
        (tracks, _), = view.tf.logged
        links, _ = urdf_links_and_joints(model.description(WindParams()))
        assert_tree_complete([(t.parent, t.child) for t in tracks], links)
        np.testing.assert_allclose(world_placements(tracks)['end_effector'][0][0], ee, rtol=0, atol=1e-12)
        (markers, _), = view.markers.logged
        path, _ = store.deserialize_cdr(markers, contract.MARKERS.msgtype).markers
        assert [(p.x, p.y, p.z) for p in path.points] == [tuple(reference)]
    finally:
        view.close()
