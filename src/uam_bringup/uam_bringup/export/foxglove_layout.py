"""The Foxglove layouts of config/foxglove/ (uam.json for the planar model, uam_spatial.json for the
spatial one), built with foxglove-sdk's typed layout API
(`foxglove.layouts`, the SDK's generated model of Foxglove's layout format), for a bag from
`uam export` and for a live run (`uam run --live`; docs/viewing.md).

Left: a 3D panel in `world` with the robot (its URDF from /robot_description, placed by /tf), the
end-effector's pose and reference, and the desired path and trace (uam/markers). Right, stacked:
the true end-effector error (uam/ee_error: the plant's end-effector less its reference, along the
model's world axes: x and z planar, x, y and z spatial), the CLIK's estimate of it
(clik_status.error_norm, from the measured base: noisier), the actuation (planar U1, U2; spatial the
body wrench, thrust and three torques, its default plant.actuation), the arm's joint angles, and a
Publish panel that pushes the end-effector (/uam/impulse, live only). Every topic it names is one the
live view serves (uam_sim.recording.live.SERVED, TAKEN). `uam layout [--model M]` prints it; a test
keeps the shipped files equal to it.
"""

from __future__ import annotations

import json

import foxglove.layouts as fl

from uam_sim import topics as contract
from uam_sim.models.base import WORLD
from uam_sim.models.registry import make_model
from uam_sim.params import ParameterError, UamParams, quoted

PUSH = {'start': 0.0, 'duration': 0.2, 'peak': 12.0, 'direction': 3.141592653589793, 'profile': 'triangular'}


TRUE_ERROR = 'end-effector error [m], true (plant)'
ESTIMATED_ERROR = "CLIK's estimate of the error norm [m] (measured base, noisy)"


def _plot(title: str, *series: tuple[str, str]) -> fl.SplitItem:
    """A plot panel of (label, message path) series against their header stamps."""
    paths = [fl.PlotSeries(value=path, label=label, timestamp_method='headerStamp') for label, path in series]
    return fl.SplitItem(content=fl.PlotPanel(title=title, config=fl.PlotConfig(paths=paths)))


ROBOT_LAYER = 'uam-urdf'
# Per model: the 3D panel's title, the actuation plot's title and its (label, index) series.
MODELS = {
    'planar': ('x-z plane', 'thrust U1 [N], U2 [N m]', (('U1', 0), ('U2', 1))),
    'spatial': ('world', 'thrust [N], torques [N m] (body axes)',
                (('thrust', 0), ('tau_x', 1), ('tau_y', 2), ('tau_z', 3))),
}
FILES = {'planar': 'uam.json', 'spatial': 'uam_spatial.json'}     # config/foxglove/


def layout(model: str = 'planar') -> fl.Layout:
    """The layout for runs of `model` (MODELS)."""
    if model not in MODELS:
        raise ParameterError(f"--model: {quoted(model)} is not one of {', '.join(MODELS)}")
    title, actuation_title, actuation = MODELS[model]
    axes = make_model(UamParams(model=model)).dimensions.task
    robot = fl.BaseRendererUrdfLayerSettings(instance_id=ROBOT_LAYER, layer_id='foxglove.Urdf', label='uam',
                                             source_type='topic', topic=contract.ROBOT_DESCRIPTION.bag_name,
                                             visible=True)
    poses: dict[str, fl.BaseRendererTopicSettings] = {
        contract.EE_POSE.bag_name: fl.BaseRendererPoseTopicSettings(visible=True, type='axis', axis_scale=0.05),
        contract.EE_POSE_REFERENCE.bag_name: fl.BaseRendererPoseTopicSettings(visible=True, type='arrow',
                                                                              color='#1ea7fd'),
        contract.MARKERS.bag_name: fl.BaseRendererRosMarkerTopicSettings(visible=True)}
    scene = fl.ThreeDeePanel(title=title, config=fl.ThreeDeeConfig(
        follow_tf=WORLD, fixed_frame=WORLD, layers={ROBOT_LAYER: robot}, topics=poses))
    state, status, thrust = contract.STATE.bag_name, contract.CLIK_STATUS.bag_name, contract.THRUST.bag_name
    error = contract.EE_ERROR.bag_name
    plots = [_plot(TRUE_ERROR, *((axis, f'{error}.vector.{axis}') for axis in axes)),
             _plot(ESTIMATED_ERROR, ('|e| estimated', f'{status}.error_norm')),
             _plot(actuation_title, *((label, f'{thrust}.actuation[{i}]') for label, i in actuation)),
             _plot('joint angles [rad]', ('q1', f'{state}.q[0]'), ('q2', f'{state}.q[1]')),
             fl.SplitItem(content=fl.PublishPanel(title='push the end-effector (live)', config=fl.PublishConfig(
                 topic_name=contract.IMPULSE.bag_name, datatype=contract.IMPULSE.msgtype.replace('/msg/', '/'),
                 button_text='push', advanced_view=True, value=json.dumps(PUSH))))]
    return fl.Layout(content=fl.SplitContainer(direction='row', items=[
        fl.SplitItem(proportion=3, content=scene),
        fl.SplitItem(proportion=2, content=fl.SplitContainer(direction='column', items=plots))]))


def layout_json(model: str = 'planar') -> str:
    """The layout as the file holds it: indented JSON, one trailing newline."""
    return json.dumps(json.loads(layout(model).to_json()), indent=2) + '\n'
