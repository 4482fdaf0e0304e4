"""The spatial plant's parameters: the checks and their messages, the reference vehicle file, and an
arm read back from the URDF the model writes (folding fixed joints and their masses)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from uam_sim.models.spatial.chain import build
from uam_sim.models.spatial.model import SpatialModel
from uam_sim.models.spatial.params import ArmJoint, RotorParams, SpatialArm, SpatialParams
from uam_sim.models.spatial.urdf import MOUNT, arm_from_urdf
from uam_sim.models.spatial.vehicle import load_vehicle
from uam_sim.params import ParameterError, UamParams, WindParams

PLANTS = Path(__file__).resolve().parents[2] / 'config' / 'plants'


@pytest.mark.parametrize('make, message', [
    (lambda: SpatialParams(mass=0.0), r'plant.mass: 0 is outside the allowed range \(0, inf\]'),
    (lambda: SpatialParams(inertia=((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 3.0))),
     'plant.inertia: principal moments 1, 1, 3 break the triangle inequality'),
    (lambda: SpatialParams(inertia=((1.0, 0.2, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))),
     'plant.inertia: must be symmetric'),
    (lambda: SpatialParams(rotors=({'position': [0, 0, 0], 'f_max': -1.0},)),
     r'plant.rotors\[0\].f_max: -1 is outside the allowed range \(0, inf\]'),
    (lambda: SpatialParams(rotors=({'spin': 2},)), r'plant.rotors\[0\].spin: expected 1 or -1, got 2'),
    (lambda: SpatialParams(rotors=({'axis': [0, 0, 2]},)), r'plant.rotors\[0\].axis: must be a unit vector'),
    (lambda: SpatialParams(rotors=({'thrust': 1.0},)), r'unknown key plant.rotors\[0\].thrust'),
    (lambda: SpatialArm(({'kind': 'ball'},)), r"plant.arm.joints\[0\].kind: 'ball' is not one of revolute, prismatic"),
    (lambda: SpatialArm(()), 'plant.arm.joints: need at least one joint'),
    (lambda: ArmJoint(lower=1.0, upper=0.0), 'the lower limit 1 must be below the upper one 0'),
    (lambda: SpatialParams(actuation='throttle'), "plant.actuation: 'throttle' is not one of wrench, rotors"),
    (lambda: RotorParams(time_constant=-0.01), r'plant.rotors\[0\].time_constant: -0.01 is outside the allowed range'),
])
def test_checks_name_the_key(make, message):
    with pytest.raises(ParameterError, match=message):
        make()


def test_the_reference_vehicle_is_the_planar_plant():
    assert load_vehicle(PLANTS / 'octocopter_2link.yaml') == SpatialParams.from_planar(UamParams())


def _same_chain(a: SpatialParams, b: SpatialParams) -> None:
    for x, y in zip(build(a)[0], build(b)[0], strict=True):
        np.testing.assert_allclose(x, y, rtol=0, atol=1e-12)


def test_an_arm_reads_back_from_its_urdf():
    vehicle = SpatialParams.from_planar(UamParams(), arm=SpatialArm(
        (ArmJoint(name='yaw', xyz=(0.1, 0.0, -0.05), rpy=(0.3, -0.2, 1.0), axis=(0.0, 0.0, 1.0)),
         ArmJoint(name='slide', kind='prismatic', xyz=(0.0, 0.1, 0.0), axis=(0.6, 0.8, 0.0), mass=0.2,
                  cog=(0.01, 0.02, 0.03), lower=-0.1, upper=0.2, effort=30.0, velocity=0.5)),
        mount_xyz=(0.0, 0.0, -0.1), mount_rpy=(math.pi, 0.0, 0.0), ee=(0.05, 0.0, 0.1)))
    text = SpatialModel(UamParams(), vehicle).description(WindParams())
    arm = arm_from_urdf(text, MOUNT, 'end_effector')
    assert [j.name for j in arm.joints] == ['yaw', 'slide'] and arm.joints[1].upper == 0.2
    _same_chain(vehicle, SpatialParams.from_planar(UamParams(), arm=SpatialArm(
        arm.joints, mount_xyz=vehicle.arm.mount_xyz, mount_rpy=vehicle.arm.mount_rpy, ee=arm.ee)))


GRIPPER = """<robot name="arm">
  <link name="plate"/>
  <link name="upper"><inertial><origin xyz="0.1 0 0" rpy="0 0 0"/><mass value="0.4"/>
    <inertia ixx="1e-4" ixy="0" ixz="0" iyy="2e-3" iyz="0" izz="2e-3"/></inertial></link>
  <link name="gripper"><inertial><origin xyz="0 0 0.02" rpy="0 1.5707963267948966 0"/><mass value="0.2"/>
    <inertia ixx="3e-4" ixy="0" ixz="0" iyy="2e-4" iyz="0" izz="1e-4"/></inertial></link>
  <link name="tool"/>
  <joint name="shoulder" type="continuous"><parent link="plate"/><child link="upper"/>
    <origin xyz="0 0 -0.05"/><axis xyz="0 1 0"/></joint>
  <joint name="wrist" type="fixed"><parent link="upper"/><child link="gripper"/><origin xyz="0.2 0 0"/></joint>
  <joint name="tip" type="fixed"><parent link="gripper"/><child link="tool"/><origin xyz="0.05 0 0"/></joint>
</robot>"""


def test_fixed_joints_fold_into_one_body():
    arm = arm_from_urdf(GRIPPER, 'plate', 'tool')
    (joint,) = arm.joints
    assert joint.kind == 'revolute' and joint.lower == -math.inf and joint.mass == pytest.approx(0.6)
    np.testing.assert_allclose(arm.ee, (0.25, 0.0, 0.0), atol=1e-15)
    np.testing.assert_allclose(joint.cog, ((0.4 * 0.1 + 0.2 * 0.2) / 0.6, 0.0, 0.2 * 0.02 / 0.6), atol=1e-15)
    with pytest.raises(ParameterError, match="link 'upper' does not descend from 'gripper'"):
        arm_from_urdf(GRIPPER, 'gripper', 'upper')
