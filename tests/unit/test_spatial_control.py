"""The spatial plant's base controller, sensor and run (uam_sim.control.spatial_pid, the sensor's
displacement of a quaternion pose, the in-process runner on plant.model: spatial): in the x-z plane
each reduces to the planar one; out of it, each does what its own equations say."""

from __future__ import annotations

import math

import numpy as np
import pytest

from uam_bringup.analysis.judgement import judge
from uam_bringup.analysis.score import score_recording
from uam_bringup.configuration.paths import scenario_dir
from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.running.runner import run_scenario
from uam_sim.control.pid_hover import PidGains, PidHover
from uam_sim.control.spatial_pid import SpatialPid
from uam_sim.models.registry import make_model
from uam_sim.models.spatial.model import SpatialModel, pitch_pose
from uam_sim.models.spatial.params import SpatialParams
from uam_sim.models.spatial.rotations import quaternion_rpy
from uam_sim.models.start import InitialCondition, InitialParams
from uam_sim.params import NoiseParams, ParameterError, UamParams
from uam_sim.sensors.noise import BaseSensor

DT = 1e-3


@pytest.mark.parametrize('control_x', [False, True])
def test_in_the_plane_the_spatial_pid_commands_what_the_planar_pid_does(control_x):
    """U1 equal, tau_y = -U2, no roll or yaw torque, step after step (the integrals included), for
    in-plane states wandering about the start."""
    gains = PidGains(control_x=control_x)
    planar = PidHover(gains, 47.0, 0.3, z_ref=-0.1, pitch_ref=0.02, x_ref=0.05)
    start = InitialCondition(pitch_pose(0.05, -0.1, 0.02), np.zeros(2), np.array([47.0, 0.0, -0.3, 0.0]))
    spatial = SpatialPid(gains, start.actuation, start.base_pose)
    rng = np.random.default_rng(4)
    for _ in range(200):
        x, z, pitch = np.array([0.05, -0.1, 0.0]) + np.array([0.1, 0.1, 0.3]) * rng.standard_normal(3)
        vx, vz, rate = rng.standard_normal(3)
        flat = planar.update((x, z, pitch), (vx, vz, rate), DT).actuation
        wrench = spatial.update(pitch_pose(x, z, pitch), (vx, 0.0, vz, 0.0, -rate, 0.0), DT).actuation
        np.testing.assert_allclose(wrench, [flat[0], 0.0, -flat[1], 0.0], rtol=1e-12, atol=1e-12)


def test_roll_and_yaw_errors_are_pushed_back_and_yaw_wraps():
    level = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0])
    pid = SpatialPid(PidGains(ki_roll=0.0, ki_yaw=0.0), np.zeros(4), level)
    rolled = np.array([0.0, 0.0, 0.0, math.cos(0.05), math.sin(0.05), 0.0, 0.0])   # roll +0.1 rad about x
    assert pid.update(rolled, np.zeros(6), DT).actuation[1] == pytest.approx(-40.0 * 0.1)
    # yaw 3.1 rad seen from a reference at -3.1 rad is 0.083 rad past it, not 6.2 rad short
    pid = SpatialPid(PidGains(ki_yaw=0.0), np.zeros(4), [0, 0, 0, math.cos(-1.55), 0, 0, math.sin(-1.55)])
    yawed = np.array([0.0, 0.0, 0.0, math.cos(1.55), 0.0, 0.0, math.sin(1.55)])
    assert pid.update(yawed, np.zeros(6), DT).actuation[3] == pytest.approx(-80.0 * (6.2 - 2 * math.pi))


def test_the_spatial_pid_refuses_rotor_actuation():
    model = SpatialModel(UamParams(), SpatialParams.from_planar(UamParams(), actuation='rotors'))
    with pytest.raises(ParameterError, match='plant.actuation: the spatial PID commands the body wrench'):
        SpatialPid.holding(model, PidGains(), model.initial_condition(InitialParams()))


def test_the_sensor_turns_the_attitude_by_a_small_rotation_of_the_angle_sigma():
    """The measured quaternion stays a unit one, and the rotation from the true attitude to it has
    noise.angle's sigma about each base axis; positions and rates get theirs."""
    model = SpatialModel(UamParams())
    params = NoiseParams()
    sensor = BaseSensor(params, 3, model, DT)
    pose = pitch_pose(0.1, -0.2, 0.3)
    samples = [sensor.measure(pose, np.zeros(6)) for _ in range(4000)]
    measured = np.array([s.base_pose for s in samples])
    np.testing.assert_allclose(np.linalg.norm(measured[:, 3:7], axis=1), 1.0, atol=1e-15)
    w, v = pose[3], -pose[4:7]                      # the rotation q_true^-1 q_measured, in base axes
    errors = []
    for m in measured[:, 3:7]:
        rw = w * m[0] - v @ m[1:]
        rv = w * m[1:] + m[0] * v + np.cross(v, m[1:])
        errors.append(2.0 * rv / rw)                # small angles: the rotation vector
    sigma = np.std(np.array(errors), axis=0)
    np.testing.assert_allclose(sigma, params.angle, rtol=0.06)
    np.testing.assert_allclose(np.std(measured[:, :3] - pose[:3], axis=0), params.position, rtol=0.06)
    twist = np.array([s.base_twist for s in samples])
    np.testing.assert_allclose(np.std(twist, axis=0), [params.velocity] * 3 + [params.angular_rate] * 3, rtol=0.06)


@pytest.mark.parametrize('scenario, extra', [
    ('fig12_acc', []), ('fig08_vel', []),
    ('fig14_acc_impulse', ['impulses.0.start=2.5']), ('fig10_vel_impulse', ['impulses.0.start=2.5'])])
def test_the_spatial_model_run_in_the_plane_reproduces_the_planar_run(scenario, extra):
    """The paper's scenarios without noise and wind (the spatial wind and noise have a y of their own),
    with their model error (Table 5 at its maximum, applied by each model to its own parameters) and
    their push, on both models, closed loop through the runner: the PID, each CLIK (three task rows for
    two joints: the least-squares branch, docs/controllers.md) and the plant. Planar numbers to
    rounding, the out-of-plane ones exactly zero."""
    common = ['noise.enabled=false', 'wind.enabled=false', 'trajectory.t_path=3.0', 'trajectory.t_post=0.5',
              *extra]
    path = scenario_dir() / f'{scenario}.yaml'
    flat = run_scenario(load_scenario(path, common)).topics['uam/state']
    space = run_scenario(load_scenario(path, [*common, 'plant.model=spatial'])).topics['uam/state']
    pose, rpy = space['base_pose'], quaternion_rpy(space['base_pose'][:, 3:7])
    np.testing.assert_allclose(pose[:, [0, 2]], flat['base_pose'][:, :2], rtol=0, atol=1e-9)
    np.testing.assert_allclose(-rpy[:, 1], flat['base_pose'][:, 2], rtol=0, atol=1e-9)
    np.testing.assert_allclose(space['q'], flat['q'], rtol=0, atol=1e-9)
    np.testing.assert_allclose(space['dq'], flat['dq'], rtol=0, atol=1e-8)
    np.testing.assert_allclose(space['ee_position'][:, [0, 2]], flat['ee_position'], rtol=0, atol=1e-9)
    assert np.abs(pose[:, 1]).max() == 0.0 and np.abs(rpy[:, [0, 2]]).max() == 0.0
    assert np.abs(space['ee_position'][:, 1]).max() == 0.0


def test_the_spatial_hover_scenario_tracks_in_space():
    """config/scenarios/spatial_hover.yaml, shortened: the base held in x and y by the position loop
    against the gust's own y, the error within its claim."""
    record = run_scenario(load_scenario(scenario_dir() / 'spatial_hover.yaml',
                                        ['trajectory.t_path=2.0', 'trajectory.t_post=0.5']))
    assert record.verdict.completed, record.verdict.reason
    state, reference = record.topics['uam/state'], record.topics['uam/ee_reference']
    assert state['base_pose'].shape[1] == 7 and reference['position'].shape[1] == 3
    assert np.all(reference['position'][:, 1] == 0.0)
    error = np.linalg.norm(state['ee_position'] - reference['position'], axis=1)
    assert error.max() < record.scenario.claim.max_error
    assert np.abs(state['base_pose'][:, 1]).max() > 1e-5      # the gust has a y, and the base feels it


def test_the_paper_circle_in_space_meets_its_claims():
    """spatial_fig08_vel, spatial_fig12_acc and spatial_fig13_acc_3dof (the redundant arm tracking its
    plane, clik.task_axes), whole runs with every disturbance: each claim judged as `uam reproduce`
    judges the paper's (the acceleration level smoother than the velocity level)."""
    scores = {name: score_recording(run_scenario(load_scenario(scenario_dir() / f'{name}.yaml')).recording())
              for name in ('spatial_fig08_vel', 'spatial_fig12_acc', 'spatial_fig13_acc_3dof')}
    for name, score in scores.items():
        claim = load_scenario(scenario_dir() / f'{name}.yaml').claim
        verdict, evidence = judge(claim, score, scores)
        assert verdict == 'reproduced', (name, evidence)


def test_task_axes_name_the_model_s_axes():
    from uam_clik.params import ClikParams
    assert ClikParams(task_axes=('x', 'z')).task_rows(('x', 'y', 'z')).tolist() == [0, 2]
    assert ClikParams().task_rows(('x', 'z')).tolist() == [0, 1]
    with pytest.raises(ParameterError, match=r"clik.task_axes: \['y'\] not among the model's axes x, z"):
        ClikParams(task_axes=('y',)).task_rows(('x', 'z'))
    with pytest.raises(ParameterError, match='clik.task_axes: each axis once'):
        ClikParams(task_axes=('x', 'x'))


def test_the_joint_limit_task_keeps_the_helix_off_the_joints_stops():
    """The hexarotor's helix (spatial_hexarotor_helix_acc) misses its claim where a joint of the minimum-norm
    solution reaches the end of its range (the wrist_angle, clamped there); with the joint-limit task in the
    arm's null space (spatial_hexarotor_helix_joint_limits_acc, the same scenario otherwise) every joint stays
    half a radian off its stops and the claim holds."""
    margins, errors = {}, {}
    for name in ('spatial_hexarotor_helix_acc', 'spatial_hexarotor_helix_joint_limits_acc'):
        scenario = load_scenario(scenario_dir() / f'{name}.yaml')
        record = run_scenario(scenario)
        assert record.verdict.completed, record.verdict.reason
        ranges = np.array(make_model(scenario.plant).joint_limits.position)
        q = record.topics['uam/state']['q']
        margins[name] = float(np.minimum(q - ranges[:, 0], ranges[:, 1] - q).min())
        state, reference = record.topics['uam/state'], record.topics['uam/ee_reference']
        errors[name] = float(np.linalg.norm(state['ee_position'] - reference['position'], axis=1).max())
        claim = scenario.claim.max_error
    assert margins['spatial_hexarotor_helix_acc'] < 1e-3 and errors['spatial_hexarotor_helix_acc'] > claim
    assert margins['spatial_hexarotor_helix_joint_limits_acc'] > 0.5
    assert errors['spatial_hexarotor_helix_joint_limits_acc'] < claim


def test_a_start_moved_and_turned_about_z_flies_the_moved_and_turned_run():
    """The closed loop is equivariant under a horizontal turn and a translation: the hexarotor's horizontal
    circle (SE(3) controller, no wind, noise or model error, in 2 s) started at initial.base_pose (x, y, z, roll,
    pitch, yaw) = (1, -2, 0.3, 0, 0, 0.7) with initial.ee_start (x, y, z) and the circle's centre turned
    alike flies the original run turned by 0.7 rad about z and moved, to rounding (1e-12 m and rad).
    (The spatial PID without its position loop is not a check of this: nothing holds the base's x and y,
    and the run drifts apart from rounding, 1e-7 m; with pid.control_x it is translation-invariant, not
    turn-invariant: its loop acts along the world's x and y.)"""
    name, yaw, offset = 'spatial_hexarotor_horizontal_circle_acc', 0.7, np.array([1.0, -2.0, 0.3])
    quiet = ['wind.enabled=false', 'noise.enabled=false', 'model_error.mode=none', 'trajectory.t_path=2.0',
             'trajectory.t_post=0.5']
    original = load_scenario(scenario_dir() / f'{name}.yaml', quiet)
    turn = np.array([[math.cos(yaw), -math.sin(yaw), 0.0], [math.sin(yaw), math.cos(yaw), 0.0], [0.0, 0.0, 1.0]])
    ee = offset + turn @ np.array(original.initial.ee_start_in_space())
    moved = load_scenario(scenario_dir() / f'{name}.yaml', [
        *quiet, f'initial.base_pose=[{offset[0]}, {offset[1]}, {offset[2]}, 0.0, 0.0, {yaw}]',
        'initial.ee_start=[' + ', '.join(repr(float(v)) for v in ee) + ']',
        f'trajectory.center_angle={original.trajectory.center_angle + yaw!r}'])
    runs = [run_scenario(scenario) for scenario in (original, moved)]
    assert all(run.verdict.completed for run in runs)
    first, second = (run.topics['uam/state'] for run in runs)
    np.testing.assert_allclose(second['ee_position'][0], ee, atol=1e-12)
    np.testing.assert_allclose(offset + first['ee_position'] @ turn.T, second['ee_position'], atol=1e-12)
    np.testing.assert_allclose(offset + first['base_pose'][:, :3] @ turn.T, second['base_pose'][:, :3], atol=1e-12)
    np.testing.assert_allclose(first['q'], second['q'], atol=1e-12)
    np.testing.assert_allclose(quaternion_rpy(second['base_pose'][:, 3:7])[:, 2],
                               quaternion_rpy(first['base_pose'][:, 3:7])[:, 2] + yaw, atol=1e-12)


def test_a_start_in_space_is_refused_where_there_is_no_y():
    with pytest.raises(ParameterError, match=r'initial.ee_start: expected 2 values \(x, z\) in the x-z plane or 3 '
                                             r'\(x, y, z\) in space, got 4'):
        InitialParams(ee_start=(0.1, 0.2, 0.3, 0.4))
    with pytest.raises(ParameterError, match=r'initial.base_pose: expected 3 values \(x, z, pitch\) in the x-z '
                                             r'plane or 6 \(x, y, z, roll, pitch, yaw\) in space, got 2'):
        InitialParams(base_pose=(0.0, 0.0))
    planar = make_model(UamParams())
    with pytest.raises(ParameterError, match=r'initial.ee_start: plant.model planar starts in the x-z plane: 2 '
                                             r'values \(x, z\), got 3'):
        planar.initial_condition(InitialParams(ee_start=(-0.12941, 0.0, -0.49902)))
    with pytest.raises(ParameterError, match=r'initial.base_pose: plant.model planar starts in the x-z plane: 3 '
                                             r'values \(x, z, pitch\), got 6'):
        planar.initial_condition(InitialParams(base_pose=(0.0,) * 6))
