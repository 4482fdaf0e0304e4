"""A scenario's vehicle file (plant.vehicle, plant.model: spatial): resolved by name, read in place of
plant.uav and plant.arm, its joint ranges the servo's limits unless plant.joint_limits gives them, the
model error applied to its tensors, and a run of it through the runner."""

from __future__ import annotations

import errno
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from uam_bringup.configuration.run_info import RunInfo
from uam_bringup.configuration.scenario import load_scenario
from uam_bringup.running.runner import run_scenario
from uam_sim.models.registry import believed_model, make_model
from uam_sim.models.spatial.model import SpatialModel
from uam_sim.models.spatial.vehicle import load_vehicle, vehicle_mapping
from uam_sim.params import ModelErrorParams, ParameterError, UamParams
from uam_sim.termination import ExitStatus

ROOT = Path(__file__).resolve().parents[2]
HEXAROTOR = ROOT / 'config' / 'plants' / 'hexarotor_wx250s.yaml'
SCENARIO = ROOT / 'config' / 'scenarios' / 'spatial_hexarotor_hover.yaml'
SHORT = ['trajectory.t_path=0.3', 'trajectory.t_post=0.1']


def test_a_vehicle_name_is_its_file_in_config_plants():
    scenario = load_scenario(SCENARIO, SHORT)
    assert Path(scenario.plant.vehicle) == HEXAROTOR.resolve()
    model = make_model(scenario.plant)
    assert isinstance(model, SpatialModel) and model.vehicle == load_vehicle(HEXAROTOR)
    assert model.dimensions.joints == 6 and model.joint_names()[0] == 'waist'


@pytest.mark.parametrize('overrides, message', [
    (['plant.vehicle=no_such_vehicle'], r"plant.vehicle: no vehicle 'no_such_vehicle' in .*plants; known: "
                                        r'hexarotor_wx250s, octocopter_2link'),
    (['plant.vehicle=/nowhere/vehicle.yaml'], 'plant.vehicle: no such file /nowhere/vehicle.yaml'),
    (['plant.model=planar'], 'plant.vehicle: the planar model is its plant.uav and plant.arm'),
    (['plant.joint_limits.velocity=[1, 2]'], r'plant.joint_limits.velocity: expected 6 values \(one per joint\)'),
])
def test_a_bad_vehicle_is_refused_at_load_by_name(overrides, message):
    with pytest.raises(ParameterError, match=message):
        load_scenario(SCENARIO, [*SHORT, *overrides])


def test_the_file_joint_ranges_limit_the_servo_unless_the_scenario_gives_a_kind():
    vehicle = load_vehicle(HEXAROTOR)
    ranges = tuple((joint.lower, joint.upper) for joint in vehicle.arm.joints)
    own = make_model(load_scenario(SCENARIO, SHORT).plant).joint_limits
    assert own.position == ranges and own.velocity == own.acceleration == own.torque == ()
    given = make_model(load_scenario(SCENARIO, [*SHORT, 'plant.joint_limits.velocity=2.0',
                                                'plant.joint_limits.position=[-1.0, 1.0]']).plant).joint_limits
    assert given.position == ((-1.0, 1.0),) * 6 and given.velocity == (2.0,) * 6


def test_the_model_error_scales_the_vehicle_tensors_not_its_geometry():
    plant = load_scenario(SCENARIO, SHORT).plant
    true = make_model(plant)
    believed = believed_model(plant, ModelErrorParams())          # Table 5 at +variation
    assert isinstance(true, SpatialModel) and isinstance(believed, SpatialModel)
    assert believed.vehicle.mass == pytest.approx(true.vehicle.mass * 1.15, rel=1e-15)
    np.testing.assert_allclose(believed.vehicle.inertia, np.array(true.vehicle.inertia) * 1.15, rtol=1e-15)
    for joint, seen in zip(true.vehicle.arm.joints, believed.vehicle.arm.joints, strict=True):
        assert seen.mass == pytest.approx(joint.mass * 1.02, rel=1e-15)
        np.testing.assert_allclose(seen.inertia, np.array(joint.inertia) * 1.05, rtol=1e-15)
        assert (seen.xyz, seen.rpy, seen.axis, seen.cog, seen.lower, seen.upper) == (
            joint.xyz, joint.rpy, joint.axis, joint.cog, joint.lower, joint.upper)
    assert believed.vehicle.rotors == true.vehicle.rotors and believed.reach == true.reach


def test_the_reach_is_the_arm_along_its_links():
    # The planar arm's sum of l_i for the planar plant as a spatial one; the WidowX's offsets joint 2 to the tip.
    assert SpatialModel(UamParams(model='spatial')).reach == make_model(UamParams()).reach == 0.5
    arm = load_vehicle(HEXAROTOR).arm
    offsets = [math.hypot(*joint.xyz) for joint in arm.joints[1:]] + [math.hypot(*arm.ee)]
    assert make_model(load_scenario(SCENARIO, SHORT).plant).reach == pytest.approx(sum(offsets), rel=1e-15)


def test_the_hexarotor_runs_its_six_joints_through_the_runner():
    record = run_scenario(load_scenario(SCENARIO, SHORT))
    assert record.verdict.end.status is ExitStatus.COMPLETED
    q = record.topics['uam/state']['q']
    assert q.shape[1] == 6 and np.ptp(q, axis=0).max() > 1e-4   # the arm moved
    ranges = np.array([(joint.lower, joint.upper) for joint in load_vehicle(HEXAROTOR).arm.joints])
    assert np.all(q >= ranges[:, 0]) and np.all(q <= ranges[:, 1])


@pytest.mark.parametrize('name', ['octocopter_2link', 'hexarotor_wx250s'])
def test_a_vehicle_reads_back_from_its_mapping(tmp_path, name):
    vehicle = load_vehicle(ROOT / 'config' / 'plants' / f'{name}.yaml')
    copy = tmp_path / 'copy.yaml'
    copy.write_text(yaml.safe_dump(vehicle_mapping(vehicle)))
    assert load_vehicle(copy) == vehicle


def test_a_bag_keeps_its_vehicle_when_the_file_is_gone_or_changed(tmp_path, monkeypatch):
    """The run info records the vehicle (configuration/run_info.py): read back where the file still holds it,
    the scenario names the file; where the file changed or is gone, the recorded vehicle, written to the
    cache; a recorded vehicle that does not match its digest is refused as damaged."""
    monkeypatch.setenv('XDG_CACHE_HOME', str(tmp_path / 'cache'))
    original = HEXAROTOR.read_text()
    flown = tmp_path / 'flown.yaml'
    flown.write_text(original)
    text = RunInfo(load_scenario(SCENARIO, [f'plant.vehicle={flown}', *SHORT])).to_yaml()
    assert RunInfo.from_yaml(text).scenario.plant.vehicle == str(flown)
    recorded = load_vehicle(HEXAROTOR)
    for change in ('edited', 'deleted'):
        if change == 'edited':
            flown.write_text(original.replace('\nmass: 5.0', '\nmass: 5.5'))
            assert load_vehicle(flown) != recorded
        else:
            flown.unlink()
        path = Path(RunInfo.from_yaml(text).scenario.plant.vehicle)
        assert path.parent == tmp_path / 'cache' / 'uam' / 'vehicles'
        assert load_vehicle(path) == recorded
    damaged = yaml.safe_load(text)
    damaged['vehicle']['params']['rotors'][0]['f_max'] *= 2
    with pytest.raises(ParameterError, match=r'run info: vehicle: its params do not match their sha256 \w+: damaged'):
        RunInfo.from_yaml(yaml.safe_dump(damaged))


def test_a_full_disk_is_named_when_the_recorded_vehicle_is_written_back(tmp_path, monkeypatch):
    monkeypatch.setenv('XDG_CACHE_HOME', str(tmp_path / 'cache'))
    flown = tmp_path / 'flown.yaml'
    flown.write_text(HEXAROTOR.read_text())
    text = RunInfo(load_scenario(SCENARIO, [f'plant.vehicle={flown}', *SHORT])).to_yaml()
    flown.unlink()

    def full(self: Path, *args: object, **kwargs: object) -> int:
        raise OSError(errno.ENOSPC, 'No space left on device')

    monkeypatch.setattr(Path, 'write_text', full)
    with pytest.raises(ParameterError, match=r'run info: vehicle: cannot write the recorded vehicle to .*\.yaml '
                                             r'\(No space left on device\)'):
        RunInfo.from_yaml(text)
    assert not list((tmp_path / 'cache' / 'uam' / 'vehicles').iterdir())
